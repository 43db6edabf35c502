#include "scenario/grader.h"

#include "scenario/carry_grader.h"
#include "scenario/slot_grader.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>

namespace dlmsim::scenario {

TruePose RobotTruePose(const mjData* d, const plant::RobotIndex& robot) {
  const int b = robot.root_body;
  const mjtNum* xmat = d->xmat + 9 * b;
  const double yaw = std::atan2(xmat[3], xmat[0]);
  const double zf = std::cos(yaw) * xmat[2] + std::sin(yaw) * xmat[5];
  return {d->xpos[3 * b], d->xpos[3 * b + 1], yaw, std::atan2(zf, xmat[8])};
}

bool FallContactDetector::Check(const StepView& v) {
  if (detected_) return true;
  if (v.world->floor_geom < 0) return false;
  if (forbidden_.empty()) {
    forbidden_.assign(v.m->ngeom, 0);
    for (int g = 0; g < v.m->ngeom; ++g) {
      const int body = v.m->geom_bodyid[g];
      const char* name = mj_id2name(v.m, mjOBJ_BODY, body);
      const bool wheel = name && std::string_view(name).find("wheel") != std::string_view::npos;
      forbidden_[g] = v.m->body_rootid[body] == v.robot->root_body && !wheel;
    }
  }
  for (int i = 0; i < v.d->ncon; ++i) {
    const mjContact& c = v.d->contact[i];
    const int other = c.geom1 == v.world->floor_geom ? c.geom2 : (c.geom2 == v.world->floor_geom ? c.geom1 : -1);
    if (other >= 0 && forbidden_[other]) {
      detected_ = true;
      time_s_ = v.d->time;
      return true;
    }
  }
  return false;
}

void CommonMetrics::Observe(const StepView& v, double dt_s) {
  time_s_ += dt_s;
  const auto& c = *v.controller;
  if (c.u_s == Mode::kD) time_d_s_[0] += dt_s;
  if (c.u_y == Mode::kD) time_d_s_[1] += dt_s;
  if (c.u_a == Mode::kD) time_d_s_[2] += dt_s;
  watchdog_events_ = c.watchdog_events;
  watchdog_hold_s_ = c.watchdog_hold_s;
  peak_force_n_ = std::max(peak_force_n_, std::abs(v.haptic_force_n));
  peak_moment_nm_ = std::max(peak_moment_nm_, std::abs(v.haptic_moment_nm));
  const TruePose& p = v.robot_pose;
  if (has_last_) path_m_ += std::hypot(p.x_m - last_x_, p.y_m - last_y_);
  last_x_ = p.x_m;
  last_y_ = p.y_m;
  has_last_ = true;
}

void CommonMetrics::Finish(const control::RobotController& ctrl, GradeReport* report) const {
  const char* names[3] = {"s", "y", "a"};
  int switches[3] = {0, 0, 0};
  for (int i = 0; i < ctrl.switch_count(); ++i) ++switches[static_cast<int>(ctrl.switch_event(i).mapping)];
  for (int k = 0; k < 3; ++k) {
    const double share_d = time_s_ > 0.0 ? time_d_s_[k] / time_s_ : 0.0;
    report->metrics.emplace_back(std::string("mode_share_") + names[k] + "_P", 1.0 - share_d);
    report->metrics.emplace_back(std::string("mode_share_") + names[k] + "_D", share_d);
    report->metrics.emplace_back(std::string("switches_") + names[k], switches[k]);
  }
  report->metrics.emplace_back("peak_haptic_force_n", peak_force_n_);
  report->metrics.emplace_back("peak_haptic_moment_nm", peak_moment_nm_);
  report->metrics.emplace_back("path_length_m", path_m_);
  report->metrics.emplace_back("watchdog_events", watchdog_events_);
  report->metrics.emplace_back("watchdog_hold_s", watchdog_hold_s_);

  char buf[200];
  // The operator never receives more than the HMI's limits.
  const double use = std::max(peak_force_n_ / g_.haptic_force_n, peak_moment_nm_ / g_.haptic_moment_nm);
  Criterion hl{"haptic_limits", use <= 1.0, use, 1.0, "fraction of limit", ""};
  if (!hl.pass) {
    std::snprintf(buf, sizeof(buf), "peak %.1f N / %.1f N·m against limits %.0f N / %.0f N·m", peak_force_n_,
                  peak_moment_nm_, g_.haptic_force_n, g_.haptic_moment_nm);
    hl.reason = buf;
  }
  report->criteria.push_back(hl);
  // Bumpless: across a switch the wheel torque may jump only as far as the new law demands
  // with its references reset from the state (Eq. 6, Eq. 12); anything beyond is a bump.
  double worst = 0.0;
  int worst_i = -1;
  for (int i = 0; i < ctrl.switch_count(); ++i) {
    const auto& e = ctrl.switch_event(i);
    if (e.mapping == control::Mapping::kArms) continue;  // arms blend over 70 ms instead
    const double excess =
        std::abs(e.torque_after_nm - e.torque_before_nm) - std::abs(e.torque_reset_law_nm - e.torque_before_nm);
    if (excess > worst || worst_i < 0) {
      worst = std::max(worst, excess);
      worst_i = i;
    }
  }
  Criterion bs{"bumpless_switches", worst <= g_.bumpless_nm, std::max(0.0, worst), g_.bumpless_nm, "N·m", ""};
  if (!bs.pass) {
    const auto& e = ctrl.switch_event(worst_i);
    std::snprintf(buf, sizeof(buf), "%s %s→%s at t = %.3f s jumped %.2f N·m beyond the reset law",
                  e.mapping == control::Mapping::kSagittal ? "pi_s" : "pi_y", e.from == Mode::kP ? "P" : "D",
                  e.to == Mode::kP ? "P" : "D", e.time_s, worst);
    bs.reason = buf;
  }
  report->criteria.push_back(bs);
}

double UprightCriterion(double max_pitch, const GradingConfig& g, const FallContactDetector& fall, GradeReport* r) {
  char buf[160];
  Criterion up{
      "robot_upright", max_pitch < g.upright_pitch_rad && !fall.detected(), max_pitch, g.upright_pitch_rad, "rad", ""};
  if (!up.pass) {
    if (fall.detected()) {
      std::snprintf(buf, sizeof(buf), "robot body touched the floor at t = %.3f s", fall.time_s());
    } else {
      std::snprintf(buf, sizeof(buf), "|pitch| reached %.3f rad", max_pitch);
    }
    up.reason = buf;
  }
  r->criteria.push_back(up);
  return max_pitch;
}

namespace {

bool InWindow(const GradingConfig& g, double t) { return t >= g.steady_from_s && t <= g.steady_to_s; }

}  // namespace

void VelocityTrackingGrader::Observe(const StepView& v) {
  const double t = v.d->time;
  const TruePose& p = v.robot_pose;
  max_pitch_ = std::max(max_pitch_, std::abs(p.pitch_rad));
  fall_.Check(v);
  const mjtNum* vel = v.d->qvel + v.robot->root_qvel;
  const double speed = std::cos(p.yaw_rad) * vel[0] + std::sin(p.yaw_rad) * vel[1];
  const double theta_h = v.controller->theta_h_rad;
  if (InWindow(g_, t)) {
    speed_sum_ += speed;
    theta_sum_ += theta_h;
    ++steady_n_;
  }
  // The lean has ended once the operator is back upright after the steady window.
  if (!lean_ended_ && t > g_.steady_to_s && std::abs(theta_h) < 0.005) {
    lean_ended_ = true;
    end_x_ = p.x_m;
    end_y_ = p.y_m;
    end_t_ = t;
    // Where the lean put the robot: the commanded x_des (Eq. 2's integral) at that moment.
    end_remaining_m_ = v.controller->x_des_m - v.controller->base.x_m;
    end_yaw_ = p.yaw_rad;
  }
  final_x_ = p.x_m;
  final_y_ = p.y_m;
  final_speed_ = std::hypot(vel[0], vel[1]);
}

void VelocityTrackingGrader::Finish(const control::RobotController& ctrl, GradeReport* r) {
  char buf[200];
  UprightCriterion(max_pitch_, g_, fall_, r);
  const double k_v = ctrl.config().loco.k_v;
  const double speed = steady_n_ ? speed_sum_ / steady_n_ : 0.0;
  const double theta = steady_n_ ? theta_sum_ / steady_n_ : 0.0;
  const double want = k_v * theta;
  const double err = std::abs(want) > 1e-6 ? std::abs(speed - want) / std::abs(want) : 1.0;
  Criterion st{"speed_tracking", steady_n_ > 0 && err <= g_.speed_tol, err, g_.speed_tol, "relative", ""};
  if (!st.pass) {
    std::snprintf(buf, sizeof(buf), "steady speed %.3f m/s vs k_v·θ_H = %.3f m/s", speed, want);
    st.reason = steady_n_ ? buf : "no samples in the steady window (grading.steady_from_s/_to_s)";
  }
  r->criteria.push_back(st);
  // The stop point the lean commanded: the position when the operator was upright again plus
  // the travel x_des still held over the robot then.
  const double stop_x = end_x_ + end_remaining_m_ * std::cos(end_yaw_);
  const double stop_y = end_y_ + end_remaining_m_ * std::sin(end_yaw_);
  const double overrun = lean_ended_ ? std::hypot(final_x_ - stop_x, final_y_ - stop_y) : 1e9;
  r->metrics.emplace_back("travel_after_lean_end_m",
                          lean_ended_ ? std::hypot(final_x_ - end_x_, final_y_ - end_y_) : 0.0);
  Criterion rest{"return_to_rest",
                 lean_ended_ && overrun <= g_.rest_tol_m && final_speed_ < 0.01,
                 overrun,
                 g_.rest_tol_m,
                 "m",
                 ""};
  if (!rest.pass) {
    if (!lean_ended_) {
      rest.reason = "the operator never returned upright after the steady window";
    } else {
      std::snprintf(buf, sizeof(buf), "stopped %.3f m from where the lean put it (t = %.2f s), final speed %.3f m/s",
                    overrun, end_t_, final_speed_);
      rest.reason = buf;
    }
  }
  r->criteria.push_back(rest);
  r->metrics.emplace_back("steady_speed_m_s", speed);
  r->metrics.emplace_back("steady_theta_h_rad", theta);
  r->metrics.emplace_back("max_abs_pitch_rad", max_pitch_);
}

void TurnInPlaceGrader::Observe(const StepView& v) {
  const TruePose& p = v.robot_pose;
  if (!started_) {
    yaw0_ = last_yaw_ = yaw_ = p.yaw_rad;
    started_ = true;
    rate_.reserve(static_cast<std::size_t>(v.m->opt.timestep > 0 ? 3600 * 200 : 0));
  }
  double dy = p.yaw_rad - last_yaw_;
  if (dy > std::numbers::pi) dy -= 2 * std::numbers::pi;
  if (dy < -std::numbers::pi) dy += 2 * std::numbers::pi;
  yaw_ += dy;
  last_yaw_ = p.yaw_rad;
  max_turned_ = std::max(max_turned_, std::abs(yaw_ - yaw0_));
  max_pitch_ = std::max(max_pitch_, std::abs(p.pitch_rad));
  fall_.Check(v);
  const double t = v.d->time;
  const auto& c = *v.controller;
  // In P in steady state the heading tracks φ_des = k_y φ_H + φ_offset (Eq. 7).
  if (InWindow(g_, t) && c.u_y == Mode::kP) {
    max_track_err_ = std::max(max_track_err_, std::abs(yaw_ - c.yaw_des_rad));
    ++track_n_;
  }
  const long step = std::lround(t / v.m->opt.timestep);
  if (step % 5 == 0 && rate_.size() < rate_.capacity()) {
    const mjtNum* vel = v.d->qvel + v.robot->root_qvel;
    const mjtNum* xm = v.d->xmat + 9 * v.robot->root_body;
    rate_.push_back(static_cast<float>(xm[6] * vel[3] + xm[7] * vel[4] + xm[8] * vel[5]));
  }
}

void TurnInPlaceGrader::Finish(const control::RobotController& ctrl, GradeReport* r) {
  char buf[200];
  UprightCriterion(max_pitch_, g_, fall_, r);
  const double turned_deg = max_turned_ * 180.0 / std::numbers::pi;
  Criterion tu{"turned", turned_deg >= g_.turn_deg, turned_deg, g_.turn_deg, "deg", ""};
  if (!tu.pass) {
    std::snprintf(buf, sizeof(buf), "turned only %.1f deg", turned_deg);
    tu.reason = buf;
  }
  r->criteria.push_back(tu);
  // The yaw D→P switch that stopped the turn: the last one.
  int sw = -1;
  for (int i = 0; i < ctrl.switch_count(); ++i) {
    const auto& e = ctrl.switch_event(i);
    if (e.mapping == control::Mapping::kYaw && e.from == Mode::kD && e.to == Mode::kP) sw = i;
  }
  if (sw < 0) {
    r->criteria.push_back({"heading_jump", false, 0.0, g_.heading_jump_deg, "deg", "no π_y D→P switch happened"});
    r->criteria.push_back({"heading_settles", false, 0.0, g_.settle_s, "s", "no π_y D→P switch happened"});
  } else {
    const auto& e = ctrl.switch_event(sw);
    const double jump = std::abs(e.ref_after - e.ref_before) * 180.0 / std::numbers::pi;
    Criterion hj{"heading_jump", jump < g_.heading_jump_deg, jump, g_.heading_jump_deg, "deg", ""};
    if (!hj.pass) {
      std::snprintf(buf, sizeof(buf), "heading reference jumped %.2f deg at the D→P switch (t = %.3f s)", jump,
                    e.time_s);
      hj.reason = buf;
    }
    r->criteria.push_back(hj);
    // Settle time: the last moment within settle_s + 2 s after the switch that |φ̇| was
    // still above the threshold.
    const std::size_t i0 = static_cast<std::size_t>(std::lround(e.time_s * 200.0));
    const std::size_t i1 = std::min(rate_.size(), i0 + static_cast<std::size_t>((g_.settle_s + 2.0) * 200.0));
    double settle = 0.0;
    for (std::size_t i = i0; i < i1; ++i) {
      if (std::abs(rate_[i]) >= g_.settle_rate_rad_s) settle = (i - i0 + 1) / 200.0;
    }
    const bool enough = i1 >= i0 + static_cast<std::size_t>(g_.settle_s * 200.0);
    Criterion hs{"heading_settles", enough && settle <= g_.settle_s, settle, g_.settle_s, "s", ""};
    if (!hs.pass) {
      std::snprintf(buf, sizeof(buf), "|yaw rate| stayed above %.2f rad/s for %.2f s after the switch",
                    g_.settle_rate_rad_s, settle);
      hs.reason = enough ? buf : "the run ended too soon after the switch to judge settling";
    }
    r->criteria.push_back(hs);
  }
  const double err_deg = max_track_err_ * 180.0 / std::numbers::pi;
  Criterion yt{"yaw_tracking", track_n_ > 0 && err_deg < g_.yaw_track_deg, err_deg, g_.yaw_track_deg, "deg", ""};
  if (!yt.pass) {
    std::snprintf(buf, sizeof(buf), "heading off φ_des by up to %.2f deg in the steady window", err_deg);
    yt.reason = track_n_ ? buf : "no π_y(P) samples in the steady window (grading.steady_from_s/_to_s)";
  }
  r->criteria.push_back(yt);
  r->metrics.emplace_back("turned_deg", turned_deg);
  r->metrics.emplace_back("max_abs_pitch_rad", max_pitch_);
}

void DcmPushGrader::Observe(const StepView& v) {
  const double t = v.d->time;
  const TruePose& p = v.robot_pose;
  max_pitch_ = std::max(max_pitch_, std::abs(p.pitch_rad));
  fall_.Check(v);
  if (wall_geom_.empty()) {
    wall_geom_.assign(v.m->ngeom, 0);
    if (v.world->wall_body >= 0) {
      for (int g = 0; g < v.m->ngeom; ++g) wall_geom_[g] = v.m->geom_bodyid[g] == v.world->wall_body;
    }
  }
  bool touching = false;
  for (int i = 0; i < v.d->ncon; ++i) {
    const mjContact& c = v.d->contact[i];
    const bool w1 = wall_geom_[c.geom1], w2 = wall_geom_[c.geom2];
    if (!w1 && !w2) continue;
    const int other = w1 ? c.geom2 : c.geom1;
    if (v.m->body_rootid[v.m->geom_bodyid[other]] == v.robot->root_body) touching = true;
  }
  if (touching && !contact_) {
    contact_ = true;
    contact_t_ = t;
  }
  const mjtNum* vel = v.d->qvel + v.robot->root_qvel;
  const double speed = std::cos(p.yaw_rad) * vel[0] + std::sin(p.yaw_rad) * vel[1];
  const auto& c = *v.controller;
  const bool leaning = c.theta_h_rad > 0.02 && c.u_s == Mode::kD;
  // Free run before contact: the base speeds up with the lean (ẍ ∝ θ in D).
  if (!contact_ && leaning) {
    if (free_t0_ < 0.0) {
      free_t0_ = t;
      free_v0_ = speed;
    }
    free_t1_ = t;
    free_v1_ = speed;
  }
  if (touching && leaning) {
    ++leaning_contact_n_;
    if (v.haptic_force_n < 0.0) ++opposing_n_;
  }
}

void DcmPushGrader::Finish(const control::RobotController& /*ctrl*/, GradeReport* r) {
  char buf[200];
  UprightCriterion(max_pitch_, g_, fall_, r);
  const double accel = free_t1_ > free_t0_ ? (free_v1_ - free_v0_) / (free_t1_ - free_t0_) : 0.0;
  Criterion ac{"accelerates_with_lean", accel > 0.05, accel, 0.05, "m/s²", ""};
  if (!ac.pass) {
    std::snprintf(buf, sizeof(buf), "mean acceleration %.3f m/s² while leaning before contact", accel);
    ac.reason = buf;
  }
  r->criteria.push_back(ac);
  const double frac = leaning_contact_n_ ? static_cast<double>(opposing_n_) / leaning_contact_n_ : 0.0;
  Criterion op{"feedback_opposes_lean",
               leaning_contact_n_ > 0 && frac >= g_.oppose_fraction,
               frac,
               g_.oppose_fraction,
               "fraction",
               ""};
  if (!op.pass) {
    std::snprintf(buf, sizeof(buf), "F_xH opposed the lean in %.0f%% of %ld leaning contact steps", 100 * frac,
                  leaning_contact_n_);
    op.reason = leaning_contact_n_ ? buf : "the robot never leaned into the obstacle";
  }
  r->criteria.push_back(op);
  r->metrics.emplace_back("contact_time_s", contact_t_);
  r->metrics.emplace_back("free_acceleration_m_s2", accel);
  r->metrics.emplace_back("max_abs_pitch_rad", max_pitch_);
}

void StationKeepingGrader::Observe(const StepView& v) {
  const TruePose& p = v.robot_pose;
  const double t = v.d->time;
  if (!started_) {
    x0_ = p.x_m;
    y0_ = p.y_m;
    started_ = true;
  }
  if (std::abs(p.pitch_rad) > max_pitch_) {
    max_pitch_ = std::abs(p.pitch_rad);
    max_pitch_t_ = t;
  }
  const double drift = std::hypot(p.x_m - x0_, p.y_m - y0_);
  final_drift_ = drift;
  final_time_ = t;
  const bool pushed = push_.t_s >= 0.0;
  // Drift is judged outside the push-recovery window; the push itself may move the robot.
  if (!pushed || t < push_.t_s) max_drift_ = std::max(max_drift_, drift);
  if (pushed && t >= push_.t_s && t <= g_.recover_by_s) max_push_excursion_ = std::max(max_push_excursion_, drift);
  if (pushed && drift_at_recover_ < 0.0 && t >= g_.recover_by_s) drift_at_recover_ = drift;
  fall_.Check(v);  // torso or arm touching the floor means the robot fell
}

void StationKeepingGrader::Finish(const control::RobotController& /*ctrl*/, GradeReport* r) {
  char buf[160];
  Criterion up{"robot_upright", max_pitch_ < g_.upright_pitch_rad && !fall_.detected(),
               max_pitch_,      g_.upright_pitch_rad,
               "rad",           ""};
  if (!up.pass) {
    if (fall_.detected()) {
      std::snprintf(buf, sizeof(buf), "robot body touched the floor at t = %.3f s", fall_.time_s());
    } else {
      std::snprintf(buf, sizeof(buf), "|pitch| reached %.3f rad at t = %.3f s", max_pitch_, max_pitch_t_);
    }
    up.reason = buf;
  }
  r->criteria.push_back(up);
  const bool pushed = push_.t_s >= 0.0;
  const double drift_judged = pushed ? std::max(max_drift_, final_drift_) : std::max(max_drift_, final_drift_);
  Criterion dr{"drift", drift_judged < g_.drift_m, drift_judged, g_.drift_m, "m", ""};
  if (!dr.pass) {
    std::snprintf(buf, sizeof(buf), "base moved %.4f m from its start", drift_judged);
    dr.reason = buf;
  }
  r->criteria.push_back(dr);
  if (pushed) {
    const double d = drift_at_recover_ < 0.0 ? final_drift_ : drift_at_recover_;
    Criterion pr{"push_recovery", d < g_.recover_tol_m, d, g_.recover_tol_m, "m", ""};
    if (!pr.pass) {
      std::snprintf(buf, sizeof(buf), "%.4f m from the start at t = %.1f s", d,
                    drift_at_recover_ < 0.0 ? final_time_ : g_.recover_by_s);
      pr.reason = buf;
    }
    r->criteria.push_back(pr);
    r->metrics.emplace_back("push_excursion_m", max_push_excursion_);
  }
  r->metrics.emplace_back("max_abs_pitch_rad", max_pitch_);
  r->metrics.emplace_back("final_drift_m", final_drift_);
  r->metrics.emplace_back("max_drift_before_push_m", max_drift_);
}

void BoxPushGrader::Observe(const StepView& v) {
  const TruePose& p = v.robot_pose;
  max_pitch_ = std::max(max_pitch_, std::abs(p.pitch_rad));
  fall_.Check(v);
  if (v.world->box_qpos < 0) return;
  const mjtNum* bq = v.d->qpos + v.world->box_qpos;
  const double box_yaw = 2.0 * std::atan2(bq[6], bq[3]);
  if (!started_) {
    started_ = true;
    box_x0_ = bq[0];
    box_y0_ = bq[1];
    box_yaw0_ = last_box_yaw_ = box_yaw;
    box_yaw_ = 0.0;
  }
  box_yaw_ += std::remainder(box_yaw - last_box_yaw_, 2.0 * std::numbers::pi);
  last_box_yaw_ = box_yaw;
  box_travel_m_ = std::max(box_travel_m_, std::hypot(bq[0] - box_x0_, bq[1] - box_y0_));
  max_box_turn_rad_ = std::max(max_box_turn_rad_, std::abs(box_yaw_));
  fidelity_.Observe(v);
}

void BoxPushGrader::Finish(const control::RobotController&, GradeReport* r) {
  UprightCriterion(max_pitch_, g_, fall_, r);
  char buf[200];
  Criterion moved{"box_moved", box_travel_m_ >= g_.box_travel_m, box_travel_m_, g_.box_travel_m, "m", ""};
  if (!moved.pass) {
    std::snprintf(buf, sizeof(buf), "the box moved %.2f m of the %.2f m asked", box_travel_m_, g_.box_travel_m);
    moved.reason = buf;
  }
  r->criteria.push_back(moved);
  const double turn_deg = max_box_turn_rad_ * 180.0 / std::numbers::pi;
  Criterion turned{"box_turned", turn_deg >= g_.box_turn_deg, turn_deg, g_.box_turn_deg, "deg", ""};
  if (!turned.pass) {
    std::snprintf(buf, sizeof(buf), "the box turned %.1f° of the %.1f° asked", turn_deg, g_.box_turn_deg);
    turned.reason = buf;
  }
  r->criteria.push_back(turned);
  fidelity_.AddCriterion(g_, r);
  r->metrics.emplace_back("box_travel_m", box_travel_m_);
  r->metrics.emplace_back("box_turn_deg", turn_deg);
  r->metrics.emplace_back("contact_time_s", fidelity_.contact_time_s());
  r->metrics.emplace_back("contact_state_agreement", fidelity_.contact_state_agreement());
  r->metrics.emplace_back("moment_correlation", fidelity_.moment_correlation());
  r->metrics.emplace_back("hand_force_error_rms_fraction", fidelity_.force_error_rms_fraction());
  r->metrics.emplace_back("peak_hand_force_n", fidelity_.peak_hand_force_n());
  r->metrics.emplace_back("peak_contact_moment_nm", fidelity_.peak_contact_moment_nm());
}

std::unique_ptr<Grader> MakeGrader(const Scenario& s) {
  if (s.task == "velocity_tracking") return std::make_unique<VelocityTrackingGrader>(s.grading);
  if (s.task == "turn_in_place") return std::make_unique<TurnInPlaceGrader>(s.grading);
  if (s.task == "dcm_push") return std::make_unique<DcmPushGrader>(s.grading);
  if (s.task == "box_push") return std::make_unique<BoxPushGrader>(s.grading);
  if (s.task == "box_slot") return std::make_unique<BoxSlotGrader>(s.grading, s.duration_s);
  if (s.task == "hrc_follower") return std::make_unique<CarryGrader>(s.grading, false);
  if (s.task == "hrc_leader") return std::make_unique<CarryGrader>(s.grading, true);
  return std::make_unique<StationKeepingGrader>(s.grading, s.push);
}

Verdict Decide(const Scenario& s, const GradeReport& report) {
  Verdict v;
  std::vector<std::string> failing;
  for (const auto& c : report.criteria) {
    if (!c.pass) failing.push_back(c.name);
  }
  if (s.expect.verdict.empty() || s.expect.verdict == "pass") {
    v.verdict = failing.empty() ? "pass" : "fail";
    for (const auto& c : report.criteria) {
      if (!c.pass) v.reason += (v.reason.empty() ? "" : "; ") + c.name + ": " + c.reason;
    }
    v.expectation_met = failing.empty();
    return v;
  }
  // An ablation: it passes when exactly the expected criteria fail (and at least those).
  bool met = !failing.empty();
  for (const auto& name : s.expect.failing) {
    if (std::find(failing.begin(), failing.end(), name) == failing.end()) met = false;
  }
  for (const auto& name : failing) {
    if (std::find(s.expect.failing.begin(), s.expect.failing.end(), name) == s.expect.failing.end()) met = false;
  }
  v.expectation_met = met;
  v.verdict = met ? "pass" : "fail";
  v.reason = met ? "expected failure held: " : "expected failure did not hold; failing: ";
  for (size_t i = 0; i < (met ? s.expect.failing.size() : failing.size()); ++i) {
    v.reason += (i ? ", " : "") + (met ? s.expect.failing[i] : failing[i]);
  }
  return v;
}

}  // namespace dlmsim::scenario
