// A scenario: the task, the scene, the operator, the link, the feedback settings and what the
// grader checks. Loaded strictly from YAML; `--set` reaches every key. The keys every scenario
// has are declared here; the task named by `task:` declares its own (src/tasks/registry.cc),
// and a key of another task is an error that names the task that has it. The file format
// and every key: docs/design.md ("Scenario files").
#ifndef DLMSIM_SCENARIO_SCENARIO_H_
#define DLMSIM_SCENARIO_SCENARIO_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "control/impedance.h"
#include "core/schema.h"
#include "grading/criteria.h"
#include "grading/verdict.h"
#include "pilot/settings.h"
#include "tasks/task.h"
#include "world/scene.h"

namespace dlmsim::scenario {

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
  // "always", or "button": M_zH^fb only while the operator's moment-feedback button is on.
  std::string moment_switch = "always";
  double force_gain = 1.0;  // scales Eq. 4's DCM term; < 0 flips it (§V-C's sign, docs/carry_notes.md)
  bool force_contact_term = false;
};

struct Scenario {
  std::string file;  // where it was read from ("" for the built-in default)
  std::string name;
  std::string description;
  std::string task = "station_keeping";
  tasks::SettingsPtr task_settings;  // the task's own keys (its grading.* limits, its props)
  double duration_s = 30.0;
  std::uint64_t seed = 1;
  world::SceneSettings world;  // world.scene, world.robot/box/slot/obstacle/wall.*
  LinkConfig link;
  FeedbackConfig feedback;
  std::string pilot = "neutral";  // "neutral" or a pilot file (resolved to a path on load)
  pilot::PilotSettings operator_settings = pilot::UnsetSettings();  // operator.* overrides
  tasks::Push push;
  grading::CommonGrading grading;  // the grading.* keys every task has
  grading::Expectation expect;
  double video_rate_hz = 30.0;      // rate of the logged simulation states (states.bin)
  bool apply_switch_resets = true;  // controller.apply_switch_resets (ablation of Eq. 6/12)
  double watchdog_s = 0.1;          // controller.watchdog_s
  // controller.yaw_omega_n: PD_yaw bandwidth, rad/s. Stiff (the default) so a pushed box
  // cannot drag the heading round; a compliant follower carrying a bar turns with it.
  double yaw_omega_n = 25.0;
  // controller.arm_stiffness_n_m: π_A(D)'s Cartesian stiffness K_x (Eq. 14), the diagonal in
  // the torso frame (x forward, y left, z up), N/m.
  std::array<double, 3> arm_stiffness_n_m{control::kDefaultArmStiffnessNM, control::kDefaultArmStiffnessNM,
                                          control::kDefaultArmStiffnessNM};
  // safety.runaway_qvel: |qvel| bound (rad/s or m/s). Far above anything physical here (an
  // unloaded wheel of a fallen robot spins up to a few hundred rad/s under full torque).
  double runaway_qvel = 2000.0;
  // Test hooks (debug.*): provoke the failures the run must detect.
  double debug_kick_at_s = -1.0;
  double debug_kick_rad_s = 0.0;
  std::int64_t debug_nconmax = 0;  // caps MuJoCo's contact buffer (0: the scene's own)
};

// The task's settings as struct S (nullptr when the scenario's task has other settings).
template <typename S>
const S* TaskValues(const Scenario& s) {
  return tasks::ValuesOf<S>(s.task_settings.get());
}

// Declares every key of a scenario of task `s->task`, bound to `s` (whose task_settings must
// be that task's).
Schema ScenarioSchema(Scenario* s);

// Every key of every task, for checking keys before the task is known (batch files). The
// holder owns the settings the schema's keys are bound to.
struct AnyTaskSchema {
  Scenario scratch;
  std::vector<std::unique_ptr<tasks::TaskSettings>> settings;
  Schema schema;
};
std::unique_ptr<AnyTaskSchema> MakeAnyTaskSchema();

// The context a task is built with (MakeTask).
tasks::TaskContext ContextOf(const Scenario& s);

// Loads `path` (or the built-in default when empty) and applies `overrides` ("key=value").
// Throws InputError naming the file, line and key on any problem.
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides);

// A name for outputs: the file's stem, or the scenario's `name` key if given.
std::string ScenarioName(const Scenario& s);

// The scenario as a document of every key's effective value, the --set overrides applied and
// `name` set to ScenarioName(s); values left to the pilot file (NaN) stay unset. `pilot` is
// written as `pilot_ref` (the run directory's copy of the file). LoadScenario of it, with the
// pilot file at `pilot_ref`, gives the same settings: `dlmsim run RUN_DIR/scenario.resolved.yaml`
// repeats the run bit for bit.
std::string ResolvedScenarioYaml(const Scenario& s, const std::string& pilot_ref);

}  // namespace dlmsim::scenario

#endif  // DLMSIM_SCENARIO_SCENARIO_H_
