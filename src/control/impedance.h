// π_A(D) (paper §III-B, Eq. 13–16): Cartesian impedance at the hand, gravity compensation
// and a joint-space task in the null space of the hand Jacobian.
//
// Frames and units: hand positions, velocities and forces in the torso frame (m, m/s, N);
// joint quantities in the robot's joint order yaw, roll, pitch, elbow (rad, rad/s, N·m).
// F_s is the virtual-spring force the controller applies to the hand (robot → hand).
#ifndef DLMSIM_CONTROL_IMPEDANCE_H_
#define DLMSIM_CONTROL_IMPEDANCE_H_

#include <Eigen/Dense>

#include "control/arm_math.h"
#include "control/robot_model.h"
#include "core/types.h"

namespace dlmsim::control {

// π_A(D)'s Cartesian stiffness on each axis unless a scenario sets it (controller.arm_stiffness_n_m).
inline constexpr double kDefaultArmStiffnessNM = 180.0;

struct ImpedanceParams {
  Eigen::Vector3d kx_n_m = Eigen::Vector3d::Constant(kDefaultArmStiffnessNM);  // K_x diagonal, N/m
  Eigen::Vector3d kdx_n_s_m = Eigen::Vector3d::Constant(20.0);                 // K_dx diagonal, N·s/m
  double epsilon = 0.15;                                                       // ε of Eq. 16
  ArmVector kp{60.0, 60.0, 60.0, 30.0};                                        // null-space K_p (PD_arm's), N·m/rad
  ArmVector kd{2.0, 2.0, 2.0, 1.0};                                            // null-space K_d, N·m·s/rad
  PinvParams pinv;                                                             // J⁺ of the projector P
};

struct ImpedanceOutput {
  ArmVector tau_nm{};                                 // τ_m + τ_N, the arm's command
  ArmVector tau_task_nm{};                            // τ_m = Jᵀ F_s + G (Eq. 15b)
  ArmVector tau_null_nm{};                            // τ_N (Eq. 16)
  ArmVector gravity_nm{};                             // G(q)
  Eigen::Vector3d x_des_m = Eigen::Vector3d::Zero();  // FK(q_des), torso frame
  Eigen::Vector3d x_m = Eigen::Vector3d::Zero();      // FK(q)
  Eigen::Vector3d dx_m_s = Eigen::Vector3d::Zero();   // J q̇
  Eigen::Vector3d f_s_n = Eigen::Vector3d::Zero();    // spring-damper force on the hand
};

// One arm, one step. dq_des is the joint-velocity reference of the null-space task (zero
// when the reference is a held HMI sample).
void ImpedanceTorque(const RobotModel& model, const ImpedanceParams& p, int side, const ArmVector& q_des,
                     const ArmVector& dq_des, const ArmVector& q, const ArmVector& dq,
                     const Eigen::Vector3d& gravity_torso, ImpedanceOutput* out);

// P(q) = I − J⁺J (Eq. 16), with the damped J⁺ of arm_math.h.
Eigen::Matrix<double, kArmJoints, kArmJoints> NullSpaceProjector(const ArmJacobian& j, const PinvParams& p);

}  // namespace dlmsim::control

#endif  // DLMSIM_CONTROL_IMPEDANCE_H_
