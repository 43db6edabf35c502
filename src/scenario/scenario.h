// A scenario (DESIGN.md §5): the world, the operator, the link, the feedback settings and
// what the grader checks. Loaded strictly from YAML; `--set` reaches every key.
#ifndef DLMSIM_SCENARIO_SCENARIO_H_
#define DLMSIM_SCENARIO_SCENARIO_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/schema.h"

namespace dlmsim::scenario {

struct BoxSettings {
  double mass_kg = 10.5;
  double friction = 0.35;
  std::array<double, 3> pose{0.7, 0.0, 0.0};  // x, y, yaw_deg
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
  std::array<double, 3> obstacle_pose{0.0, -20.0, 0.0};
  LinkConfig link;
  FeedbackConfig feedback;
  std::string pilot = "neutral";
  Push push;
  GradingConfig grading;
  Expectation expect;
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
