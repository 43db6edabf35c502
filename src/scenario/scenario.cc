#include "scenario/scenario.h"

#include <filesystem>

#include "core/error.h"

namespace dlmsim::scenario {

Schema ScenarioSchema(Scenario* s) {
  Schema k;
  k.String("name", &s->name);
  k.String("description", &s->description);
  k.Enum("task", &s->task, {"station_keeping"});
  k.Number("duration_s", &s->duration_s, 0.01, 3600.0);
  k.Unsigned("seed", &s->seed);
  k.Enum("world.scene", &s->scene, {"box", "carry"});
  k.Vec3("world.robot.pose", &s->robot_pose, -1e3, 1e3);
  k.Number("world.box.mass_kg", &s->box.mass_kg, 0.1, 100.0);
  k.Number("world.box.friction", &s->box.friction, 0.0, 2.0);
  k.Vec3("world.box.pose", &s->box.pose, -1e3, 1e3);
  k.Vec3("world.slot.pose", &s->slot_pose, -1e3, 1e3);
  k.Vec3("world.obstacle.pose", &s->obstacle_pose, -1e3, 1e3);
  k.Number("link.delay_ms", &s->link.delay_ms, 0.0, 2000.0);
  k.Number("link.jitter_ms", &s->link.jitter_ms, 0.0, 1000.0);
  k.Number("link.loss", &s->link.loss, 0.0, 1.0);
  k.Number("link.outage_start_s", &s->link.outage_start_s, -1.0, 3600.0);
  k.Number("link.outage_duration_s", &s->link.outage_duration_s, 0.0, 3600.0);
  k.Number("feedback.moment_gain", &s->feedback.moment_gain, 0.0, 10.0);
  k.Enum("feedback.moment_mode", &s->feedback.moment_mode, {"full", "contact_only"});
  k.Number("feedback.force_gain", &s->feedback.force_gain, 0.0, 10.0);
  k.Bool("feedback.force_contact_term", &s->feedback.force_contact_term);
  k.String("pilot", &s->pilot);
  k.Number("disturbance.push.t_s", &s->push.t_s, -1.0, 3600.0);
  k.Number("disturbance.push.duration_s", &s->push.duration_s, 0.0, 10.0);
  k.Vec3("disturbance.push.force_n", &s->push.force_n, -1000.0, 1000.0);
  k.Number("grading.upright_pitch_rad", &s->grading.upright_pitch_rad, 0.0, 1.6);
  k.Number("grading.drift_m", &s->grading.drift_m, 0.0, 100.0);
  k.Number("grading.recover_by_s", &s->grading.recover_by_s, 0.0, 3600.0);
  k.Number("grading.recover_tol_m", &s->grading.recover_tol_m, 0.0, 100.0);
  k.Enum("expect.verdict", &s->expect.verdict, {"pass", "fail"});
  k.StringList("expect.failing", &s->expect.failing);
  return k;
}

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  Scenario s;
  const Schema schema = ScenarioSchema(&s);
  if (!path.empty()) {
    s.file = path;
    schema.ApplyDocument(LoadYamlFile(path, "scenario"), path);
  }
  for (const auto& o : overrides) schema.ApplyOverride(o);
  const std::string file = path.empty() ? std::string("scenario") : path;
  if (s.push.t_s >= 0.0 && s.push.t_s > s.duration_s) {
    std::string where = schema.SourceOf("disturbance.push.t_s");
    if (where.empty()) where = file;
    throw InputError(where + ": disturbance.push.t_s: expected a time within duration_s (" +
                     std::to_string(s.duration_s) + " s)");
  }
  // The name becomes a directory under results/: keep it a plain file name.
  const bool name_ok = s.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-") ==
                           std::string::npos &&
                       s.name.find("..") == std::string::npos;
  if (!name_ok) {
    std::string where = schema.SourceOf("name");
    throw InputError((where.empty() ? file : where) + ": name: expected letters, digits, '_', '-' or '.', got '" +
                     s.name + "'");
  }
  return s;
}

std::string ScenarioName(const Scenario& s) {
  if (!s.name.empty()) return s.name;
  if (s.file.empty()) return "default";
  return std::filesystem::path(s.file).stem().string();
}

}  // namespace dlmsim::scenario
