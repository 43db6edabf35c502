#include "control/impedance.h"

namespace dlmsim::control {
namespace {

using ArmColumn = Eigen::Matrix<double, kArmJoints, 1>;

ArmColumn ToColumn(const ArmVector& a) { return Eigen::Map<const ArmColumn>(a.data()); }

void FromColumn(const ArmColumn& c, ArmVector* a) { Eigen::Map<ArmColumn>(a->data()) = c; }

}  // namespace

Eigen::Matrix<double, kArmJoints, kArmJoints> NullSpaceProjector(const ArmJacobian& j, const PinvParams& p) {
  return Eigen::Matrix<double, kArmJoints, kArmJoints>::Identity() - DampedPseudoInverse(j, p) * j;
}

void ImpedanceTorque(const RobotModel& model, const ImpedanceParams& p, int side, const ArmVector& q_des,
                     const ArmVector& dq_des, const ArmVector& q, const ArmVector& dq,
                     const Eigen::Vector3d& gravity_torso, ImpedanceOutput* out) {
  out->x_des_m = model.HandPosition(side, q_des);  // Eq. 13
  out->x_m = model.HandPosition(side, q);
  const ArmJacobian j = model.HandJacobian(side, q);
  const ArmColumn qv = ToColumn(q), dqv = ToColumn(dq);
  out->dx_m_s = j * dqv;
  // Eq. 14: F_s = K_x (x_des − x) + K_dx (0 − ẋ).
  out->f_s_n = p.kx_n_m.cwiseProduct(out->x_des_m - out->x_m) - p.kdx_n_s_m.cwiseProduct(out->dx_m_s);
  out->gravity_nm = model.ArmGravity(side, q, gravity_torso);
  const ArmColumn g = ToColumn(out->gravity_nm);
  const ArmColumn tau_m = j.transpose() * out->f_s_n + g;  // Eq. 15b
  // Eq. 16: τ_N = ε P(q) [K_p (q_des − q) + K_d (q̇_des − q̇)].
  const ArmColumn joint_task =
      ToColumn(p.kp).cwiseProduct(ToColumn(q_des) - qv) + ToColumn(p.kd).cwiseProduct(ToColumn(dq_des) - dqv);
  const ArmColumn tau_n = p.epsilon * (NullSpaceProjector(j, p.pinv) * joint_task);
  FromColumn(tau_m, &out->tau_task_nm);
  FromColumn(tau_n, &out->tau_null_nm);
  FromColumn(tau_m + tau_n, &out->tau_nm);
}

}  // namespace dlmsim::control
