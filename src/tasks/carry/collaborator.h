// The collaborative carry's actor (paper §V-B): the human collaborator at the bar's far end,
// and the robot's latches on its handles. Acts on the world before each physics step: it
// writes the collaborator's hand (mocap), the wrench that hand applies to the bar
// (xfrc_applied) and the latches (latch.h). Nothing here allocates.
//
// The collaborator's arm is a spring–damper between the mocap hand and the bar's far end
// (translation and rotation), plus the feed-forward lift a person gives the weight they carry:
// all of the bar's weight until the robot has latched, then (over handover_s) only their end's
// static share. The hand either walks a trajectory (mode "lead": forward and back along the
// bar, then rotating the bar about the robot's grip) or moves with the force it feels (mode
// "follow": admittance, velocity = force / damping).
#ifndef DLMSIM_TASKS_CARRY_COLLABORATOR_H_
#define DLMSIM_TASKS_CARRY_COLLABORATOR_H_

#include <array>
#include <string>

#include <mujoco/mujoco.h>

#include "core/schema.h"
#include "plant/plant.h"
#include "world/scene.h"

namespace dlmsim::tasks::carry {

// The bar (scene "carry") and how the robot's hands latch onto it.
struct BarSettings {
  std::array<double, 3> pose{0.85, 0.0, 0.0};  // centre x, y (m) and yaw (deg); the handles face the robot
  double height_m = 0.30;                      // centre height above the floor
  double mass_kg = 0.8;                        // under 1 kg in the paper; inertia scales with it
  double capture_m = 0.04;                     // both hands this close to their handles: the latches close
  double release_m = 0.06;                     // a hand pulled this far from its grip point lets go
};

// The human collaborator at the bar's far end: a mocap hand coupled to the bar by a
// spring–damper (the arm's impedance). "lead": walks a scripted trajectory once the robot
// has latched; "follow": the hand moves with the force it feels (admittance).
struct CollaboratorSettings {
  std::string mode = "lead";
  double stiffness_n_m = 300.0;  // hand–bar translational impedance (a relaxed human arm)
  double damping_n_s_m = 30.0;
  double rot_stiffness_nm_rad = 15.0;  // wrist
  double rot_damping_nm_s_rad = 0.4;
  double handover_s = 1.0;  // after the latch: the robot takes its share of the bar's weight over this
  // lead: forward then back along the bar's axis, then the bar rotated +angle, −angle, 0 about the robot's grip.
  double wait_s = 1.5;  // after the latch, before the first move
  double forward_m = 0.8;
  double move_s = 4.0;
  double rotate_deg = 30.0;
  double rotate_s = 2.5;
  double pause_s = 1.0;
  // follow: hand velocity = felt force / admittance damping (and the same in yaw).
  double admittance_n_s_m = 25.0;
  double rot_admittance_nm_s_rad = 3.0;
  // follow: a collaborator who resists for a while — from resist_at_s after the latch, for
  // resist_s, they dig in: their admittance is resist_admittance_n_s_m (and the yaw
  // admittance scaled by the same factor), so the bar hardly moves however it is pushed or
  // pulled. resist_at_s < 0: never.
  double resist_at_s = -1.0;
  double resist_s = 3.0;
  double resist_admittance_n_s_m = 500.0;
};

// world.bar.* and world.collaborator.*, the carry tasks' own world keys.
struct CarryWorldSettings {
  BarSettings bar;
  CollaboratorSettings collaborator;
  void Declare(Schema* k);
};

// The bar's set-up: its mass (inertia scaled with it), the latches open, and where it starts
// with the collaborator's hand at its far end.
void EditBarModel(const BarSettings& bar, mjModel* m, const world::SceneIndex& w);
void PlaceBar(const BarSettings& bar, const mjModel* m, mjData* d, const world::SceneIndex& w);

// What the lead trajectory is doing (the windows of Fig. 6B's claims): moving the bar along
// its axis (forward or back), turning it about the robot's grip, pausing between moves; kNone
// before it starts (not latched, or waiting), after it ends, and in mode "follow".
enum class LeadPhase { kNone, kTranslate, kRotate, kPause };

class Collaborator {
 public:
  // `w` must hold a bar (a carry scene, after its set-up).
  Collaborator(const mjModel* m, const BarSettings& bar, const CollaboratorSettings& c, const world::SceneIndex& w,
               const plant::RobotIndex& robot);

  // Before mj_step: latch check, collaborator hand, interaction wrench.
  void Step(mjModel* m, mjData* d, double dt_s);

  // The lead trajectory's phase at time t_s (by the clock the trajectory runs on: from the
  // latch, after wait_s).
  LeadPhase Phase(double t_s) const;
  // Whether a following collaborator resists at time t_s (resist_at_s … + resist_s after the
  // latch, the window grown by after_s at its end); false in mode "lead" and before the latch.
  bool Resisting(double t_s, double after_s = 0.0) const;
  // How long the arm's spring takes to let go of what it held once the resistance ends: five
  // time constants of the hand's admittance against it, 5 (B + D) / K, s.
  double RelaxTime() const;

  bool latched() const { return latched_; }
  double latch_time_s() const { return latch_time_s_; }
  bool released() const { return released_; }
  // Distance of each latched hand from its grip point on the bar (m), last step.
  double stretch_m(int side) const { return stretch_m_[side]; }
  // The spring–damper force of the hand on the bar (world, N), without the feed-forward lift.
  const std::array<double, 3>& spring_force_n() const { return spring_n_; }

  // The latch rule alone: both hands within capture_m of their handles (world positions).
  static bool WithinCapture(const mjData* d, const world::SceneIndex& w, const plant::RobotIndex& robot,
                            double capture_m);

 private:
  void Latch(mjModel* m, const mjData* d);
  void CheckRelease(mjModel* m, const mjData* d);
  void MoveHand(mjData* d, double t_s, double dt_s);
  void StartTrajectory(const mjData* d);

  BarSettings bar_;
  CollaboratorSettings c_;
  bool follow_ = false;  // mode "follow" (admittance), else "lead" (the scripted trajectory)
  world::SceneIndex w_;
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

}  // namespace dlmsim::tasks::carry

#endif  // DLMSIM_TASKS_CARRY_COLLABORATOR_H_
