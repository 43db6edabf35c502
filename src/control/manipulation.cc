#include "control/manipulation.h"

#include <algorithm>

namespace dlmsim::control {

bool ArmController::ClampToRange(int side, ArmVector* q) const {
  const ArmChain& c = model_.arm(side);
  bool clamped = false;
  for (int k = 0; k < kArmJoints; ++k) {
    const double v = std::clamp((*q)[k], c.lower_rad[k], c.upper_rad[k]);
    clamped |= v != (*q)[k];
    (*q)[k] = v;
  }
  return clamped;
}

void ArmController::JointPd(int side, const ArmVector& q_des, const ArmVector& dq_des, const ArmVector& q,
                            const ArmVector& dq, const Eigen::Vector3d& gravity_torso, ArmVector* tau) const {
  const ArmVector g = model_.ArmGravity(side, q, gravity_torso);
  for (int k = 0; k < kArmJoints; ++k) {
    (*tau)[k] = p_.kp[k] * (q_des[k] - q[k]) + p_.kd[k] * (dq_des[k] - dq[k]) + g[k];
  }
}

ArmManipulation::ArmManipulation(const RobotModel& model, const ArmManipulationParams& p)
    : model_(model),
      p_(p),
      joint_(model, p.joint),
      blend_{ArmBlend(p.blend_s, Mode::kP), ArmBlend(p.blend_s, Mode::kP)} {
  CheckArmIkModel(model);
}

void ArmManipulation::Reset(Mode mode) {
  for (ArmBlend& b : blend_) b.Reset(mode);
  holding_ = releasing_ = release_pending_ = false;
}

void ArmManipulation::SetHoldPose(bool hold, const RobotSensors& s) {
  if (hold && !holding_) {
    hold_q_ = s.arm_q_rad;  // hold where the arms are now: no reference step
    holding_ = true;
    releasing_ = release_pending_ = false;
  } else if (!hold && holding_) {
    holding_ = false;
    release_pending_ = true;
  }
}

void ArmManipulation::Update(const RobotSensors& s, const HmiSample& h, const Eigen::Vector3d& gravity_torso,
                             double t_s, std::array<ArmVector, kArms>* tau_nm) {
  if (release_pending_) {
    release_pending_ = false;
    releasing_ = true;
    release_start_s_ = t_s;
  }
  double hold_weight = holding_ ? 1.0 : 0.0;
  if (releasing_) {
    const double w = p_.blend_s > 0.0 ? 1.0 - (t_s - release_start_s_) / p_.blend_s : 0.0;
    hold_weight = std::clamp(w, 0.0, 1.0);
    if (hold_weight == 0.0) releasing_ = false;
  }
  const ArmVector zero{};
  for (int a = 0; a < kArms; ++a) {
    ArmStepStatus& st = status_[a];
    ArmBlend& blend = blend_[a];
    if (h.u_a != blend.target()) blend.Start(blend.target(), h.u_a, t_s);
    HumanToRobotArmIk(model_, p_.human, a, h.arm_q_rad[a], &st.ik);  // q_des = IK_H→R(q_H)
    st.q_des_rad = st.ik.q_rad;
    const ArmVector& q = s.arm_q_rad[a];
    const ArmVector& dq = s.arm_dq_rad_s[a];
    joint_.JointPd(a, st.q_des_rad, zero, q, dq, gravity_torso, &st.tau_p_nm);  // π_A(P)
    ImpedanceOutput imp;
    ImpedanceTorque(model_, p_.impedance, a, st.q_des_rad, zero, q, dq, gravity_torso, &imp);  // π_A(D)
    st.tau_d_nm = imp.tau_nm;
    st.x_des_m = imp.x_des_m;
    st.x_m = imp.x_m;
    st.f_s_n = imp.f_s_n;
    ArmVector tau;
    blend.Blend(st.tau_p_nm, st.tau_d_nm, t_s, &tau);  // Eq. 17, switched through the 70 ms α blend
    if (hold_weight > 0.0) {
      ArmVector tau_hold;
      joint_.JointPd(a, hold_q_[a], zero, q, dq, gravity_torso, &tau_hold);
      for (int k = 0; k < kArmJoints; ++k) tau[k] = hold_weight * tau_hold[k] + (1.0 - hold_weight) * tau[k];
    }
    st.tau_nm = tau;
    (*tau_nm)[a] = tau;
    st.mode = blend.target();
    st.alpha = blend.Alpha(t_s);
    st.d_weight = blend.DWeight(t_s);
    st.holding = holding_;
    st.hold_weight = hold_weight;
  }
}

}  // namespace dlmsim::control
