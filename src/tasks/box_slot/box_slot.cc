#include "tasks/box_slot/box_slot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/error.h"

namespace dlmsim::tasks::box_slot {
namespace {

// box_at_rest judges the mean speed over this last stretch, so one step's jitter does not decide.
constexpr double kRestWindowS = 0.5;
// A hand "pushes" when the hands' summed horizontal contact force reaches this: resting a
// hand on the box while standing still is not a stuck push.
constexpr double kPushingForceN = 5.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// Settled: the box home, still and let go of, the robot still and the operator standing idle
// on the HMI (upright, not turning), for this long. The grader's "home" is looser than a
// pilot's "done" (3 cm against the pilot's 1.2 cm in pilots/box_slot.yaml), so a pilot may
// still be at work on a box that counts as home; the operator's idleness says it is not.
constexpr double kSettleS = 3.0;
// The robot base "moves" when it gets further than these from where it last stood (a pilot
// creeping in at 3 cm/s moves 9 cm in kSettleS; a standing operator's sway, ≈ 2 cm); the
// operator "acts" leaning more than kIdleLeanRad (sway ≈ 0.01 rad) or turning more than
// kIdleYawRad; the hands are "off" the box beyond kHandsOffM of it.
constexpr double kStillM = 0.05, kStillYawRad = 0.1;
constexpr double kIdleLeanRad = 0.03, kIdleYawRad = 0.02;
constexpr double kHandsOffM = 0.15;

// Distance of a point from the box (0 inside), from the box's true pose and half-sizes.
double DistanceToBox(const mjModel* m, const mjData* d, const world::SceneIndex& w, const mjtNum* p) {
  const mjtNum* q = d->qpos + w.box_qpos;
  mjtNum r[9];
  mju_quat2Mat(r, q + 3);
  const mjtNum* h = m->geom_size + 3 * w.box_geom;
  double out2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    // The point in the box frame along axis k (the column k of R).
    const double local = r[k] * (p[0] - q[0]) + r[3 + k] * (p[1] - q[1]) + r[6 + k] * (p[2] - q[2]);
    const double e = std::max(0.0, std::abs(local) - h[k]);
    out2 += e * e;
  }
  return std::sqrt(out2);
}

}  // namespace

using grading::Criterion;

void Settings::Declare(Schema* k) {
  k->Number("grading.slot_tol_m", &slot_tol_m, 0.0, 0.1);
  k->Number("grading.seat_tol_m", &seat_tol_m, 0.0, 1.0);
  k->Number("grading.rest_speed_m_s", &rest_speed_m_s, 0.0, 10.0);
  k->Number("grading.time_limit_s", &time_limit_s, -1.0, 3600.0);
  k->Number("grading.turn_beyond_deg", &turn_beyond_deg, -1.0, 3600.0);
  k->Number("grading.heading_jump_deg", &heading_jump_deg, 0.0, 360.0);
  k->Number("grading.felt_moment_nm", &felt_moment_nm, 0.0, 100.0);
  k->Number("grading.freed_m", &freed_m, 0.0, 10.0);
  k->Number("grading.stall_s", &stall_s, 0.0, 3600.0);
  k->Bool("grading.fidelity", &fidelity);
  fidelity_limits.Declare(k);
}

std::unique_ptr<TaskSettings> MakeSettings() { return std::make_unique<SettingsOf<Settings, BoxSlot>>("box"); }

BoxSlot::BoxSlot(const Settings& s, const TaskContext& c)
    : TaskOf(s, c),
      source_(c.scenario_file.empty() ? std::string("scenario") : c.scenario_file),
      time_limit_s_(s.time_limit_s < 0.0 ? c.duration_s : s.time_limit_s) {}

void BoxSlot::EditModel(mjModel* m, const world::SceneIndex& scene) {
  if (scene.box_body < 0) throw InputError(source_ + ": task: box_slot needs a box (expected world.scene: box)");
  const SlotBay bay = ReadSlotBay(m, scene);
  if (!bay.valid) throw InputError(source_ + ": task: box_slot: " + bay.error);
}

void BoxSlot::Reset(const mjModel* m, const grading::RunIndices& ids) {
  set_up_ = true;
  upright_.Reset(m, ids);
  contact_.Reset(m, *ids.robot);
  push_.Reset(m, ids);
  bay_ = ReadSlotBay(m, *ids.scene);
  if (ids.scene->box_qpos < 0 || ids.scene->box_geom < 0) {
    bay_.valid = false;
    bay_.error = "the scene has no box (body 'box' with joint 'box_root' and geom 'box_geom')";
  }
  const long n = std::max(1L, std::lround(kRestWindowS / m->opt.timestep));
  speed_.assign(static_cast<std::size_t>(n), 0.0);
}

void BoxSlot::Observe(const grading::StepView& v) {
  const double dt = v.m->opt.timestep;
  t_s_ = v.d->time;
  const grading::TruePose& p = v.robot_pose;
  upright_.Observe(v);
  if (std::hypot(p.x_m - still_at_[0], p.y_m - still_at_[1]) > kStillM ||
      std::abs(std::remainder(p.yaw_rad - still_at_[2], 2.0 * std::numbers::pi)) > kStillYawRad) {
    robot_moved_s_ = t_s_;
    still_at_ = {p.x_m, p.y_m, p.yaw_rad};
  }
  const control::ControllerStatus& op = *v.controller;  // the operator sample it acted on
  if (std::abs(op.theta_h_rad) > kIdleLeanRad || std::abs(op.phi_h_rad - idle_phi_h_rad_) > kIdleYawRad) {
    operator_acted_s_ = t_s_;
    idle_phi_h_rad_ = op.phi_h_rad;
  }
  yaw_unwrapped_rad_ =
      has_last_ ? yaw_unwrapped_rad_ + std::remainder(p.yaw_rad - last_yaw_rad_, 2.0 * std::numbers::pi) : p.yaw_rad;
  last_yaw_rad_ = p.yaw_rad;
  if (op.u_y == Mode::kD) {
    if (!in_yaw_d_) yaw_d_from_rad_ = yaw_unwrapped_rad_;
    yaw_d_turn_max_rad_ = std::max(yaw_d_turn_max_rad_, std::abs(yaw_unwrapped_rad_ - yaw_d_from_rad_));
  }
  in_yaw_d_ = op.u_y == Mode::kD;
  if (has_last_) robot_path_m_ += std::hypot(p.x_m - robot_last_[0], p.y_m - robot_last_[1]);
  robot_last_[0] = p.x_m;
  robot_last_[1] = p.y_m;
  if (!bay_.valid) {
    has_last_ = true;
    return;
  }
  contact_.Observe(v);
  push_.Observe(v);
  // The paper's pattern (Fig. 5B): π_s(P) before the hands first touch the box, π_s(D)
  // while they are on it.
  const bool sagittal_d = v.controller->u_s == Mode::kD;
  if (contact_.hand_contact()) touched_ = true;
  for (int a = 0; a < kArms; ++a) {
    if (DistanceToBox(v.m, v.d, *v.scene, v.d->xpos + 3 * v.robot->hand_body[a]) < kHandsOffM) touched_s_ = t_s_;
  }
  if (!touched_) {
    before_contact_s_ += dt;
    if (!sagittal_d) before_contact_p_s_ += dt;
  } else if (contact_.hand_contact()) {
    in_contact_s_ += dt;
    if (sagittal_d) in_contact_d_s_ += dt;
  }
  const world::SceneIndex& w = *v.scene;
  last_ = LocateBox(v.m, v.d, w, bay_);
  const bool placed = last_.outside_m <= s_.slot_tol_m && std::abs(last_.seat_gap_m) <= s_.seat_tol_m;
  if (!placed) {
    placed_since_s_ = -1.0;
  } else if (placed_since_s_ < 0.0) {
    placed_since_s_ = t_s_;
  }
  const mjtNum* bq = v.d->qpos + w.box_qpos;
  const mjtNum* bv = v.d->qvel + w.box_qvel;  // a free joint's linear velocity is in the world frame
  const double speed = std::sqrt(bv[0] * bv[0] + bv[1] * bv[1] + bv[2] * bv[2]);
  speed_[static_cast<std::size_t>(speed_n_ % static_cast<long>(speed_.size()))] = speed;
  if (speed >= s_.rest_speed_m_s) box_moved_s_ = t_s_;
  ++speed_n_;
  // Felt held (the operator's first felt moment past the threshold), then freed.
  felt_.Observe(t_s_, bq, s_.freed_m);
  if (std::abs(v.haptic_moment_nm) > s_.felt_moment_nm) felt_.Start(t_s_, bq);
  if (has_last_) box_path_m_ += std::hypot(bq[0] - box_last_[0], bq[1] - box_last_[1]);
  box_last_[0] = bq[0];
  box_last_[1] = bq[1];
  has_last_ = true;
  // Stuck: the hands push but the box does not move (an obstacle, or the box jammed).
  const bool stuck = contact_.hand_contact() && contact_.hand_force_n() >= kPushingForceN && speed < s_.rest_speed_m_s;
  if (stuck) stuck_time_s_ += dt;
  // Its first stall (stuck for stall_s on end, timed from the stretch's start), then freed.
  if (!stuck) {
    stuck_since_s_ = -1.0;
  } else if (stuck_since_s_ < 0.0) {
    stuck_since_s_ = t_s_;
  }
  stall_.Observe(t_s_, bq, s_.freed_m);
  if (stuck && t_s_ - stuck_since_s_ >= s_.stall_s) stall_.Start(stuck_since_s_, bq);
}

void FreedClock::Observe(double t_s, const double* box_xy, double freed_m) {
  if (from_s >= 0.0 && freed_s < 0.0 && std::hypot(box_xy[0] - box_m[0], box_xy[1] - box_m[1]) >= freed_m) {
    freed_s = t_s;
  }
}

const char* BoxSlot::Settled() const {
  if (!bay_.valid || placed_since_s_ < 0.0 || t_s_ - placed_since_s_ < kSettleS) return nullptr;
  // A turn still owed could yet be made: only a met turned_beyond_reach is settled.
  if (s_.turn_beyond_deg >= 0.0 && yaw_d_turn_max_rad_ * kRadToDeg < s_.turn_beyond_deg) return nullptr;
  for (const double since : {box_moved_s_, touched_s_, robot_moved_s_, operator_acted_s_}) {
    if (t_s_ - since < kSettleS) return nullptr;
  }
  return "the box in the bay, seated and still for 3 s, the hands 15 cm off it, the robot and operator still";
}

void BoxSlot::Finish(const control::RobotController& ctrl, grading::GradeReport* r) {
  char buf[240];
  upright_.AddCriterion(context_.common, r);
  const bool ok = set_up_ && bay_.valid;
  const char* no_box = !set_up_ ? "no step was observed" : bay_.error.c_str();
  const double yaw_err_deg = last_.yaw_err_rad * kRadToDeg;

  Criterion in{"box_in_slot",
               ok && last_.outside_m <= s_.slot_tol_m,
               last_.outside_m,
               s_.slot_tol_m,
               "m",
               "",
               "at the end, the worst distance of a box footprint corner outside the bay (0: all inside)"};
  if (!in.pass) {
    std::snprintf(buf, sizeof(buf),
                  "a box corner ends %.3f m outside the bay (tolerance %.3f m); box centre (%.3f, %.3f) m, yaw "
                  "%.1f° in the slot frame",
                  last_.outside_m, s_.slot_tol_m, last_.x_m, last_.y_m, yaw_err_deg);
    in.reason = ok ? buf : no_box;
  }
  r->criteria.push_back(in);

  const double gap = last_.seat_gap_m;
  Criterion seated{"box_seated",
                   ok && std::abs(gap) <= s_.seat_tol_m,
                   gap,
                   s_.seat_tol_m,
                   "m",
                   "",
                   "at the end, the gap between the backrest and the box face nearest it (negative: past it)"};
  if (!seated.pass) {
    std::snprintf(buf, sizeof(buf), "the box's face nearest the backrest ends %.3f m %s it (tolerance %.3f m)",
                  std::abs(gap), gap >= 0.0 ? "short of" : "past", s_.seat_tol_m);
    seated.reason = ok ? buf : no_box;
  }
  r->criteria.push_back(seated);

  const long n = std::min(speed_n_, static_cast<long>(speed_.size()));
  double sum = 0.0;
  for (long i = 0; i < n; ++i) sum += speed_[static_cast<std::size_t>(i)];
  const double mean_speed = n > 0 ? sum / static_cast<double>(n) : 0.0;
  const double window_s = static_cast<double>(n) * (speed_.empty() ? 0.0 : kRestWindowS / speed_.size());
  Criterion rest{"box_at_rest",
                 ok && n > 0 && mean_speed < s_.rest_speed_m_s,
                 mean_speed,
                 s_.rest_speed_m_s,
                 "m/s",
                 "",
                 "mean speed of the box over the last 0.5 s of the run"};
  if (!rest.pass) {
    std::snprintf(buf, sizeof(buf), "mean box speed over the last %.2f s was %.3f m/s (limit %.3f m/s)", window_s,
                  mean_speed, s_.rest_speed_m_s);
    rest.reason = ok ? buf : no_box;
  }
  r->criteria.push_back(rest);

  const bool completed = ok && placed_since_s_ >= 0.0;
  const double done_s = completed ? placed_since_s_ : t_s_;
  Criterion tl{"time_limit",
               completed && done_s <= time_limit_s_,
               done_s,
               time_limit_s_,
               "s",
               "",
               "when the box came into the bay and seated for good (the run's end if it never did)"};
  if (!tl.pass) {
    if (!ok) {
      tl.reason = no_box;
    } else if (!completed) {
      std::snprintf(buf, sizeof(buf), "the box was not in the bay and seated at the end of the run (t = %.2f s)", t_s_);
      tl.reason = buf;
    } else {
      std::snprintf(buf, sizeof(buf), "the box was in place at t = %.2f s, after the %.2f s limit", done_s,
                    time_limit_s_);
      tl.reason = buf;
    }
  }
  r->criteria.push_back(tl);
  if (s_.fidelity) contact_.AddCriterion(s_.fidelity_limits, r);

  // The stops of π_y(D) turns: the heading reference's jump at each D→P switch (Eq. 12
  // resets it to the present heading, so a bumpless stop jumps by nothing).
  double jump_max_deg = 0.0, jump_t_s = 0.0;
  int yaw_stops = 0;
  for (int i = 0; i < ctrl.switch_count(); ++i) {
    const control::SwitchEvent& e = ctrl.switch_event(i);
    if (e.mapping != control::Mapping::kYaw || e.from != Mode::kD || e.to != Mode::kP) continue;
    ++yaw_stops;
    const double jump = std::abs(std::remainder(e.ref_after - e.ref_before, 2.0 * std::numbers::pi)) * kRadToDeg;
    if (jump > jump_max_deg) {
      jump_max_deg = jump;
      jump_t_s = e.time_s;
    }
  }
  const double turn_max_deg = yaw_d_turn_max_rad_ * kRadToDeg;
  if (s_.turn_beyond_deg >= 0.0) {
    Criterion tb{"turned_beyond_reach",
                 turn_max_deg >= s_.turn_beyond_deg,
                 turn_max_deg,
                 s_.turn_beyond_deg,
                 "deg",
                 "",
                 "largest change of the robot's heading within one pi_y(D) stretch (at least the limit: beyond "
                 "pi_y(P)'s reach)"};
    if (!tb.pass) {
      std::snprintf(buf, sizeof(buf), "the robot never turned %.0f deg in pi_y(D) (at most %.1f deg)",
                    s_.turn_beyond_deg, turn_max_deg);
      tb.reason = buf;
    }
    r->criteria.push_back(tb);
    Criterion hk{"heading_kept_at_stop",
                 yaw_stops > 0 && jump_max_deg <= s_.heading_jump_deg && !ctrl.switch_log_overflowed(),
                 jump_max_deg,
                 s_.heading_jump_deg,
                 "deg",
                 "",
                 "largest jump of the heading reference at a pi_y D->P switch (Eq. 12 resets it to the present "
                 "heading)"};
    if (yaw_stops == 0) {
      hk.reason = "no pi_y D->P switch happened";
    } else if (ctrl.switch_log_overflowed()) {
      hk.reason = "the switch log overflowed, so not every stop was seen";
    } else if (!hk.pass) {
      std::snprintf(buf, sizeof(buf), "the heading reference jumped %.2f deg at the D->P switch at t = %.3f s",
                    jump_max_deg, jump_t_s);
      hk.reason = buf;
    }
    r->criteria.push_back(hk);
  }

  r->metrics.emplace_back("completion_time_s", completed ? placed_since_s_ : -1.0);  // −1: never in place
  r->metrics.emplace_back("box_path_m", box_path_m_);
  r->metrics.emplace_back("robot_path_m", robot_path_m_);
  r->metrics.emplace_back("peak_hand_force_n", contact_.peak_hand_force_n());
  r->metrics.emplace_back("box_final_x_m", last_.x_m);
  r->metrics.emplace_back("box_final_y_m", last_.y_m);
  r->metrics.emplace_back("box_final_yaw_err_deg", yaw_err_deg);
  r->metrics.emplace_back("max_abs_pitch_rad", upright_.max_pitch_rad());
  r->metrics.emplace_back("stuck_time_s", stuck_time_s_);
  r->metrics.emplace_back("felt_moment_at_s", felt_.from_s);
  r->metrics.emplace_back("freed_after_felt_s", felt_.after_s());
  r->metrics.emplace_back("stalled_at_s", stall_.from_s);
  r->metrics.emplace_back("freed_after_stall_s", stall_.after_s());
  r->metrics.emplace_back("yaw_d_turn_max_deg", turn_max_deg);
  r->metrics.emplace_back("yaw_stop_jump_max_deg", jump_max_deg);
  r->metrics.emplace_back("contact_time_s", contact_.contact_time_s());
  r->metrics.emplace_back("p_share_before_contact",
                          before_contact_s_ > 0.0 ? before_contact_p_s_ / before_contact_s_ : 0.0);
  r->metrics.emplace_back("d_share_in_contact", in_contact_s_ > 0.0 ? in_contact_d_s_ / in_contact_s_ : 0.0);
  push_.Finish(&r->metrics);
  if (s_.fidelity) {
    r->metrics.emplace_back("contact_state_agreement", contact_.contact_state_agreement());
    r->metrics.emplace_back("moment_correlation", contact_.moment_correlation());
    r->metrics.emplace_back("hand_force_error_rms_fraction", contact_.force_error_rms_fraction());
    r->metrics.emplace_back("peak_contact_moment_nm", contact_.peak_contact_moment_nm());
  }
}

}  // namespace dlmsim::tasks::box_slot
