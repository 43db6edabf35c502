#include "scenario/scenario.h"

#include <filesystem>

#include "core/error.h"
#include "tasks/registry.h"

namespace dlmsim::scenario {
namespace {

// The keys every scenario has, whatever its task.
void DeclareCommon(Schema* k, Scenario* s) {
  k->String("name", &s->name);
  k->String("description", &s->description);
  k->Enum("task", &s->task, tasks::TaskNames());
  k->Number("duration_s", &s->duration_s, 0.01, 3600.0);
  k->Unsigned("seed", &s->seed);
  s->world.Declare(k);
  k->Number("link.delay_ms", &s->link.delay_ms, 0.0, 2000.0);
  k->Number("link.jitter_ms", &s->link.jitter_ms, 0.0, 1000.0);
  k->Number("link.loss", &s->link.loss, 0.0, 1.0);
  k->Number("link.outage_start_s", &s->link.outage_start_s, -1.0, 3600.0);
  k->Number("link.outage_duration_s", &s->link.outage_duration_s, 0.0, 3600.0);
  k->Number("feedback.moment_gain", &s->feedback.moment_gain, 0.0, 10.0);
  k->Enum("feedback.moment_mode", &s->feedback.moment_mode, {"full", "contact_only"});
  k->Enum("feedback.moment_switch", &s->feedback.moment_switch, {"always", "button"});
  k->Number("feedback.force_gain", &s->feedback.force_gain, -10.0, 10.0);
  k->Bool("feedback.force_contact_term", &s->feedback.force_contact_term);
  k->String("pilot", &s->pilot);
  pilot::DeclareSettings(k, "operator", &s->operator_settings);
  k->Number("disturbance.push.t_s", &s->push.t_s, -1.0, 3600.0);
  k->Number("disturbance.push.duration_s", &s->push.duration_s, 0.0, 10.0);
  k->Vec3("disturbance.push.force_n", &s->push.force_n, -1000.0, 1000.0);
  s->grading.Declare(k);
  k->Number("video.rate_hz", &s->video_rate_hz, 1.0, 1000.0);
  k->Bool("controller.apply_switch_resets", &s->apply_switch_resets);
  k->Number("controller.watchdog_s", &s->watchdog_s, 0.005, 10.0);
  k->Number("controller.yaw_omega_n", &s->yaw_omega_n, 1.0, 60.0);
  k->Vec3("controller.arm_stiffness_n_m", &s->arm_stiffness_n_m, 1.0, 2000.0);
  k->Number("safety.runaway_qvel", &s->runaway_qvel, 1.0, 1e6);
  k->Number("debug.kick_at_s", &s->debug_kick_at_s, -1.0, 3600.0);
  k->Number("debug.kick_rad_s", &s->debug_kick_rad_s, -1e9, 1e9);
  k->Integer("debug.nconmax", &s->debug_nconmax, 0, 1000);
  k->Enum("expect.verdict", &s->expect.verdict, {"pass", "fail"});
  k->StringList("expect.failing", &s->expect.failing);
}

std::string Join(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (const auto& e : v) out += (out.empty() ? "" : sep) + e;
  return out;
}

// The task decides which keys exist, so it is read first: the file's `task:`, then the
// overrides' (the last one wins), each checked where it was written.
std::string ReadTask(const YAML::Node& root, const std::string& path, const std::vector<std::string>& overrides) {
  std::string task = "station_keeping";
  Schema k;
  k.Enum("task", &task, tasks::TaskNames());
  if (root && root.IsMap()) {
    if (const YAML::Node n = root["task"]) k.Find("task")->apply(n, Where(path, n));
  }
  for (const auto& o : overrides) {
    if (o.compare(0, 5, "task=") == 0) k.ApplyOverride(o);
  }
  return task;
}

}  // namespace

Schema ScenarioSchema(Scenario* s) {
  Schema k;
  DeclareCommon(&k, s);
  if (s->task_settings) s->task_settings->Declare(&k);
  return k;
}

std::unique_ptr<AnyTaskSchema> MakeAnyTaskSchema() {
  auto any = std::make_unique<AnyTaskSchema>();
  DeclareCommon(&any->schema, &any->scratch);
  for (const auto& e : tasks::Tasks()) {
    any->settings.push_back(e.make_settings());
    any->settings.back()->Declare(&any->schema);
  }
  return any;
}

tasks::TaskContext ContextOf(const Scenario& s) {
  tasks::TaskContext c;
  c.scenario_file = s.file;
  c.duration_s = s.duration_s;
  c.push = s.push;
  c.common = s.grading;
  c.scene = s.world;
  return c;
}

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  Scenario s;
  const YAML::Node root = path.empty() ? YAML::Node() : LoadYamlFile(path, "scenario");
  s.task = ReadTask(root, path, overrides);
  s.task_settings = tasks::SettingsPtr(tasks::FindTask(s.task)->make_settings());
  Schema schema = ScenarioSchema(&s);
  // A key that another task declares says so, rather than only "unknown".
  schema.SetUnknownKeyNote([&s](const std::string& key) -> std::string {
    const std::vector<std::string> owners = tasks::TasksDeclaring(key);
    if (owners.empty()) return "";
    return "not a key of task " + s.task + " (a key of task " + Join(owners, ", ") + ")";
  });
  if (!path.empty()) {
    s.file = path;
    schema.ApplyDocument(root, path);
  }
  for (const auto& o : overrides) schema.ApplyOverride(o);
  const std::string file = path.empty() ? std::string("scenario") : path;
  auto where_of = [&](const char* key) {
    const std::string w = schema.SourceOf(key);
    return w.empty() ? file : w;
  };
  if (s.push.t_s >= 0.0 && s.push.t_s > s.duration_s) {
    throw InputError(where_of("disturbance.push.t_s") + ": disturbance.push.t_s: expected a time within duration_s (" +
                     std::to_string(s.duration_s) + " s)");
  }
  // The scene the task needs: said where the scene (or, failing that, the task) was chosen.
  const std::string_view needs = s.task_settings->RequiredScene();
  if (!needs.empty() && s.world.scene != needs) {
    const std::string at = schema.SourceOf("world.scene").empty() ? where_of("task") : where_of("world.scene");
    throw InputError(at + ": world.scene: task " + s.task + " needs scene '" + std::string(needs) + "', got " +
                     Quoted(s.world.scene));
  }
  // A relative pilot path in a scenario file is found next to the scenario, then in the
  // folder above it (the repository root for scenarios/*.yaml): never from the current
  // directory, so a scenario runs the same from anywhere. A path given on the command line
  // (--set pilot=..., a batch's override) is tried from the current directory first.
  if (s.pilot != "neutral") {
    namespace fs = std::filesystem;
    const fs::path pilot_path(s.pilot);
    const bool from_command_line = schema.SourceOf("pilot").rfind("--set", 0) == 0;
    std::vector<fs::path> candidates;
    if (pilot_path.is_absolute() || path.empty()) {
      candidates.push_back(pilot_path);
    } else {
      if (from_command_line) candidates.push_back(fs::absolute(pilot_path));
      const fs::path dir = fs::absolute(fs::path(path)).parent_path();
      candidates.push_back(dir / pilot_path);
      candidates.push_back(dir.parent_path() / pilot_path);
    }
    bool found = false;
    for (const auto& c : candidates) {
      std::error_code ec;
      if (fs::is_regular_file(c, ec)) {
        s.pilot = c.lexically_normal().string();
        found = true;
        break;
      }
    }
    if (!found) {
      std::string tried;
      // Printable: a path with a control byte in it must not break the one-line message.
      for (const auto& c : candidates) tried += (tried.empty() ? "" : ", ") + Printable(c.lexically_normal().string());
      throw InputError(where_of("pilot") + ": pilot: no pilot file " + Quoted(s.pilot) + " (tried " + tried +
                       "; expected 'neutral' or a pilot YAML file)");
    }
  }
  // The name becomes a directory under results/: keep it a plain file name.
  const bool name_ok = s.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-") ==
                           std::string::npos &&
                       s.name.find("..") == std::string::npos;
  if (!name_ok) {
    throw InputError(where_of("name") + ": name: expected letters, digits, '_', '-' or '.', got " + Quoted(s.name));
  }
  return s;
}

std::string ResolvedScenarioYaml(const Scenario& s, const std::string& pilot_ref) {
  Scenario copy = s;
  const Schema schema = ScenarioSchema(&copy);
  YAML::Node root = schema.Resolved();
  root["name"] = ScenarioName(s);
  root["pilot"] = pilot_ref;
  YAML::Emitter out;
  out << root;
  std::string text =
      "# The settings this run used: " + (s.file.empty() ? std::string("the built-in default") : s.file) +
      " with its --set overrides applied, every key at its effective value.\n" +
      "# dlmsim run THIS_FILE repeats the run (the pilot file is the copy beside it).\n";
  return text + out.c_str() + "\n";
}

std::string ScenarioName(const Scenario& s) {
  if (!s.name.empty()) return s.name;
  if (s.file.empty()) return "default";
  return std::filesystem::path(s.file).stem().string();
}

}  // namespace dlmsim::scenario
