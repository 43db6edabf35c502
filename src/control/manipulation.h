// Telemanipulation (paper §II-B, §III-B): π_A(P), joint PD to q_des plus gravity
// compensation. Kinematics and gravity come from the controller's URDF model.
#ifndef DLMSIM_CONTROL_MANIPULATION_H_
#define DLMSIM_CONTROL_MANIPULATION_H_

#include <array>

#include <Eigen/Dense>

#include "control/robot_model.h"
#include "core/types.h"

namespace dlmsim::control {

using ArmVector = std::array<double, kArmJoints>;

struct ArmParams {
  ArmVector kp{60.0, 60.0, 60.0, 30.0};  // PD_arm, N·m/rad
  ArmVector kd{2.0, 2.0, 2.0, 1.0};      // N·m·s/rad
};

class ArmController {
 public:
  ArmController(const RobotModel& model, const ArmParams& p) : model_(model), p_(p) {}

  // Clamps a desired joint vector into the URDF joint ranges; returns true if it clamped.
  bool ClampToRange(int side, ArmVector* q) const;
  // π_A(P): τ = K_p (q_des − q) + K_d (q̇_des − q̇) + G(q), for one arm.
  void JointPd(int side, const ArmVector& q_des, const ArmVector& dq_des, const ArmVector& q, const ArmVector& dq,
               const Eigen::Vector3d& gravity_torso, ArmVector* tau) const;

 private:
  const RobotModel& model_;
  ArmParams p_;
};

}  // namespace dlmsim::control

#endif  // DLMSIM_CONTROL_MANIPULATION_H_
