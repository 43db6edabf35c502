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

}  // namespace dlmsim::control
