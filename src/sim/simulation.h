// One closed-loop run (docs/design.md, "Data flow"): pilot → HMI pendulum → link →
// controller → plant → feedback → link → HMI, with the task's actors acting on the world and
// its grader watching world truth. A run is a pure function of (scenario, pilot, seed):
// nothing here reads the clock or a global.
#ifndef DLMSIM_SIM_SIMULATION_H_
#define DLMSIM_SIM_SIMULATION_H_

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "control/robot_controller.h"
#include "control/robot_model.h"
#include "grading/criteria.h"
#include "grading/report.h"
#include "grading/verdict.h"
#include "hmi/link.h"
#include "hmi/operator_pendulum.h"
#include "pilot/pilot.h"
#include "pilot/sample_source.h"
#include "pilot/scripted.h"
#include "pilot/trace.h"
#include "plant/plant.h"
#include "scenario/scenario.h"
#include "sim/log.h"
#include "sim/state_log.h"
#include "tasks/task.h"
#include "world/scene.h"

namespace dlmsim::sim {

struct Paths {
  std::string model_dir;  // compiled scenes (scene_*.xml, satyrr.xml, hmi.xml)
  std::string urdf;       // the controller's robot description
};

// Default paths baked in at build time (the build tree's models/, the source URDF).
Paths DefaultPaths();

// How a run reads the scenario's `pilot`: a name ending in .csv is a recorded trace, anything
// else a pilot (a YAML file, or 'neutral').
bool IsTraceFile(const std::string& pilot);
// Reads the scenario's operator as a run would, without simulating (dlmsim validate):
// InputError naming the file, line and key.
void CheckOperatorFile(const scenario::Scenario& s);

struct RunResult {
  grading::GradeReport report;
  grading::Verdict verdict;
  double sim_time_s = 0.0;  // when the run ended
  // Why it ended then: "duration" (it ran its duration_s), "settled" (the task said no
  // criterion could change any more: settled_reason says why), or "error".
  std::string end_reason = "duration";
  std::string settled_reason;
  bool error = false;  // the run could not continue (divergence, an interrupt, a full disk)
  std::string error_reason;
  // A streamed output could not be written (a full disk): its record is incomplete, so
  // nothing of the run should be put under a final name.
  bool output_failed = false;
  std::vector<control::SwitchEvent> switches;
  std::vector<control::FeedbackToggle> feedback_toggles;  // the moment-feedback button's
};

struct SimOptions {
  bool record_trace = false;   // keep the HMI samples sent over the link (trace CSV)
  bool full_duration = false;  // run to duration_s even once the task has settled
  // The operator, instead of the scenario's `pilot` (not owned; must outlive the
  // Simulation). At most one: a pilot acts on the simulated HMI pendulum (a person at a
  // keyboard or gamepad), a sample source is an HMI of its own (a real one over the network).
  pilot::Pilot* pilot = nullptr;
  pilot::SampleSource* samples = nullptr;
  // Stream log.csv and states.bin into this directory as the run goes, each under its
  // .partial name until CommitOutputs() (empty: keep them in memory, log().ToCsv()).
  std::string out_dir;
  // With record_trace: stream the trace to this file the same way (empty: in memory).
  std::string trace_path;
  // Read once per step: nonzero (a signal number) ends the run at the next step as
  // interrupted. Not owned; set by the caller's signal handler.
  const std::atomic<int>* stop_signal = nullptr;
};

class Simulation {
 public:
  Simulation(const scenario::Scenario& s, const Paths& paths, const SimOptions& options = {});

  // Runs to the scenario's duration, or until the task has settled (SimOptions::full_duration
  // off) or the state goes bad. Fills the log as it goes. `each_second`, when given, is
  // called with the simulated time after every simulated second (for a progress line: the
  // loop itself never reads the clock).
  RunResult Run(const std::function<void(double sim_time_s)>& each_second = {});
  // Streamed outputs (SimOptions::out_dir, trace_path): Seal finishes writing them all
  // (RuntimeError naming a file that cannot be finished), Commit then renames each into
  // place, Discard removes them. Nothing is renamed before everything is sealed.
  void SealOutputs();
  void CommitOutputs();
  void DiscardOutputs();
  // Removes the streamed trace only: a recording without a tick (a live session whose clock
  // never started) is none, and a header alone would not read as a trace.
  void DiscardTrace();
  // One 1 ms step of the whole loop (exposed for benchmarks, tests and the live loop).
  void Step();
  // A loop of its own (dlmsim live) steps, checks and finishes as Run does: why the state
  // after the last Step cannot go on ("simulation stopped at t = ...: ..."), or empty; and the
  // grading of the steps taken so far, as a run that stopped there (error: HealthError's).
  std::string HealthError() const;
  // Why the run must end now for an outside reason, or empty: a stop signal
  // (SimOptions::stop_signal: "interrupted at t = ... s (SIGTERM)", end_reason interrupted)
  // or a streamed output that could not be written (a full disk: RunResult::output_failed).
  std::string StopError();
  // Why the task's verdict can no longer change (Task::Settled), or null; always null when
  // the run goes to its full duration.
  const char* SettledReason() const;
  RunResult Finish(const std::string& error, const char* settled = nullptr);
  long total_steps() const;  // the scenario's duration in steps

  const Log& log() const { return log_; }
  const StateLog& state_log() const { return state_log_; }
  const plant::Plant& plant() const { return *plant_; }
  plant::Plant& mutable_plant() { return *plant_; }
  const control::RobotController& controller() const { return *controller_; }
  const control::RobotModel& robot_model() const { return robot_model_; }
  const hmi::OperatorPendulum& hmi() const { return hmi_; }
  const tasks::Task& task() const { return *task_; }
  const world::SceneIndex& scene() const { return scene_; }
  // The scripted pilot of the scenario (null when a trace, or an injected operator, drives the run).
  const pilot::ScriptedPilot* pilot() const { return scripted_.get(); }
  // The HMI samples that went over the link (with --record-trace), one per 200 Hz tick.
  const std::vector<HmiSample>& recorded_trace() const { return recorded_; }
  // Per recorded tick: 1 when a sample went over the link, 0 when the operator had none.
  const std::vector<std::uint8_t>& recorded_fresh() const { return recorded_fresh_; }
  // Ticks recorded so far, and how many of them stale (fresh 0), in memory or streamed.
  std::int64_t recorded_ticks() const { return recorded_ticks_; }
  std::int64_t recorded_stale_ticks() const { return recorded_stale_ticks_; }
  // Operator samples sent over the link so far (the uplink's last seq).
  std::uint32_t samples_sent() const { return uplink_seq_; }
  // The operator arrives as HMI samples (a trace, or SimOptions::samples).
  bool replaying() const { return samples_ != nullptr; }
  double time_s() const { return plant_->time_s(); }

 private:
  void Record(const world::TruePose& pose);  // pose: the robot base after this step
  void RecordState();
  // The reason the run cannot go on, or nullptr when the state is healthy.
  const char* CheckHealth() const;
  void RecordTraceSample(const HmiSample& sample, bool fresh);
  bool kicked_ = false;
  bool interrupted_ = false;

  scenario::Scenario scenario_;
  // The HMI model is loaded before the scene so that the scene is MuJoCo's "last loaded
  // XML", which mj_saveLastXML writes (model.xml, --save-model).
  hmi::OperatorPendulum hmi_;
  control::RobotModel robot_model_;
  std::unique_ptr<plant::Plant> plant_;
  world::SceneIndex scene_;
  std::unique_ptr<tasks::Task> task_;  // its actors act on the world; its grader watches it
  std::unique_ptr<control::RobotController> controller_;
  hmi::Link link_;
  std::unique_ptr<pilot::ScriptedPilot> scripted_;  // the scenario's pilot, when it names one
  std::unique_ptr<pilot::TraceSource> trace_;       // the scenario's recorded trace, when it names one
  pilot::Pilot* pilot_ = nullptr;                   // the operator as intent (scripted_ or injected) ...
  pilot::SampleSource* samples_ = nullptr;          // ... or as HMI samples (trace_ or injected)
  bool fresh_ = false;                              // samples_ gave a new sample since the last link tick
  SimOptions options_;
  std::vector<HmiSample> recorded_;
  std::vector<std::uint8_t> recorded_fresh_;
  std::int64_t recorded_ticks_ = 0;
  std::int64_t recorded_stale_ticks_ = 0;
  StreamedFile trace_file_;               // the recorded trace, when streamed
  std::vector<pilot::Observation> seen_;  // world snapshots for the reaction delay
  world::TruePoseMemo pose_;              // the base pose of the present state, for the view and the grader
  long delay_steps_ = 0;
  std::unique_ptr<pilot::BalanceStrategy> balance_;
  grading::CommonMetrics common_;
  Log log_;
  StateLog state_log_;
  long state_every_ = 33;  // physics steps per logged state frame

  long step_ = 0;
  double dt_s_ = 0.001;
  RobotSensors sensors_;
  Command command_;
  HmiSample operator_sample_;    // what the HMI measured this step (operator side)
  HapticFeedback feedback_out_;  // what the robot side computed this step
  pilot::Intent intent_;
  std::uint32_t uplink_seq_ = 0, downlink_seq_ = 0;
  int log_every_ = 5;
};

}  // namespace dlmsim::sim

#endif  // DLMSIM_SIM_SIMULATION_H_
