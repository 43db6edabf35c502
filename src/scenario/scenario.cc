#include "scenario/scenario.h"

#include <filesystem>

#include "core/error.h"

namespace dlmsim::scenario {

Schema ScenarioSchema(Scenario* s) {
  Schema k;
  k.String("name", &s->name);
  k.String("description", &s->description);
  k.Enum("task", &s->task,
         {"station_keeping", "velocity_tracking", "turn_in_place", "dcm_push", "box_push", "box_slot", "hrc_follower",
          "hrc_leader"});
  k.Number("duration_s", &s->duration_s, 0.01, 3600.0);
  k.Unsigned("seed", &s->seed);
  k.Enum("world.scene", &s->scene, {"box", "carry"});
  k.Vec3("world.robot.pose", &s->robot_pose, -1e3, 1e3);
  k.Number("world.box.mass_kg", &s->box.mass_kg, 0.1, 100.0);
  k.Number("world.box.friction", &s->box.friction, 0.0, 2.0);
  k.Vec3("world.box.pose", &s->box.pose, -1e3, 1e3);
  k.Vec3("world.slot.pose", &s->slot_pose, -1e3, 1e3);
  k.Vec3("world.obstacle.pose", &s->obstacle_pose, -1e3, 1e3);
  k.Vec3("world.wall.pose", &s->wall_pose, -1e3, 1e3);
  k.Vec3("world.bar.pose", &s->bar.pose, -1e3, 1e3);
  k.Number("world.bar.height_m", &s->bar.height_m, 0.05, 1.5);
  k.Number("world.bar.mass_kg", &s->bar.mass_kg, 0.05, 5.0);
  k.Number("world.bar.capture_m", &s->bar.capture_m, 0.0, 0.3);
  k.Number("world.bar.release_m", &s->bar.release_m, 0.001, 1.0);
  auto& c = s->collaborator;
  k.Enum("world.collaborator.mode", &c.mode, {"lead", "follow"});
  k.Number("world.collaborator.stiffness_n_m", &c.stiffness_n_m, 1.0, 1e4);
  k.Number("world.collaborator.damping_n_s_m", &c.damping_n_s_m, 0.0, 1e3);
  k.Number("world.collaborator.rot_stiffness_nm_rad", &c.rot_stiffness_nm_rad, 0.0, 1e3);
  k.Number("world.collaborator.rot_damping_nm_s_rad", &c.rot_damping_nm_s_rad, 0.0, 10.0);
  k.Number("world.collaborator.handover_s", &c.handover_s, 0.0, 60.0);
  k.Number("world.collaborator.wait_s", &c.wait_s, 0.0, 3600.0);
  k.Number("world.collaborator.forward_m", &c.forward_m, -3.0, 3.0);
  k.Number("world.collaborator.move_s", &c.move_s, 0.1, 60.0);
  k.Number("world.collaborator.rotate_deg", &c.rotate_deg, -60.0, 60.0);
  k.Number("world.collaborator.rotate_s", &c.rotate_s, 0.1, 60.0);
  k.Number("world.collaborator.pause_s", &c.pause_s, 0.0, 60.0);
  k.Number("world.collaborator.admittance_n_s_m", &c.admittance_n_s_m, 1.0, 1e4);
  k.Number("world.collaborator.rot_admittance_nm_s_rad", &c.rot_admittance_nm_s_rad, 0.01, 1e3);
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
  pilot::DeclareSettings(&k, "operator", &s->operator_settings);
  k.Number("disturbance.push.t_s", &s->push.t_s, -1.0, 3600.0);
  k.Number("disturbance.push.duration_s", &s->push.duration_s, 0.0, 10.0);
  k.Vec3("disturbance.push.force_n", &s->push.force_n, -1000.0, 1000.0);
  k.Number("grading.upright_pitch_rad", &s->grading.upright_pitch_rad, 0.0, 1.6);
  k.Number("grading.drift_m", &s->grading.drift_m, 0.0, 100.0);
  k.Number("grading.recover_by_s", &s->grading.recover_by_s, 0.0, 3600.0);
  k.Number("grading.recover_tol_m", &s->grading.recover_tol_m, 0.0, 100.0);
  k.Number("grading.bumpless_nm", &s->grading.bumpless_nm, 0.0, 100.0);
  k.Number("grading.haptic_force_n", &s->grading.haptic_force_n, 0.0, 1e4);
  k.Number("grading.haptic_moment_nm", &s->grading.haptic_moment_nm, 0.0, 1e3);
  k.Number("grading.steady_from_s", &s->grading.steady_from_s, -1.0, 3600.0);
  k.Number("grading.steady_to_s", &s->grading.steady_to_s, -1.0, 3600.0);
  k.Number("grading.speed_tol", &s->grading.speed_tol, 0.0, 10.0);
  k.Number("grading.rest_tol_m", &s->grading.rest_tol_m, 0.0, 100.0);
  k.Number("grading.turn_deg", &s->grading.turn_deg, 0.0, 1e5);
  k.Number("grading.settle_s", &s->grading.settle_s, 0.0, 3600.0);
  k.Number("grading.settle_rate_rad_s", &s->grading.settle_rate_rad_s, 0.0, 10.0);
  k.Number("grading.heading_jump_deg", &s->grading.heading_jump_deg, 0.0, 360.0);
  k.Number("grading.yaw_track_deg", &s->grading.yaw_track_deg, 0.0, 360.0);
  k.Number("grading.oppose_fraction", &s->grading.oppose_fraction, 0.0, 1.0);
  k.Number("grading.box_travel_m", &s->grading.box_travel_m, 0.0, 100.0);
  k.Number("grading.box_turn_deg", &s->grading.box_turn_deg, 0.0, 360.0);
  k.Number("grading.fidelity_r", &s->grading.fidelity_r, -1.0, 1.0);
  k.Number("grading.fidelity_force_rms", &s->grading.fidelity_force_rms, 0.0, 10.0);
  k.Number("grading.slot_tol_m", &s->grading.slot_tol_m, 0.0, 0.1);
  k.Number("grading.seat_tol_m", &s->grading.seat_tol_m, 0.0, 1.0);
  k.Number("grading.rest_speed_m_s", &s->grading.rest_speed_m_s, 0.0, 10.0);
  k.Number("grading.time_limit_s", &s->grading.time_limit_s, -1.0, 3600.0);
  k.Bool("grading.fidelity", &s->grading.fidelity);
  k.Number("grading.interaction_peak_n", &s->grading.interaction_peak_n, 0.0, 1e4);
  k.Number("grading.interaction_rms_n", &s->grading.interaction_rms_n, 0.0, 1e4);
  k.Number("grading.follow_corr", &s->grading.follow_corr, -1.0, 1.0);
  k.Number("grading.latch_by_s", &s->grading.latch_by_s, 0.0, 3600.0);
  k.Number("grading.arc_radius_m", &s->grading.arc_radius_m, 0.1, 100.0);
  k.Number("grading.arc_deg", &s->grading.arc_deg, -360.0, 360.0);
  k.Number("grading.path_rms_m", &s->grading.path_rms_m, 0.0, 100.0);
  k.Number("video.rate_hz", &s->video_rate_hz, 1.0, 1000.0);
  k.Bool("controller.apply_switch_resets", &s->apply_switch_resets);
  k.Number("controller.watchdog_s", &s->watchdog_s, 0.005, 10.0);
  k.Number("controller.yaw_omega_n", &s->yaw_omega_n, 1.0, 60.0);
  k.Number("safety.runaway_qvel", &s->runaway_qvel, 1.0, 1e6);
  k.Number("debug.kick_at_s", &s->debug_kick_at_s, -1.0, 3600.0);
  k.Number("debug.kick_rad_s", &s->debug_kick_rad_s, -1e9, 1e9);
  k.Integer("debug.nconmax", &s->debug_nconmax, 0, 1000);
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
  // A pilot file is found next to the scenario, then from the repository root above it.
  if (s.pilot != "neutral") {
    namespace fs = std::filesystem;
    std::vector<fs::path> candidates = {fs::path(s.pilot)};
    if (!path.empty() && fs::path(s.pilot).is_relative()) {
      const fs::path dir = fs::path(path).parent_path();
      candidates.insert(candidates.begin(), {dir / s.pilot, dir.parent_path() / s.pilot});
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
      std::string where = schema.SourceOf("pilot");
      throw InputError((where.empty() ? file : where) + ": pilot: no pilot file " + Quoted(s.pilot) +
                       " (expected 'neutral' or a pilot YAML file)");
    }
  }
  // The name becomes a directory under results/: keep it a plain file name.
  const bool name_ok = s.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-") ==
                           std::string::npos &&
                       s.name.find("..") == std::string::npos;
  if (!name_ok) {
    std::string where = schema.SourceOf("name");
    throw InputError((where.empty() ? file : where) + ": name: expected letters, digits, '_', '-' or '.', got " +
                     Quoted(s.name));
  }
  return s;
}

std::string ScenarioName(const Scenario& s) {
  if (!s.name.empty()) return s.name;
  if (s.file.empty()) return "default";
  return std::filesystem::path(s.file).stem().string();
}

}  // namespace dlmsim::scenario
