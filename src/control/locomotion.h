// Telelocomotion retargeting (paper §III-A): the sagittal mapping π_s (Eq. 5) tracked by
// LQR K_vel (P) or K_DCM (D), and the yaw mapping π_y (Eq. 11) tracked by PD_yaw (P) or the
// feed-forward τ_y (D), with the switch resets of Eq. 6 and Eq. 12.
#ifndef DLMSIM_CONTROL_LOCOMOTION_H_
#define DLMSIM_CONTROL_LOCOMOTION_H_

#include <Eigen/Dense>

#include "control/cart_pole.h"
#include "core/types.h"

namespace dlmsim::control {

struct LocomotionParams {
  double k_v = 3.0;          // Eq. 2, (m/s)/rad
  double k_y = 1.5;          // Eq. 7
  double k_m = 25.0;         // Eq. 8, rad/s² per rad
  double omega_h = 2.859;    // operator natural frequency √(g/h_H), rad/s
  double omega_r = 4.799;    // robot natural frequency √(g/h_R), rad/s
  double yaw_inertia = 0.1;  // I_zR, kg·m² (from the URDF by default)
  double wheel_radius_m = 0.06;
  double track_m = 0.23;
  double yaw_omega_n = 25.0;  // PD_yaw bandwidth, rad/s
  double yaw_zeta = 1.0;
  double max_speed_m_s = 1.5;  // cap on ẋ_des (the operator's lean is bounded anyway)
};

// Sagittal gains for both modes. K_vel acts on [x, θ, ẋ, θ̇]; K_DCM on [θ, θ̇] (x, ẋ untracked).
struct SagittalDesign {
  SagittalGains vel;
  Eigen::Matrix2d dcm_A;
  Eigen::Vector2d dcm_B;
  Eigen::Matrix2d dcm_Q;
  double dcm_R = 1.0;
  Eigen::RowVector2d K_dcm;
  bool dcm_converged = false;
};

SagittalDesign DesignSagittal(const BodyParameters& body, const LqrWeights& vel_weights,
                              const Eigen::Vector2d& dcm_q_diag, double dcm_r, double dt_s);

// π_s: returns the total wheel force F (N) for this control step.
class SagittalController {
 public:
  SagittalController(const SagittalDesign& design, const LocomotionParams& p) : design_(design), p_(p) {}

  // Eq. 6 and the start-up reset: +x_des = −x_R, so no lurch back to an old position.
  void ResetPosition(const BaseState& s) { x_des_m_ = s.x_m; }
  double Update(Mode mode, const BaseState& s, double theta_h, double dtheta_h, double dt_s);

  double x_des_m() const { return x_des_m_; }
  double dx_des_m_s() const { return dx_des_m_s_; }
  double xi_des() const { return xi_des_; }
  double theta_des_rad() const { return theta_des_rad_; }

 private:
  const SagittalDesign& design_;
  LocomotionParams p_;
  double x_des_m_ = 0.0;
  double dx_des_m_s_ = 0.0;
  double xi_des_ = 0.0;
  double theta_des_rad_ = 0.0;
};

// π_y: returns the differential wheel torque τ_y (N·m, + turns left) for this control step.
class YawController {
 public:
  explicit YawController(const LocomotionParams& p) : p_(p) {}

  // Eq. 12: +φ_offset = −φ_R − k_y −φ_H, so P resumes from the present heading.
  void ResetOffset(double yaw_r, double phi_h) { offset_rad_ = yaw_r - p_.k_y * phi_h; }
  double Update(Mode mode, const BaseState& s, double phi_h, double dphi_h);

  double offset_rad() const { return offset_rad_; }
  double yaw_des_rad() const { return yaw_des_rad_; }

 private:
  LocomotionParams p_;
  double offset_rad_ = 0.0;
  double yaw_des_rad_ = 0.0;
};

}  // namespace dlmsim::control

#endif  // DLMSIM_CONTROL_LOCOMOTION_H_
