#include "control/wrench_estimator.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "control/cart_pole.h"
#include "control/feedback.h"

namespace dlmsim::control {

Eigen::Vector3d EstimateHandForce(const RobotModel& model, const WrenchEstimatorParams& p, int side, const ArmVector& q,
                                  const ArmVector& tau_measured_nm, const Eigen::Vector3d& gravity_torso,
                                  double lambda) {
  if (lambda == 0.0) return Eigen::Vector3d::Zero();  // no contact: no estimate (and no NaN leaks)
  const ArmVector g = model.ArmGravity(side, q, gravity_torso);
  const ArmChain& chain = model.arm(side);
  ArmJacobian j = model.HandJacobian(side, q);
  Eigen::Matrix<double, kArmJoints, 1> residual;
  for (int k = 0; k < kArmJoints; ++k) {
    residual(k) = g[k] - tau_measured_nm[k];  // = Jᵀ F_env, plus a stop's torque on its stop
    // Weighted least squares min ‖W (Jᵀ F − r)‖: F = ((J W)ᵀ)⁺ W r. A straight arm pushed
    // along itself rests on its elbow stop; unweighted, the stop's torque came out through
    // the singular direction of (Jᵀ)⁺ as a hand force of hundreds of newtons.
    const double room_rad = std::min(chain.upper_rad[k] - q[k], q[k] - chain.lower_rad[k]);
    const double w = p.stop_band_rad > 0.0 ? std::clamp(room_rad / p.stop_band_rad, 0.0, 1.0) : 1.0;
    j.col(k) *= w;
    residual(k) *= w;
  }
  // Eq. 25's λ (J_aᵀ)⁺ τ, with the environment-on-hand sign (see the header).
  return lambda * (DampedPseudoInverse(j, p.pinv).transpose() * residual);
}

WrenchEstimator::WrenchEstimator(const RobotModel& model, const WrenchEstimatorParams& p) : model_(model), p_(p) {
  // Wheel positions (they spin about their own axes, so their CoMs stay put), once.
  const std::vector<RigidLink>& links = model.links();
  std::vector<double> q(links.size(), 0.0);
  std::vector<Eigen::Isometry3d> poses(links.size());
  model.ForwardKinematics(q, &poses);
  Eigen::Vector3d axle = Eigen::Vector3d::Zero(), wheel_moment = Eigen::Vector3d::Zero();
  int wheels = 0;
  for (const char* name : {"l_wheel", "r_wheel"}) {
    const int i = model.LinkIndex(name);
    if (i < 0) continue;
    axle += poses[i].translation();
    wheel_moment += links[i].mass_kg * (poses[i] * links[i].com_m);
    ++wheels;
  }
  axle_root_ = wheels > 0 ? Eigen::Vector3d(axle / wheels) : Eigen::Vector3d::Zero();
  wheel_com_root_ = wheel_moment - model.body().wheel_mass_kg * axle_root_;
  for (int a = 0; a < kArms; ++a) f_torso_[a] = f_heading_[a] = r_heading_[a] = Eigen::Vector3d::Zero();
}

void WrenchEstimator::Update(const RobotSensors& s, const std::array<double, kArms>& lambda) {
  // Without contact λ = 0 on both hands and the estimate is zero by definition (Eq. 25);
  // skipping the kinematics then keeps the step cheap.
  if (lambda[0] == 0.0 && lambda[1] == 0.0) {
    moment_.setZero();
    for (int a = 0; a < kArms; ++a) {
      f_torso_[a].setZero();
      f_heading_[a].setZero();
    }
    return;
  }
  const Eigen::Matrix3d torso_to_heading = TorsoToHeading(model_, s.pitch_rad, s.roll_rad);
  const Eigen::Matrix3d root_to_heading = torso_to_heading * model_.root_to_torso().linear().transpose();
  const Eigen::Vector3d g_torso = torso_to_heading.transpose() * Eigen::Vector3d(0.0, 0.0, -kGravity);
  // Whole-robot CoM in the root frame: the body's (moves with the arms) and the wheels'.
  const BodyParameters& b = model_.body();
  const Eigen::Vector3d com_root =
      axle_root_ + (b.body_mass_kg * model_.BodyCom(s.arm_q_rad) + wheel_com_root_) / b.total_mass_kg;
  moment_.setZero();
  for (int a = 0; a < kArms; ++a) {
    f_torso_[a] = EstimateHandForce(model_, p_, a, s.arm_q_rad[a], s.arm_torque_nm[a], g_torso, lambda[a]);
    f_heading_[a] = torso_to_heading * f_torso_[a];
    const Eigen::Vector3d hand_root = model_.root_to_torso() * model_.HandPosition(a, s.arm_q_rad[a]);
    r_heading_[a] = root_to_heading * (hand_root - com_root);
    moment_ += r_heading_[a].cross(f_heading_[a]);  // Eq. 25
  }
}

double WheelYawMoment(const BodyParameters& body, const std::array<double, 2>& wheel_torque_nm) {
  // Forward wheel force τ / r_w at y = ±d/2: the right wheel pushing forward turns the body left (+z).
  return body.track_m / (2.0 * body.wheel_radius_m) * (wheel_torque_nm[1] - wheel_torque_nm[0]);
}

double MomentFeedback(const MomentFeedbackParams& p, double m_zr_nm, double m_ext_z_nm) {
  if (p.k_fb == 0.0) return 0.0;
  const double ratio = p.i_zr > 0.0 ? p.i_zh / p.i_zr : 0.0;
  const double m_ext = p.k_fb * m_ext_z_nm;  // Eq. 26
  // Eq. 23, or its contact-only approximation M_zH^fb ≈ (I_zH/I_zR) M̂_zR^ext.
  const double m = p.mode == MomentFeedbackMode::kFull ? ratio * (m_zr_nm + m_ext) : ratio * m_ext;
  return Saturate(m, p.limit_nm);
}

}  // namespace dlmsim::control
