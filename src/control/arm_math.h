// Small linear-algebra and frame helpers shared by the arm controllers (impedance, wrench
// estimate). Fixed-size Eigen only: nothing here allocates.
#ifndef DLMSIM_CONTROL_ARM_MATH_H_
#define DLMSIM_CONTROL_ARM_MATH_H_

#include <array>

#include <Eigen/Dense>

#include "control/robot_model.h"
#include "core/types.h"

namespace dlmsim::control {

using ArmVector = std::array<double, kArmJoints>;  // one arm, joint order yaw, roll, pitch, elbow
using ArmJacobian = Eigen::Matrix<double, 3, kArmJoints>;
using ArmJacobianPinv = Eigen::Matrix<double, kArmJoints, 3>;

// Singularity-robust pseudo-inverse of the 3×4 hand Jacobian, J⁺ = Jᵀ (J Jᵀ + μ² I)⁻¹.
// μ = 0 (the exact Moore–Penrose inverse) while the smallest singular value σ_min of J is at
// least sigma_min_m; below it μ² rises smoothly to damping_m² as σ_min → 0, so J⁺ and the
// projector I − J⁺J stay continuous through the straight-arm singularity (the zero pose).
struct PinvParams {
  double sigma_min_m = 0.01;  // m/rad: ≈ 7° of elbow bend from straight
  double damping_m = 0.01;
};
ArmJacobianPinv DampedPseudoInverse(const ArmJacobian& j, const PinvParams& p);

// Rotation taking torso-frame vectors to the robot's heading frame (x forward horizontal,
// z up, yaw-aligned with the body), from the IMU pitch and roll: R = Ry(pitch) Rx(roll)
// · R_root→torso. The same attitude model RobotController uses for gravity.
Eigen::Matrix3d TorsoToHeading(const RobotModel& model, double pitch_rad, double roll_rad);

// Gravity (m/s², magnitude kGravity) expressed in the torso frame, for ArmGravity.
Eigen::Vector3d GravityInTorso(const RobotModel& model, double pitch_rad, double roll_rad);

}  // namespace dlmsim::control

#endif  // DLMSIM_CONTROL_ARM_MATH_H_
