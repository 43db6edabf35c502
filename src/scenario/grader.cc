#include "scenario/grader.h"

#include <algorithm>
#include <cmath>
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

void StationKeepingGrader::Finish(GradeReport* r) {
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

std::unique_ptr<Grader> MakeGrader(const Scenario& s) {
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
