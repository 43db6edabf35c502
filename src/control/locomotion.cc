#include "control/locomotion.h"

#include <algorithm>

#include "control/lqr.h"

namespace dlmsim::control {

SagittalDesign DesignSagittal(const BodyParameters& body, const LqrWeights& vel_weights,
                              const Eigen::Vector2d& dcm_q_diag, double dcm_r, double dt_s) {
  SagittalDesign d;
  d.vel = DesignVelocityGains(body, vel_weights, dt_s);
  // D mode: wheel position and velocity are not tracked, so the design model is the pitch
  // subsystem alone (θ, θ̇) of Eq. 1; it has no free integrators and LQR is well posed.
  const auto& lin = d.vel.model;
  d.dcm_A << lin.A(1, 1), lin.A(1, 3), lin.A(3, 1), lin.A(3, 3);
  d.dcm_B << lin.B(1), lin.B(3);
  d.dcm_Q = dcm_q_diag.asDiagonal();
  d.dcm_R = dcm_r;
  Eigen::MatrixXd ad, bd;
  DiscretizeZoh(d.dcm_A, d.dcm_B, dt_s, &ad, &bd);
  const LqrResult res = DiscreteLqr(ad, bd, d.dcm_Q, Eigen::MatrixXd::Constant(1, 1, dcm_r));
  d.K_dcm = res.K.row(0);
  d.dcm_converged = res.converged;
  return d;
}

double SagittalController::Update(Mode mode, const BaseState& s, double theta_h, double dtheta_h, double dt_s) {
  const auto& lin = design_.vel.model;
  if (mode == Mode::kP) {
    // Eq. 2: ẋ_des = k_v θ_H, x_des = ∫ ẋ_des dt, θ_des = θ̇_des = 0; tracked by K_vel.
    dx_des_m_s_ = std::clamp(p_.k_v * theta_h, -p_.max_speed_m_s, p_.max_speed_m_s);
    x_des_m_ += dx_des_m_s_ * dt_s;
    theta_des_rad_ = 0.0;
    xi_des_ = 0.0;
    const Eigen::Vector4d err(s.x_m - x_des_m_, s.theta_rad, s.dx_m_s - dx_des_m_s_, s.dtheta_rad_s);
    return -design_.vel.K.dot(err);
  }
  // Eq. 3 / Eq. 5 (D): ξ_R^des = ξ_H. The reference pitch is the operator's pitch and the
  // reference rate is scaled by the natural frequencies so that θ_des + θ̇_des/ω_R = ξ_H.
  xi_des_ = theta_h + dtheta_h / p_.omega_h;
  theta_des_rad_ = theta_h;
  const double dtheta_des = (xi_des_ - theta_h) * p_.omega_r;
  // Holding a lean θ_des needs the wheel force that cancels gravity's pull on the pitch
  // (θ̈ = 0 in Eq. 1); that lean then accelerates the base: ẍ ∝ θ.
  const double f_hold = -lin.A(3, 1) * theta_des_rad_ / lin.B(3);
  const Eigen::Vector2d err(s.theta_rad - theta_des_rad_, s.dtheta_rad_s - dtheta_des);
  // x and ẋ are not tracked in D: x_des keeps its last P value (stale by however far the
  // robot has gone), which is why D→P must reset it (Eq. 6).
  dx_des_m_s_ = 0.0;
  return f_hold - design_.K_dcm.dot(err);
}

double YawController::Update(Mode mode, const BaseState& s, double phi_h, double dphi_h) {
  const double to_torque = p_.wheel_radius_m * p_.yaw_inertia / p_.track_m;  // Eq. 10 factor
  if (mode == Mode::kP) {
    // Eq. 7: φ_des = k_y φ_H + φ_offset, φ̇_des = k_y φ̇_H; PD_yaw in acceleration units.
    yaw_des_rad_ = p_.k_y * phi_h + offset_rad_;
    const double dyaw_des = p_.k_y * dphi_h;
    const double wn = p_.yaw_omega_n;
    const double acc = wn * wn * (yaw_des_rad_ - s.yaw_rad) + 2.0 * p_.yaw_zeta * wn * (dyaw_des - s.dyaw_rad_s);
    return to_torque * acc;
  }
  // Eq. 8–10 (D): φ̈_des = k_m φ_H, τ_y = (r_w I_zR / d) k_m φ_H.
  yaw_des_rad_ = s.yaw_rad;
  return to_torque * p_.k_m * phi_h;
}

}  // namespace dlmsim::control
