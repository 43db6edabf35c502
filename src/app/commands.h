// The dlmsim subcommands (docs/design.md, "Run outputs"). Each returns the process exit code.
#ifndef DLMSIM_APP_COMMANDS_H_
#define DLMSIM_APP_COMMANDS_H_

#include <chrono>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace dlmsim::app {

using Json = nlohmann::ordered_json;

struct RunOptions {
  std::string scenario;  // empty: the default scenario
  std::string out_dir;   // empty: results/<scenario>-<UTC timestamp>/
  std::vector<std::string> overrides;
  std::string save_model;
  std::string pilot;         // --pilot: a pilot file or a recorded trace (overrides the scenario's)
  std::string record_trace;  // --record-trace: write the HMI samples sent over the link
  double until_s = -1.0;     // --until: stop after this much simulated time (a quit live session)
  bool quiet = false;
  bool full_duration = false;  // --full-duration: do not end once the task has settled
};

int RunCommand(const RunOptions& o);

// A finished run as `dlmsim run` writes it: summary.json (with `extra`'s keys added at the top
// level), log.csv, states.bin and model.xml in out_dir, atomically, and the verdict table on
// stdout unless quiet. Returns the exit code the verdict gives (0 pass, 1 fail, 3 error).
struct RunOutput {
  std::string out_dir;
  const scenario::Scenario* scenario = nullptr;
  const sim::Simulation* simulation = nullptr;
  const sim::RunResult* result = nullptr;
  std::vector<std::string> overrides;
  std::chrono::steady_clock::time_point wall_start;  // summary.json's wall_time_s runs from here to its write
  bool quiet = false;
  Json extra = Json::object();
  // The run's streamed outputs (dlmsim run, dlmsim live): sealed, then renamed into place
  // with the rest. Null: the log and states are written from memory (a Simulation without
  // SimOptions::out_dir).
  sim::Simulation* streams = nullptr;
};
int WriteRun(const RunOutput& o);

struct GainsOptions {
  std::string scenario;
  std::vector<std::string> overrides;
  bool json = false;
};
int GainsCommand(const GainsOptions& o);

int ValidateCommand(const std::vector<std::string>& files);

// The scenario `dlmsim run` uses when none is named.
std::string DefaultScenarioPath();

}  // namespace dlmsim::app

#endif  // DLMSIM_APP_COMMANDS_H_
