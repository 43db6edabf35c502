// Contact wrench estimate from the measured arm motor torques and the moment feedback to
// the operator (paper §III-C, §IV: Eq. 23, 25, 26; the contact term of Eq. 4).
//
// Sign convention: F̂ is the force the ENVIRONMENT applies on the robot's hand. In static
// equilibrium the motors hold τ_meas = G(q) − Jᵀ F_env (Eq. 15a with q̈ = q̇ = 0), so
//   F̂ = λ (J_aᵀ)⁺ (G(q) − τ_meas)  = −λ (J_aᵀ)⁺ (τ_meas − τ_model).
// (The paper's Eq. 25 writes λ J⁺ τ_m, the force the hand applies; we negate it so that the
// moment below is the moment acting ON the robot, as Eq. 19 and Eq. 23 need.) Pushing a box
// forward therefore gives F̂_x < 0, and F_xR^ext < 0.
//
// τ_model = G(q) only. Inertial and Coriolis terms are left out: they need q̈ (a second
// difference of the encoders, too noisy at 1 kHz), the arms are light (≈ 1.2 kg each), and
// contact pushes are quasi-static; during free motion λ = 0 masks the tracking torques
// anyway. Gravity comes from the IMU attitude; the base's own acceleration is not modelled.
// Null-space torques (Eq. 16) are invisible to (Jᵀ)⁺ by construction.
//
// Frames: F̂ is reported in the torso frame and in the heading frame H (x forward
// horizontal, y left, z up: the torso tilted back to upright with IMU pitch and roll; yaw
// aligned with the body). M̂_R^ext = Σ r × F̂ (Eq. 25) is in H about the whole-robot CoM,
// r from the CoM to the hand, so its z component is the moment about the vertical.
#ifndef DLMSIM_CONTROL_WRENCH_ESTIMATOR_H_
#define DLMSIM_CONTROL_WRENCH_ESTIMATOR_H_

#include <array>
#include <cstdint>

#include <Eigen/Dense>

#include "control/arm_math.h"
#include "control/robot_model.h"
#include "core/types.h"

namespace dlmsim::control {

struct WrenchEstimatorParams {
  PinvParams pinv;  // (Jᵀ)⁺ = (J⁺)ᵀ, exact away from the straight-arm singularity
  // A joint on its stop (URDF limits) carries the stop's torque, which no motor measures and
  // Jᵀ F cannot tell from a contact's; over the last stop_band_rad before either stop the
  // joint's row is weighted out of the least-squares fit (0 on the stop).
  double stop_band_rad = 0.02;
};

// One hand: F̂ (environment on hand, torso frame) from the joint torques.
Eigen::Vector3d EstimateHandForce(const RobotModel& model, const WrenchEstimatorParams& p, int side, const ArmVector& q,
                                  const ArmVector& tau_measured_nm, const Eigen::Vector3d& gravity_torso,
                                  double lambda);

class WrenchEstimator {
 public:
  explicit WrenchEstimator(const RobotModel& model, const WrenchEstimatorParams& p = {});

  // Once per step: λ per hand ∈ [0, 1] (ContactState::Lambdas()).
  void Update(const RobotSensors& s, const std::array<double, kArms>& lambda);

  const Eigen::Vector3d& hand_force_torso_n(int side) const { return f_torso_[side]; }
  const Eigen::Vector3d& hand_force_heading_n(int side) const { return f_heading_[side]; }
  const Eigen::Vector3d& lever_heading_m(int side) const { return r_heading_[side]; }  // CoM → hand
  // Eq. 25, unscaled (K_fb is applied in MomentFeedback), heading frame, about the CoM.
  const Eigen::Vector3d& moment_ext_nm() const { return moment_; }
  // F_xR^ext of Eq. 4: the sagittal (heading-frame x) sum of the hand forces on the robot.
  double force_x_ext_n() const { return f_heading_[0].x() + f_heading_[1].x(); }

 private:
  const RobotModel& model_;
  WrenchEstimatorParams p_;
  Eigen::Vector3d wheel_com_root_ = Eigen::Vector3d::Zero();  // mass-weighted, relative to the axle
  Eigen::Vector3d axle_root_ = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, kArms> f_torso_, f_heading_, r_heading_;
  Eigen::Vector3d moment_ = Eigen::Vector3d::Zero();
};

// The yaw moment the wheels put on the body (M_zR of Eq. 19), from the measured wheel
// torques (left, right; + rolls forward): M_zR = d / (2 r_w) (τ_right − τ_left).
double WheelYawMoment(const BodyParameters& body, const std::array<double, 2>& wheel_torque_nm);

enum class MomentFeedbackMode : std::uint8_t {
  kContactOnly = 0,  // M_zH^fb = (I_zH/I_zR) K_fb M̂_zR^ext, as the paper ran it
  kFull = 1,         // M_zH^fb = (I_zH/I_zR)(M_zR + K_fb M̂_zR^ext), Eq. 23 with Eq. 26
};

struct MomentFeedbackParams {
  double i_zh = 0.3;  // I_zH, kg·m²
  double i_zr = 0.1;  // I_zR, kg·m² (paper; RobotModel::body().yaw_inertia is the URDF's)
  double k_fb = 0.5;  // K_fb of Eq. 26; 0 turns the moment feedback off in either mode
  MomentFeedbackMode mode = MomentFeedbackMode::kContactOnly;
  double limit_nm = 20.0;  // HMI hard limit
  // Sent only while the operator holds the moment-feedback button on (HmiSample::u_fb): the
  // paper's pilot asked for moment feedback when it needed it (§V-C, Fig. 7). false: always.
  bool on_request = false;
};

// M_zH^fb (Eq. 23, 26), saturated at limit_nm always; non-finite inputs give 0.
double MomentFeedback(const MomentFeedbackParams& p, double m_zr_nm, double m_ext_z_nm);

}  // namespace dlmsim::control

#endif  // DLMSIM_CONTROL_WRENCH_ESTIMATOR_H_
