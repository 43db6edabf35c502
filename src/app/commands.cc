#include "app/commands.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <set>
#include <sstream>

#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include "app/interrupt.h"
#include "batch/plan.h"
#include "control/cart_pole.h"
#include "control/robot_controller.h"
#include "core/build_info.h"
#include "core/error.h"
#include "core/output.h"
#include "core/progress_line.h"
#include "pilot/scripted.h"
#include "pilot/trace.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace dlmsim::app {
namespace {

// The run directory's own copy of its inputs: scenario.resolved.yaml and the pilot file (or
// trace) it names, as pilot.yaml (pilot.csv), so the directory repeats the run from anywhere.
// Written under temporary names, each added to `files` as {final, temporary} as it is made:
// WriteRun renames them into place with the run's other files.
void WriteRunInputs(const scenario::Scenario& s, const std::string& out_dir,
                    std::vector<std::pair<std::string, std::string>>* files) {
  std::string pilot_ref = s.pilot;
  if (s.pilot != "neutral") {
    pilot_ref = "pilot" + std::filesystem::path(s.pilot).extension().string();
    const std::string copy = out_dir + "/" + pilot_ref;
    files->push_back({copy, CopyFileToTemp(s.pilot, copy)});
  }
  const std::string resolved = out_dir + "/scenario.resolved.yaml";
  files->push_back({resolved, WriteFileToTemp(resolved, scenario::ResolvedScenarioYaml(s, pilot_ref))});
}

// FNV-1a over the files that define the robot and world: a cheap, stable model hash.
std::string ModelHash(const std::vector<std::string>& files) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    for (const unsigned char c : ss.str()) {
      h ^= c;
      h *= 1099511628211ULL;
    }
  }
  char buf[24];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

Json MatrixJson(const Eigen::MatrixXd& m) {
  Json rows = Json::array();
  for (int i = 0; i < m.rows(); ++i) {
    Json row = Json::array();
    for (int j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

void PrintTable(const std::string& name, const sim::RunResult& r, const std::string& out_dir, std::ostream& os) {
  os << "scenario " << name << "  (" << r.sim_time_s << " s simulated";
  if (r.end_reason == "settled") os << ", then settled: " << r.settled_reason;
  os << ")\n";
  // The name column is as wide as the longest criterion's name (at least 22), so the columns
  // after it line up.
  int name_w = 22;
  for (const auto& c : r.report.criteria) name_w = std::max(name_w, static_cast<int>(c.name.size()));
  char line[512];
  std::snprintf(line, sizeof(line), "  %-*s %-6s %12s %12s  %-18s %s\n", name_w, "criterion", "result", "value",
                "limit", "unit", "what the value measures");
  os << line;
  for (const auto& c : r.report.criteria) {
    std::snprintf(line, sizeof(line), "  %-*s %-6s %12.4g %12.4g  %-18s ", name_w, c.name.c_str(),
                  c.pass ? "PASS" : "FAIL", c.value, c.limit, c.unit.c_str());
    os << line << c.description << "\n";
  }
  std::string verdict = r.error ? "error" : r.verdict.verdict;
  os << "verdict: " << verdict;
  if (r.error)
    os << " (" << r.error_reason << ")";
  else if (!r.verdict.reason.empty())
    os << " (" << r.verdict.reason << ")";
  os << "\nresults: " << out_dir << "\n";
}

}  // namespace

// The default run is the paper's headline task: box slotting, destination 1, the 10.5 kg box.
std::string DefaultScenarioPath() { return ThisBuild().source_dir + "/scenarios/box_slot_d1_10.5kg.yaml"; }

int RunCommand(const RunOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  const std::string path = o.scenario.empty() ? DefaultScenarioPath() : o.scenario;
  std::vector<std::string> overrides = o.overrides;
  if (!o.pilot.empty()) {
    // --pilot names a file from where the command runs; its error names the option, not the
    // override it becomes.
    std::error_code ec;
    if (o.pilot == "neutral") {
      overrides.push_back("pilot=neutral");
    } else if (!std::filesystem::is_regular_file(o.pilot, ec)) {
      throw InputError("--pilot: no pilot file " + Quoted(o.pilot) +
                       " (expected 'neutral', a pilot YAML file or a recorded trace .csv)");
    } else {
      overrides.push_back("pilot=" + std::filesystem::absolute(o.pilot).lexically_normal().string());
    }
  }
  if (o.until_s != -1.0 && !(o.until_s > 0.0 && o.until_s < 1e7)) {
    throw InputError("--until: expected a simulated time in seconds > 0, got " + std::to_string(o.until_s));
  }
  const scenario::Scenario s = scenario::LoadScenario(path, overrides);
  const std::string name = scenario::ScenarioName(s);
  const std::string out_dir =
      o.out_dir.empty() ? ThisBuild().source_dir + "/results/" + name + "-" + UtcStamp() : o.out_dir;
  std::error_code exists_ec;
  const bool out_dir_existed = std::filesystem::exists(out_dir, exists_ec);
  EnsureWritableDir(out_dir);  // before the simulation starts: fail fast on a bad output

  const sim::Paths paths = sim::DefaultPaths();
  if (!o.record_trace.empty()) {
    EnsureWritableDir(std::filesystem::path(o.record_trace).parent_path().empty()
                          ? std::string(".")
                          : std::filesystem::path(o.record_trace).parent_path().string());
  }
  // From here SIGINT/SIGTERM end the run at its next step (app/interrupt.h).
  const InterruptWatch interrupts;
  sim::SimOptions sim_options;
  sim_options.record_trace = !o.record_trace.empty();
  sim_options.full_duration = o.full_duration;
  sim_options.out_dir = out_dir;  // log.csv, states.bin (and the trace) streamed as the run goes
  sim_options.trace_path = o.record_trace;
  sim_options.stop_signal = interrupts.flag();
  // The set-up's own checks (the pilot or trace file, the model) refuse a run like the
  // scenario's do: with no output directory left behind by it.
  std::optional<sim::Simulation> simulation_slot;
  try {
    simulation_slot.emplace(s, paths, sim_options);
  } catch (const InputError&) {
    std::error_code rm;
    if (!out_dir_existed) std::filesystem::remove_all(out_dir, rm);
    throw;
  }
  sim::Simulation& simulation = *simulation_slot;
  if (!o.save_model.empty()) {
    char err[512] = "";
    const std::string tmp = o.save_model + ".tmp";
    if (!mj_saveLastXML(tmp.c_str(), simulation.plant().model(), err, sizeof(err)) ||
        std::rename(tmp.c_str(), o.save_model.c_str()) != 0) {
      throw InputError(o.save_model + ": cannot save the compiled model: " + err);
    }
  }
  sim::RunResult r;
  try {
    if (o.until_s >= 0.0) {
      // As Run, for the steps until then (1 ms each: the simulation insists): what a live session
      // that was quit ran.
      const long steps = std::min(simulation.total_steps(), std::lround(o.until_s / 0.001));
      std::string error;
      for (long i = 0; i < steps && error.empty(); ++i) {
        simulation.Step();
        error = simulation.HealthError();
        if (error.empty()) error = simulation.StopError();
      }
      r = simulation.Finish(error);
    } else {
      // On a terminal, the simulated time and an ETA while it runs (nothing when piped).
      ProgressLine progress(stdout, !o.quiet);
      r = simulation.Run([&](double t_s) { progress.Update("t =", t_s, s.duration_s, "s"); });
    }
  } catch (const RuntimeError& e) {
    r.error = true;
    r.error_reason = e.what();
  }
  if (r.output_failed) {
    // A full disk mid-run: the record is incomplete, so nothing of it takes a final name and
    // what the directory held before stays as it was.
    simulation.DiscardOutputs();
    throw RuntimeError(r.error_reason);
  }
  // The trace is streamed (SimOptions::trace_path) and committed with the rest.
  RunOutput out{out_dir, &s, &simulation, &r, overrides, wall_start, o.quiet, Json::object()};
  out.streams = &simulation;
  return WriteRun(out);
}

int WriteRun(const RunOutput& o) {
  const scenario::Scenario& s = *o.scenario;
  const sim::Simulation& simulation = *o.simulation;
  const sim::RunResult& r = *o.result;
  const std::string name = scenario::ScenarioName(s);
  const sim::Paths paths = sim::DefaultPaths();
  Json j;
  j["scenario"] = name;
  j["scenario_file"] = s.file;
  j["scenario_resolved"] = "scenario.resolved.yaml";  // beside this file: repeats the run
  j["verdict"] = r.error ? "error" : r.verdict.verdict;
  j["reason"] = r.error ? r.error_reason : r.verdict.reason;
  if (!s.expect.verdict.empty()) {
    j["expect"] = {{"verdict", s.expect.verdict}, {"failing", s.expect.failing}, {"met", r.verdict.expectation_met}};
  }
  Json crit = Json::array();
  for (const auto& c : r.report.criteria) {
    Json cj = {{"name", c.name},   {"pass", c.pass}, {"value", c.value},
               {"limit", c.limit}, {"unit", c.unit}, {"description", c.description}};
    if (!c.pass) cj["reason"] = c.reason;
    crit.push_back(cj);
  }
  j["criteria"] = crit;
  Json metrics = Json::object();
  for (const auto& [k, v] : r.report.metrics) metrics[k] = v;
  j["metrics"] = metrics;
  Json sw = Json::array();
  const char* mapping[3] = {"s", "y", "a"};
  for (const auto& e : r.switches) {
    sw.push_back({{"t", e.time_s},
                  {"mapping", mapping[static_cast<int>(e.mapping)]},
                  {"from", e.from == Mode::kP ? "P" : "D"},
                  {"to", e.to == Mode::kP ? "P" : "D"},
                  {"torque_before_nm", e.torque_before_nm},
                  {"torque_after_nm", e.torque_after_nm}});
  }
  j["switches"] = sw;
  // The moment-feedback button's every change, as the controller received it.
  Json fb = Json::array();
  for (const auto& e : r.feedback_toggles) fb.push_back({{"t", e.time_s}, {"on", e.on}});
  j["feedback_button"] = fb;
  // Bounded records that filled up (each also fails the criterion that read it); [] normally.
  Json overflows = Json::array();
  for (const auto& ov : r.report.overflows) {
    overflows.push_back(
        {{"buffer", ov.buffer}, {"capacity", ov.capacity}, {"dropped", ov.dropped}, {"first_t_s", ov.first_t_s}});
  }
  j["overflows"] = overflows;
  j["sim_time_s"] = r.sim_time_s;
  j["ended_at_s"] = r.sim_time_s;
  j["end_reason"] = r.end_reason;  // duration | settled | interrupted | error
  if (r.end_reason == "settled") j["settled"] = r.settled_reason;
  j["duration_s"] = s.duration_s;
  j["seed"] = s.seed;
  j["overrides"] = o.overrides;
  j["pilot"] = s.pilot;
  // Names for the log's pilot_phase column (empty when a trace drove the run).
  j["pilot_phases"] = simulation.pilot() ? simulation.pilot()->PhaseNames() : std::vector<std::string>{};
  j["versions"] = {{"dlmsim", ThisBuild().version}, {"mujoco", mj_versionString()}};
  j["model_hash"] = ModelHash({paths.model_dir + "/satyrr.xml", paths.model_dir + "/scene_" + s.world.scene + ".xml",
                               paths.model_dir + "/hmi.xml", paths.urdf});
  for (const auto& [k, v] : o.extra.items()) j[k] = v;

  // Every file is written in full under a temporary name before any is renamed into place,
  // so a disk that fills now leaves the directory as it was; summary.json goes last.
  const std::string model_tmp = o.out_dir + "/model.xml.tmp";
  std::string log_tmp, states_tmp, summary_tmp;
  std::vector<std::pair<std::string, std::string>> inputs;  // {final, temporary}
  try {
    WriteRunInputs(s, o.out_dir, &inputs);
    if (o.streams) {
      o.streams->SealOutputs();
    } else {  // kept in memory
      log_tmp = WriteFileToTemp(o.out_dir + "/log.csv", simulation.log().ToCsv());
      states_tmp = WriteFileToTemp(o.out_dir + "/states.bin", simulation.state_log().Serialize());
    }
    char err[512] = "";
    // The exact compiled model of the run, so `dlmsim render` replays states against it.
    if (!mj_saveLastXML(model_tmp.c_str(), simulation.plant().model(), err, sizeof(err))) {
      throw RuntimeError(o.out_dir + "/model.xml: cannot save the compiled model: " + err);
    }
    // The whole run's wall time: loading, set-up, the loop and the writes above (run_bench
    // compares it with bare MuJoCo).
    j["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - o.wall_start).count();
    summary_tmp = WriteFileToTemp(o.out_dir + "/summary.json", j.dump(2) + "\n");
    if (o.streams) o.streams->CommitOutputs();
    if (!log_tmp.empty()) RenameIntoPlace(log_tmp, o.out_dir + "/log.csv");
    if (!states_tmp.empty()) RenameIntoPlace(states_tmp, o.out_dir + "/states.bin");
    RenameIntoPlace(model_tmp, o.out_dir + "/model.xml");
    for (const auto& [final_path, tmp] : inputs) RenameIntoPlace(tmp, final_path);
    RenameIntoPlace(summary_tmp, o.out_dir + "/summary.json");
  } catch (...) {
    if (o.streams) o.streams->DiscardOutputs();
    for (const std::string& tmp : {log_tmp, states_tmp, model_tmp, summary_tmp}) {
      if (!tmp.empty()) std::remove(tmp.c_str());
    }
    for (const auto& input : inputs) std::remove(input.second.c_str());
    throw;
  }
  if (!o.quiet) PrintTable(name, r, o.out_dir, std::cout);
  if (r.error) return kExitRuntime;
  return r.verdict.verdict == "pass" ? kExitPass : kExitFail;
}

int GainsCommand(const GainsOptions& o) {
  const std::string path = o.scenario.empty() ? DefaultScenarioPath() : o.scenario;
  const scenario::Scenario s = scenario::LoadScenario(path, o.overrides);
  (void)s;
  const sim::Paths paths = sim::DefaultPaths();
  const control::RobotModel model = control::RobotModel::FromUrdfFile(paths.urdf);
  const control::ControllerConfig cc = control::DefaultControllerConfig(model);
  const control::SagittalDesign d =
      control::DesignSagittal(model.body(), cc.vel_weights, cc.dcm_q_diag, cc.dcm_r, cc.dt_s);
  Json j;
  j["state"] = {"x", "theta", "dx", "dtheta"};
  j["input"] = "wheel force F (N); wheel torque = F * r_w split equally";
  j["A"] = MatrixJson(d.vel.model.A);
  j["B"] = MatrixJson(d.vel.model.B);
  j["Q"] = MatrixJson(d.vel.Q);
  j["R"] = MatrixJson(Eigen::MatrixXd::Constant(1, 1, d.vel.R));
  j["K_vel"] = MatrixJson(d.vel.K);
  j["dt"] = d.vel.dt_s;
  j["discrete"] = d.vel.discrete;
  j["converged"] = d.vel.converged && d.dcm_converged;
  j["dcm"] = {{"state", {"theta", "dtheta"}},
              {"A", MatrixJson(d.dcm_A)},
              {"B", MatrixJson(d.dcm_B)},
              {"Q", MatrixJson(d.dcm_Q)},
              {"R", MatrixJson(Eigen::MatrixXd::Constant(1, 1, d.dcm_R))}};
  Eigen::RowVector4d k_dcm4(0.0, d.K_dcm(0), 0.0, d.K_dcm(1));
  j["K_DCM"] = MatrixJson(k_dcm4);
  const auto& b = model.body();
  j["model"] = {{"total_mass_kg", b.total_mass_kg},
                {"com_height_m", b.com_height_m},
                {"body_mass_kg", b.body_mass_kg},
                {"body_com_height_m", b.body_com_height_m},
                {"pitch_inertia_axle", b.body_pitch_inertia_axle},
                {"wheel_radius_m", b.wheel_radius_m},
                {"track_m", b.track_m},
                {"yaw_inertia", b.yaw_inertia},
                {"omega_r", cc.loco.omega_r}};
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "K_vel = " << d.vel.K << "\nK_DCM = " << d.K_dcm << "\n";
  }
  return kExitPass;
}

int ValidateCommand(const std::vector<std::string>& files) {
  // A trace is a .csv; a YAML file with `phases:` is a pilot, one with `runs:`, `grid:` or
  // `scenarios:` a batch; any other YAML a scenario.
  int bad = 0;
  for (const auto& f : files) {
    try {
      std::string kind;
      if (std::filesystem::path(f).extension() == ".csv") {
        const pilot::Trace t = pilot::ReadTraceFile(f);
        kind = "trace, " + std::to_string(t.samples.size()) + " samples";
      } else {
        const YAML::Node root = LoadYamlFile(f, "YAML");
        if (root["phases"]) {
          const pilot::PilotSpec p = pilot::LoadPilotFile(f);
          kind = "pilot, " + std::to_string(p.phases.size()) + " phases";
        } else if (batch::IsBatchFile(f)) {
          // Expanding loads every run's scenario with its overrides: all of it is checked. The
          // pilot and trace files the runs read are checked once each.
          const batch::Plan plan = batch::ExpandPlan({f}, {});
          std::set<std::string> operators;
          for (const auto& r : plan.runs) {
            const scenario::Scenario s = scenario::LoadScenario(r.scenario_file, r.overrides);
            if (operators.insert(s.pilot).second) sim::CheckOperatorFile(s);
          }
          kind = "batch, " + std::to_string(plan.runs.size()) + " runs";
        } else {
          // Everything `run` checks before it simulates: the set-up of the run itself (the pilot
          // or trace file, the model, the controllers), with no output written.
          const scenario::Scenario s = scenario::LoadScenario(f, {});
          const sim::Simulation check(s, sim::DefaultPaths(), sim::SimOptions{});
          kind = "scenario";
        }
      }
      std::cout << f << ": ok (" << kind << ")\n";
    } catch (const InputError& e) {
      std::cerr << "dlmsim: " << e.what() << "\n";
      ++bad;
    }
  }
  return bad ? kExitInput : kExitPass;
}

}  // namespace dlmsim::app
