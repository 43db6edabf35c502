#include "pilot/scripted.h"

#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/error.h"
#include "pilot/behaviours.h"
#include "pilot/box_plan.h"

namespace dlmsim::pilot {
namespace {

Mode ToMode(char c, Mode keep) {
  if (c == 'P') return Mode::kP;
  if (c == 'D') return Mode::kD;
  return keep;
}

void DeclareUntil(Schema* k, const std::string& p, Until* u) {
  k->Number(p + ".time_s", &u->time_s, 0.0, 1e5);
  k->Number(p + ".elapsed_s", &u->elapsed_s, 0.0, 1e5);
  k->Number(p + ".turned_deg", &u->turned_deg, 0.0, 1e5);
  k->Number(p + ".yaw_rate_below", &u->yaw_rate_below, 0.0, 100.0);
  k->Number(p + ".distance_m", &u->distance_m, 0.0, 1e5);
  k->Number(p + ".speed_below", &u->speed_below, 0.0, 100.0);
  k->Number(p + ".pitch_below_rad", &u->pitch_below_rad, 0.0, 1.5);
  k->Number(p + ".force_below_n", &u->force_below_n, 0.0, 1e3);
  k->Number(p + ".pitch_above_rad", &u->pitch_above_rad, 0.0, 1.5);
  k->Number(p + ".force_above_n", &u->force_above_n, 0.0, 1e3);
  k->Number(p + ".push_felt_above_n", &u->push_felt_above_n, -1e3, 1e3);
  k->Number(p + ".box_gap_below_m", &u->box_gap_below_m, -1.0, 10.0);
  k->Number(p + ".box_gap_above_m", &u->box_gap_above_m, 0.0, 10.0);
  k->Number(p + ".box_clear_m", &u->box_clear_m, 0.0, 10.0);
  k->Integer(p + ".jams_here_at_least", &u->jams_here_at_least, 1, 100);
  k->Number(p + ".box_seated_m", &u->box_seated_m, 0.0, 1.0);
  k->Number(p + ".box_seated_yaw_rad", &u->box_seated_yaw_rad, 0.0, 1.0);
  k->Number(p + ".box_seated_lateral_m", &u->box_seated_lateral_m, 0.0, 1.0);
  k->Number(p + ".box_still_s", &u->box_still_s, 0.0, 1e5);
  k->Number(p + ".moment_above_nm", &u->moment_above_nm, 0.0, 1e3);
  k->Number(p + ".box_moved_m", &u->box_moved_m, 0.0, 1e3);
  k->Number(p + ".box_off_seat_m", &u->box_off_seat_m, 0.0, 1e3);
  k->Number(p + ".face_off_centre_deg", &u->face_off_centre_deg, 0.0, 180.0);
  k->Number(p + ".k_y", &u->k_y, 0.1, 10.0);
  k->Enum(p + ".box_caught", &u->box_caught, {"left", "right"});
  k->Number(p + ".caught_within_m", &u->caught_within_m, 0.0, 1.0);
  k->Number(p + ".bay_half_width_m", &u->bay.half_width_m, 0.0, 5.0);
  k->Number(p + ".bay_mouth_m", &u->bay.mouth_m, 0.0, 5.0);
  k->Enum(p + ".box_beside_mouth", &u->box_beside_mouth, {"left", "right"});
  k->Number(p + ".beside_lateral_m", &u->beside_lateral_m, 0.0, 5.0);
  k->Number(p + ".beside_within_m", &u->beside_within_m, 0.0, 5.0);
  k->Bool(p + ".behaviour_done", &u->behaviour_done);
  k->Bool(p + ".behaviour_jammed", &u->behaviour_jammed);
  k->Bool(p + ".latched", &u->latched_value);
  k->Number(p + ".timeout_s", &u->timeout_s, 0.0, 1e5);
}

// `latched` is a three-way condition (closed, open, or not asked): set only when present.
// Likewise `box_caught` and `box_beside_mouth` name a side, resolved once here.
void ResolveConditions(const YAML::Node& cond, Until* u) {
  if (cond && cond.IsMap() && cond["latched"]) u->latched = u->latched_value ? 1 : 0;
  u->box_caught_side = u->box_caught == "left" ? 1 : (u->box_caught == "right" ? -1 : 0);
  u->box_beside_side = u->box_beside_mouth == "left" ? 1 : (u->box_beside_mouth == "right" ? -1 : 0);
}

}  // namespace

std::vector<std::string> BehaviourNames() {
  std::vector<std::string> v;
  for (const auto& b : Behaviours()) v.push_back(b.name);
  return v;
}

PilotSpec LoadPilotFile(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path, "pilot");
  PilotSpec spec;
  spec.file = path;
  std::string description;
  Schema top;
  top.String("name", &spec.name);
  top.String("description", &description);
  DeclareSettings(&top, "settings", &spec.settings);
  top.ApplyDocument(root, path, {"phases"});  // the phase list is walked below
  const YAML::Node phases = root["phases"];
  if (!phases) throw InputError(path + ": phases: missing (expected a list of phases)");
  if (!phases.IsSequence() || phases.size() == 0) {
    throw InputError(Where(path, phases) + ": phases: expected a non-empty list of phases");
  }
  for (const auto& ph : phases) {
    const std::string where = Where(path, ph);
    if (!ph.IsMap()) throw InputError(where + ": phase: expected a mapping with behaviour, modes, params, until");
    PhaseSpec p;
    p.where = where;
    std::string s_mode = "-", y_mode = "-", a_mode = "-", fb_button = "-";
    Schema k;
    k.String("name", &p.name);
    k.String("behaviour", &p.behaviour);
    k.Enum("modes.s", &s_mode, {"P", "D"});
    k.Enum("modes.y", &y_mode, {"P", "D"});
    k.Enum("modes.a", &a_mode, {"P", "D"});
    k.Enum("modes.fb", &fb_button, {"on", "off"});  // the moment-feedback button
    k.String("next", &p.next);
    DeclareUntil(&k, "until", &p.until);
    k.ApplyDocument(ph, path, {"params", "branches"});  // params are the behaviour's to check
    ResolveConditions(ph["until"], &p.until);
    const YAML::Node params = ph["params"];
    if (const YAML::Node branches = ph["branches"]) {
      if (!branches.IsSequence())
        throw InputError(Where(path, branches) + ": branches: expected a list of {when, next}");
      for (const auto& b : branches) {
        Branch br;
        Schema bk;
        DeclareUntil(&bk, "when", &br.when);
        bk.String("next", &br.next);
        bk.ApplyDocument(b, path);
        ResolveConditions(b["when"], &br.when);
        if (br.next.empty()) throw InputError(Where(path, b) + ": branches: next: missing (expected a phase name)");
        p.branches.push_back(br);
      }
    }
    if (p.behaviour.empty()) throw InputError(where + ": phase: behaviour: missing");
    p.s = s_mode[0];
    p.y = y_mode[0];
    p.a = a_mode[0];
    p.fb = fb_button == "-" ? '-' : (fb_button == "on" ? '1' : '0');
    MakeBehaviour(p.behaviour, params, path, where, spec.settings);  // validates the params
    spec.phases.push_back(p);
    spec.params.push_back(params ? YAML::Clone(params) : YAML::Node());
  }
  // Phase names a `next` may use: resolved now, so a typo is an error before the run.
  auto resolve = [&](const std::string& name, const std::string& where) {
    std::string known;
    for (size_t i = 0; i < spec.phases.size(); ++i) {
      if (spec.phases[i].name == name) return static_cast<int>(i);
      if (!spec.phases[i].name.empty()) known += (known.empty() ? "" : ", ") + spec.phases[i].name;
    }
    throw InputError(where + ": next: no phase named " + Quoted(name) + " (phases: " + known + ")");
  };
  for (auto& p : spec.phases) {
    if (!p.next.empty()) p.next_index = resolve(p.next, p.where);
    for (auto& b : p.branches) b.next_index = resolve(b.next, p.where);
  }
  if (spec.name.empty()) spec.name = std::filesystem::path(path).stem().string();
  return spec;
}

ScriptedPilot::ScriptedPilot(const PilotSpec& spec, const PilotSettings& settings, std::uint64_t seed)
    : spec_(spec), settings_(settings), variability_(settings, seed), phases_(spec.phases) {
  for (size_t i = 0; i < phases_.size(); ++i) {
    behaviours_.push_back(MakeBehaviour(phases_[i].behaviour, spec.params[i], spec.file, phases_[i].where, settings));
  }
}

namespace {

// A phase is known by its name, or by its behaviour's when it has none.
const std::string& PhaseLabel(const PhaseSpec& p) { return p.name.empty() ? p.behaviour : p.name; }

}  // namespace

std::vector<std::string> ScriptedPilot::PhaseNames() const {
  std::vector<std::string> names;
  for (const PhaseSpec& p : phases_) names.push_back(PhaseLabel(p));
  return names;
}

const std::string& ScriptedPilot::phase_name() const {
  if (phase_ < 0 || finished()) return done_name_;
  return PhaseLabel(phases_[phase_]);
}

int ScriptedPilot::JamCount(const Observation& obs) const {
  const bool here = jam_streak_ > 0 && std::hypot(obs.box.x_m - jam_box_x_, obs.box.y_m - jam_box_y_) < kSameJamM;
  return here ? jam_streak_ + 1 : 1;
}

void ScriptedPilot::StartPhase(int i, const Observation& obs) {
  // Leaving a phase whose push jammed: the pilot remembers it.
  if (phase_ >= 0 && !finished() && behaviours_[phase_]->Jammed()) {
    jam_streak_ = JamCount(obs);
    jam_box_x_ = obs.box.x_m;
    jam_box_y_ = obs.box.y_m;
  }
  phase_ = i;
  phase_start_s_ = obs.time_s;
  start_yaw_ = yaw_unwrapped_;
  start_x_ = obs.robot.x_m;
  start_y_ = obs.robot.y_m;
  box_start_x_ = obs.box.x_m;
  box_start_y_ = obs.box.y_m;
  if (finished()) return;
  const PhaseSpec& p = phases_[i];
  const Mode s = ToMode(p.s, want_s_), y = ToMode(p.y, want_y_), a = ToMode(p.a, want_a_);
  if (s != want_s_) want_since_s_[0] = obs.time_s;
  if (y != want_y_) want_since_s_[1] = obs.time_s;
  if (a != want_a_) want_since_s_[2] = obs.time_s;
  want_s_ = s;
  want_y_ = y;
  want_a_ = a;
  const bool fb = p.fb == '-' ? want_fb_ : p.fb == '1';
  if (fb != want_fb_) want_since_s_[3] = obs.time_s;
  want_fb_ = fb;
  behaviours_[i]->Start(obs);
}

bool ScriptedPilot::Holds(const Until& u, const Observation& obs) const {
  const double elapsed = obs.time_s - phase_start_s_;
  if (u.timeout_s >= 0.0 && elapsed >= u.timeout_s) return true;
  bool any = false, all = true;
  // Each condition is evaluated only when it is set and nothing has failed yet (the geometry
  // ones cost a few transcendental functions, every step).
  auto check = [&](bool set, const auto& holds) {
    if (!set) return;
    any = true;
    if (all) all = holds();
  };
  check(u.time_s >= 0.0, [&] { return obs.time_s >= u.time_s; });
  check(u.elapsed_s >= 0.0, [&] { return elapsed >= u.elapsed_s; });
  check(u.turned_deg >= 0.0,
        [&] { return std::abs(yaw_unwrapped_ - start_yaw_) * 180.0 / std::numbers::pi >= u.turned_deg; });
  check(u.yaw_rate_below >= 0.0, [&] { return std::abs(obs.robot_yaw_rate_rad_s) < u.yaw_rate_below; });
  check(u.distance_m >= 0.0,
        [&] { return std::hypot(obs.robot.x_m - start_x_, obs.robot.y_m - start_y_) >= u.distance_m; });
  check(u.speed_below >= 0.0, [&] { return std::abs(obs.robot_speed_m_s) < u.speed_below; });
  check(u.pitch_below_rad >= 0.0, [&] { return std::abs(obs.robot_pitch_rad) < u.pitch_below_rad; });
  check(u.force_below_n >= 0.0, [&] { return std::abs(obs.haptic_force_n) < u.force_below_n; });
  check(u.pitch_above_rad >= 0.0, [&] { return std::abs(obs.robot_pitch_rad) > u.pitch_above_rad; });
  check(u.force_above_n >= 0.0, [&] { return std::abs(obs.haptic_force_n) > u.force_above_n; });
  check(u.push_felt_above_n > -1e9, [&] { return obs.haptic_force_n > u.push_felt_above_n; });
  check(u.box_gap_below_m > -1e9, [&] { return HandGap(obs) < u.box_gap_below_m; });
  check(u.box_gap_above_m >= 0.0, [&] { return HandGap(obs) > u.box_gap_above_m; });
  check(u.box_clear_m >= 0.0, [&] { return HandClearance(obs) > u.box_clear_m; });
  check(u.box_seated_m >= 0.0,
        [&] { return SeenSeated(obs, u.box_seated_m, u.box_seated_yaw_rad, u.box_seated_lateral_m); });
  // "Not moving" counts from the phase's start at the earliest.
  check(u.box_still_s >= 0.0, [&] { return obs.time_s - std::max(box_moved_s_, phase_start_s_) >= u.box_still_s; });
  check(u.moment_above_nm >= 0.0, [&] { return std::abs(obs.haptic_moment_nm) > u.moment_above_nm; });
  check(u.latched >= 0, [&] { return obs.latched == (u.latched == 1); });
  check(u.box_off_seat_m >= 0.0, [&] {
    const SlotView v = BoxInSlotFrame(obs);
    return std::hypot(v.along_m, v.lateral_m) > u.box_off_seat_m;
  });
  check(u.face_off_centre_deg >= 0.0, [&] {
    const double centre = obs.robot.yaw_rad - u.k_y * obs.self.phi_h_rad;
    return std::abs(WrapAngle(BoxPushHeading(obs) - centre)) * 180.0 / std::numbers::pi > u.face_off_centre_deg;
  });
  check(u.box_caught_side != 0, [&] { return CaughtAtMouth(obs, u.bay, u.box_caught_side, u.caught_within_m) > 0.0; });
  check(u.box_beside_side != 0, [&] {
    const SlotView v = BoxInSlotFrame(obs);
    return v.along_m >= -u.bay.mouth_m - u.beside_within_m && v.along_m <= u.bay.mouth_m &&
           u.box_beside_side * v.lateral_m > u.beside_lateral_m;
  });
  check(u.box_moved_m >= 0.0,
        [&] { return std::hypot(obs.box.x_m - box_start_x_, obs.box.y_m - box_start_y_) >= u.box_moved_m; });
  check(u.behaviour_done, [&] { return behaviours_[phase_]->Done(); });
  check(u.behaviour_jammed, [&] { return behaviours_[phase_]->Jammed(); });
  check(u.jams_here_at_least >= 0,
        [&] { return behaviours_[phase_]->Jammed() && JamCount(obs) >= u.jams_here_at_least; });
  return any && all;
}

int ScriptedPilot::NextPhase(const Observation& obs) const {
  const PhaseSpec& p = phases_[phase_];
  for (const auto& b : p.branches) {
    if (Holds(b.when, obs)) return b.next_index;
  }
  if (Holds(p.until, obs)) return p.next_index >= 0 ? p.next_index : phase_ + 1;
  return -1;
}

void ScriptedPilot::Act(const Observation& obs, Intent* intent) {
  // The pilot tracks the robot's heading through full turns, as a person watching would.
  if (!yaw_init_) {
    last_yaw_ = obs.robot.yaw_rad;
    yaw_unwrapped_ = obs.robot.yaw_rad;
    yaw_init_ = true;
  }
  yaw_unwrapped_ += WrapAngle(obs.robot.yaw_rad - last_yaw_);
  last_yaw_ = obs.robot.yaw_rad;

  if (obs.box_speed_m_s >= 0.01) box_moved_s_ = obs.time_s;
  if (phase_ < 0) StartPhase(0, obs);
  // At most one pass over the phases per step: a loop whose exits all hold at once (a
  // mistake in the file) then advances one phase per step instead of hanging.
  for (size_t n = 0; n < phases_.size() && !finished(); ++n) {
    const int next = NextPhase(obs);
    if (next < 0) break;
    StartPhase(next, obs);
  }

  Intent in = held_;
  if (!finished()) {
    behaviours_[phase_]->Act(obs, obs.time_s - phase_start_s_, &in);
  } else {
    // After the last phase the operator stands still (and keeps the modes).
    in.lean_rad = 0.0;
    in.yaw_rad = obs.self.phi_h_rad;
  }
  double lean_noise = 0.0, yaw_noise = 0.0;
  variability_.Sample(obs.time_s, 0.001, &lean_noise, &yaw_noise);
  in.lean_rad += lean_noise;
  in.yaw_rad += yaw_noise;
  // Triggers change only after the pilot's trigger latency.
  const double lat = settings_.trigger_latency_s;
  if (obs.time_s - want_since_s_[0] >= lat) in.u_s = want_s_;
  if (obs.time_s - want_since_s_[1] >= lat) in.u_y = want_y_;
  if (obs.time_s - want_since_s_[2] >= lat) in.u_a = want_a_;
  if (obs.time_s - want_since_s_[3] >= lat) in.u_fb = want_fb_;
  held_ = in;
  *intent = in;
}

PilotSpec NeutralPilotSpec() {
  PilotSpec spec;
  spec.file = "neutral";
  spec.name = "neutral";
  // The "no operator" reference: no sway, no motor noise.
  spec.settings.motor_noise_rad = 0.0;
  spec.settings.sway_rad = 0.0;
  PhaseSpec hold;
  hold.name = "neutral";
  hold.behaviour = "hold";
  hold.s = hold.y = hold.a = 'P';
  hold.where = "neutral pilot";
  spec.phases.push_back(hold);
  spec.params.emplace_back();
  return spec;
}

std::unique_ptr<ScriptedPilot> MakePilot(const std::string& name_or_file, const PilotSettings& overrides,
                                         std::uint64_t seed) {
  const PilotSpec spec = name_or_file == "neutral" ? NeutralPilotSpec() : LoadPilotFile(name_or_file);
  const PilotSettings settings = MergeSettings(spec.settings, overrides);
  const std::uint64_t s = settings.seed != 0 ? settings.seed : seed;
  return std::make_unique<ScriptedPilot>(spec, settings, s);
}

}  // namespace dlmsim::pilot
