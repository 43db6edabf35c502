// Pilots (DESIGN.md §4): a pilot turns what an operator sees and feels into intent, and a
// balance strategy turns lean and yaw targets into the ankle torque and yaw moment that
// drive the HMI pendulum, so haptic feedback really moves the operator.
#ifndef DLMSIM_PILOT_PILOT_H_
#define DLMSIM_PILOT_PILOT_H_

#include <array>

#include "core/types.h"

namespace dlmsim::pilot {

struct Pose2d {
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
};

// What an operator has: the first-person view of the world (with their reaction delay
// applied by the caller) and what they feel on the HMI.
struct Observation {
  double time_s = 0.0;
  Pose2d robot, box, slot;
  double robot_pitch_rad = 0.0;
  double robot_speed_m_s = 0.0;
  HmiSample self;               // own body state as the HMI measures it (proprioception)
  double haptic_force_n = 0.0;  // felt at the torso
  double haptic_moment_nm = 0.0;
};

// What the operator intends this step.
struct Intent {
  double lean_rad = 0.0;  // lean target (the balance strategy tracks it)
  double yaw_rad = 0.0;   // torso yaw target
  std::array<std::array<double, kArmJoints>, kArms> arm_q_rad{};
  Mode u_s = Mode::kP, u_y = Mode::kP, u_a = Mode::kP;
};

class Pilot {
 public:
  virtual ~Pilot() = default;
  virtual void Act(const Observation& obs, Intent* intent) = 0;
};

// Holds the neutral stance: upright, facing forward, arms at their zero pose, all P.
class NeutralPilot final : public Pilot {
 public:
  void Act(const Observation& obs, Intent* intent) override;
};

// A person's balance on the HMI: a stiffness–damping posture controller about the lean
// target with gravity compensation, and the same about the yaw target.
struct BalanceParams {
  double pitch_omega_n = 3.0;  // rad/s; finite so the haptic force visibly moves the body
  double pitch_zeta = 0.9;
  double yaw_omega_n = 6.0;
  double yaw_zeta = 0.9;
};

struct OperatorEfforts {
  double ankle_torque_nm = 0.0;
  double yaw_moment_nm = 0.0;
};

OperatorEfforts Balance(const BalanceParams& p, double mass_kg, double com_height_m, double pitch_inertia,
                        double yaw_inertia, const HmiSample& self, const Intent& intent);

}  // namespace dlmsim::pilot

#endif  // DLMSIM_PILOT_PILOT_H_
