#include "pilot/arm_pose.h"

#include <algorithm>
#include <cmath>

namespace dlmsim::pilot {

std::array<double, kArmJoints> ArmAnglesFor(const HumanArm& arm, int side, const HandTarget& t) {
  const double u = arm.upper_arm_m, f = arm.forearm_m;
  // Shoulder yaw swings the arm plane sideways toward the target (an arm reaching forward
  // moves its hand in or out by turning at the shoulder); pitch and elbow place the hand in
  // that plane. Positive yaw is outward for the left arm, the right arm mirrors the sign.
  const double down = std::max(1e-6, t.down_m);
  const double yaw = std::clamp(std::atan2(t.outward_m, std::max(1e-6, t.forward_m)), -0.6, 0.6);
  const double forward = std::cos(yaw) * t.forward_m + std::sin(yaw) * t.outward_m;
  const double reach = std::clamp(std::hypot(forward, down), std::abs(u - f) + 1e-6, u + f - 1e-9);
  // Law of cosines for the elbow; negative flexes the forearm forward (the robot's sign).
  const double c = std::clamp((reach * reach - u * u - f * f) / (2.0 * u * f), -1.0, 1.0);
  const double elbow = -std::acos(c);
  // A link at angle a from straight down points along (−sin a, cos a) in (forward, down):
  // forward is negative a.
  const double a_hand = std::atan2(-forward, down);
  const double pitch = a_hand - std::atan2(f * std::sin(elbow), u + f * std::cos(elbow));
  const double sign = side == 0 ? 1.0 : -1.0;
  return {sign * yaw, 0.0, pitch, elbow};
}

HandTarget HandFor(const HumanArm& arm, int side, const std::array<double, kArmJoints>& q) {
  const double sign = side == 0 ? 1.0 : -1.0;
  const double roll = sign * q[1], pitch = q[2], elbow = q[3], yaw = sign * q[0];
  // In the arm plane: forward x and down d.
  const double x = -arm.upper_arm_m * std::sin(pitch) - arm.forearm_m * std::sin(pitch + elbow);
  const double d = arm.upper_arm_m * std::cos(pitch) + arm.forearm_m * std::cos(pitch + elbow);
  // Roll about x tilts the plane outward, then yaw about z swings it.
  const double out = d * std::sin(roll), down = d * std::cos(roll);
  return {std::cos(yaw) * x - std::sin(yaw) * out, std::sin(yaw) * x + std::cos(yaw) * out, down};
}

}  // namespace dlmsim::pilot
