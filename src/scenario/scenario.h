// A scenario (DESIGN.md §5): the world, the operator, the link, the feedback settings and
// what the grader checks. Loaded strictly from YAML; `--set` reaches every key.
#ifndef DLMSIM_SCENARIO_SCENARIO_H_
#define DLMSIM_SCENARIO_SCENARIO_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/schema.h"
#include "pilot/settings.h"

namespace dlmsim::scenario {

struct BoxSettings {
  double mass_kg = 10.5;
  double friction = 0.35;
  std::array<double, 3> pose{0.7, 0.0, 0.0};  // x, y, yaw_deg
};

// Collaborative carry (paper §V-B, scene "carry"): the bar and how the robot's hands latch.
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
};

struct Push {
  double t_s = -1.0;  // < 0: no push
  double duration_s = 0.2;
  std::array<double, 3> force_n{0.0, 0.0, 0.0};  // world frame, at the torso CoM
};

struct LinkConfig {
  double delay_ms = 0.0;
  double jitter_ms = 0.0;
  double loss = 0.0;
  double outage_start_s = -1.0;
  double outage_duration_s = 0.0;
};

struct FeedbackConfig {
  double moment_gain = 0.5;  // K_fb (Eq. 26); 0 turns moment feedback off
  std::string moment_mode = "contact_only";
  double force_gain = 1.0;
  bool force_contact_term = false;
};

// Limits the station-keeping grader checks (others join as tasks are added).
struct GradingConfig {
  double upright_pitch_rad = 0.3;
  double drift_m = 0.02;
  double recover_by_s = 20.0;
  double recover_tol_m = 0.05;
  double bumpless_nm = 1.0;       // torque jump allowed beyond the new law's own demand
  double haptic_force_n = 400.0;  // HMI limits the run is held to
  double haptic_moment_nm = 20.0;
  double steady_from_s = -1.0;  // window for steady-state checks (velocity, yaw tracking)
  double steady_to_s = -1.0;
  double speed_tol = 0.10;   // relative speed error allowed (velocity tracking)
  double rest_tol_m = 0.05;  // stop within this of where the lean ended
  double turn_deg = 360.0;   // turn in place: at least this much
  double settle_s = 2.0;     // heading settles within this after D→P
  double settle_rate_rad_s = 0.05;
  double heading_jump_deg = 1.0;
  double yaw_track_deg = 3.0;
  double oppose_fraction = 0.9;     // dcm push: share of leaning contact time F_xH < 0
  double box_travel_m = 0.5;        // box push: the box moves at least this far
  double box_turn_deg = 10.0;       // ... and turns at least this much
  double fidelity_r = 0.8;          // feedback_fidelity: estimated vs true z-moment correlation
  double fidelity_force_rms = 0.2;  // ... and hand-force error RMS / RMS force while in contact
  // Box slotting: the box ends in the bay (corners outside it by at most slot_tol_m, which
  // allows for contact penetration into the walls), its back face within seat_tol_m of the
  // backrest, at rest (mean speed over the last 0.5 s), in place by time_limit_s (< 0: duration_s).
  double slot_tol_m = 0.002;
  double seat_tol_m = 0.03;
  double rest_speed_m_s = 0.01;
  double time_limit_s = -1.0;
  bool fidelity = false;  // also grade feedback_fidelity (as box_push does)
  // Collaborative carry: horizontal force at the collaborator's hand after the latch.
  double interaction_peak_n = 15.0;
  double interaction_rms_n = 6.0;
  double follow_corr = 0.9;   // robot base vs collaborator hand displacement correlation
  double latch_by_s = 10.0;   // both hands latched by this time
  double arc_radius_m = 1.5;  // leader: the bar centre's intended arc (turning left for arc_deg > 0)
  double arc_deg = 60.0;      // ... swept at least this far
  double path_rms_m = 0.15;   // ... with this RMS distance from the arc
};

struct Expectation {
  std::string verdict;  // "" (none), "pass" or "fail"
  std::vector<std::string> failing;
};

struct Scenario {
  std::string file;  // where it was read from ("" for the built-in default)
  std::string name;
  std::string description;
  std::string task = "station_keeping";
  double duration_s = 30.0;
  std::uint64_t seed = 1;
  std::string scene = "box";
  std::array<double, 3> robot_pose{0.0, 0.0, 0.0};  // x, y, yaw_deg
  BoxSettings box;
  std::array<double, 3> slot_pose{2.5, 0.7, 25.0};
  BarSettings bar;
  CollaboratorSettings collaborator;
  std::array<double, 3> obstacle_pose{0.0, -20.0, 0.0};
  std::array<double, 3> wall_pose{0.0, 20.0, 0.0};  // a fixed wall (parked out of the way)
  LinkConfig link;
  FeedbackConfig feedback;
  std::string pilot = "neutral";  // "neutral" or a pilot file (resolved to a path on load)
  pilot::PilotSettings operator_settings = pilot::UnsetSettings();  // operator.* overrides
  Push push;
  GradingConfig grading;
  Expectation expect;
  double video_rate_hz = 30.0;
  bool apply_switch_resets = true;  // controller.apply_switch_resets (ablation of Eq. 6/12)
  double watchdog_s = 0.1;          // controller.watchdog_s
  // controller.yaw_omega_n: PD_yaw bandwidth, rad/s. Stiff (the default) so a pushed box
  // cannot drag the heading round; a compliant follower carrying a bar turns with it.
  double yaw_omega_n = 25.0;
  // safety.runaway_qvel: |qvel| bound (rad/s or m/s). Far above anything physical here (an
  // unloaded wheel of a fallen robot spins up to a few hundred rad/s under full torque).
  double runaway_qvel = 2000.0;
  // Test hooks (debug.*): provoke the failures the run must detect.
  double debug_kick_at_s = -1.0;
  double debug_kick_rad_s = 0.0;
  std::int64_t debug_nconmax = 0;  // rate of the logged simulation states (states.bin)
};

// Declares every key of a scenario, bound to `s`.
Schema ScenarioSchema(Scenario* s);

// Loads `path` (or the built-in default when empty) and applies `overrides` ("key=value").
// Throws InputError naming the file, line and key on any problem.
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides);

// A name for outputs: the file's stem, or the scenario's `name` key if given.
std::string ScenarioName(const Scenario& s);

}  // namespace dlmsim::scenario

#endif  // DLMSIM_SCENARIO_SCENARIO_H_
