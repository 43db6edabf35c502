// The collaborative-carry world (paper §V-B): the human collaborator at the bar's far end and
// the robot's latches on its handles. World-side, stepped by the loop before each physics
// step; it writes the collaborator's hand (mocap), the wrench that hand applies to the bar
// (xfrc_applied) and the latch switches (m->eq_active). Nothing here allocates.
//
// The collaborator's arm is a spring–damper between the mocap hand and the bar's far end
// (translation and rotation), plus the feed-forward lift a person gives the weight they carry:
// all of the bar's weight until the robot has latched, then (over handover_s) only their end's
// static share. The hand either walks a trajectory (mode "lead": forward and back along the
// bar, then rotating the bar about the robot's grip) or moves with the force it feels (mode
// "follow": admittance, velocity = force / damping).
#ifndef DLMSIM_SCENARIO_CARRY_H_
#define DLMSIM_SCENARIO_CARRY_H_

#include <array>

#include <mujoco/mujoco.h>

#include "plant/plant.h"
#include "scenario/scenario.h"
#include "scenario/world.h"

namespace dlmsim::scenario {

class CarryWorld {
 public:
  // `w` must hold a bar (ResolveWorld on a carry scene, after SetUpWorld).
  CarryWorld(const mjModel* m, const BarSettings& bar, const CollaboratorSettings& c, const WorldIndex& w,
             const plant::RobotIndex& robot);

  // Before mj_step: latch check, collaborator hand, interaction wrench.
  void Step(mjModel* m, mjData* d, double dt_s);

  bool latched() const { return latched_; }
  double latch_time_s() const { return latch_time_s_; }
  bool released() const { return released_; }
  // Distance of each latched hand from its grip point on the bar (m), last step.
  double stretch_m(int side) const { return stretch_m_[side]; }
  // The spring–damper force of the hand on the bar (world, N), without the feed-forward lift.
  const std::array<double, 3>& spring_force_n() const { return spring_n_; }

  // The latch rule alone: both hands within capture_m of their handles (world positions).
  static bool WithinCapture(const mjData* d, const WorldIndex& w, const plant::RobotIndex& robot, double capture_m);

 private:
  void Latch(mjModel* m, const mjData* d);
  void CheckRelease(mjModel* m, const mjData* d);
  void MoveHand(mjData* d, double t_s, double dt_s);
  void StartTrajectory(const mjData* d);

  BarSettings bar_;
  CollaboratorSettings c_;
  WorldIndex w_;
  plant::RobotIndex robot_;
  bool latched_ = false, released_ = false;
  double latch_time_s_ = -1.0;
  std::array<double, 2> stretch_m_{0.0, 0.0};
  std::array<double, 3> spring_n_{0.0, 0.0, 0.0};
  // Lead trajectory, fixed when it starts: the hand's start position and yaw, the bar's
  // axis then (unit, horizontal) and the pivot of the rotations (the robot's grip midpoint).
  bool trajectory_started_ = false;
  double hand0_[3] = {0.0, 0.0, 0.0}, yaw0_rad_ = 0.0, axis_[2] = {1.0, 0.0};
  bool pivot_set_ = false;
  double pivot_[2] = {0.0, 0.0}, rot_hand0_[2] = {0.0, 0.0};
  // The hand's velocity (world) and yaw rate as the mocap is moved, for the damping terms.
  double hand_vel_[3] = {0.0, 0.0, 0.0}, hand_yaw_rad_ = 0.0, hand_yaw_rate_ = 0.0;
  // Last step's spring force and wrist yaw moment without the hand-velocity terms (admittance).
  double elastic_n_[3] = {0.0, 0.0, 0.0}, elastic_tz_nm_ = 0.0;
  double lift_share_ = 1.0;  // the collaborator's static share of the bar's weight once latched
};

}  // namespace dlmsim::scenario

#endif  // DLMSIM_SCENARIO_CARRY_H_
