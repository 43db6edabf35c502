#include "scenario/slot_grader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace dlmsim::scenario {
namespace {

// box_at_rest judges the mean speed over this last stretch, so one step's jitter does not decide.
constexpr double kRestWindowS = 0.5;
// A hand "pushes" when the hands' summed horizontal contact force reaches this: resting a
// hand on the box while standing still is not a stuck push.
constexpr double kPushingForceN = 5.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

bool AlignedWithBody(const mjtNum* q) {
  // Identity (either sign of the quaternion): the geom's axes are the slot frame's.
  return std::abs(std::abs(q[0]) - 1.0) < 1e-9 && std::abs(q[1]) < 1e-9 && std::abs(q[2]) < 1e-9 &&
         std::abs(q[3]) < 1e-9;
}

}  // namespace

SlotBay ReadSlotBay(const mjModel* m, const WorldIndex& w) {
  SlotBay bay;
  if (w.slot_body < 0) {
    bay.error = "the scene has no body 'slot'";
    return bay;
  }
  const char* names[3] = {"slot_backrest", "slot_wall_left", "slot_wall_right"};
  const mjtNum* pos[3];
  const mjtNum* half[3];
  for (int i = 0; i < 3; ++i) {
    const int g = mj_name2id(m, mjOBJ_GEOM, names[i]);
    if (g < 0 || m->geom_bodyid[g] != w.slot_body || m->geom_type[g] != mjGEOM_BOX ||
        !AlignedWithBody(m->geom_quat + 4 * g)) {
      bay.error = std::string("the slot needs a box geom '") + names[i] + "' of body 'slot', aligned with its frame";
      return bay;
    }
    pos[i] = m->geom_pos + 3 * g;
    half[i] = m->geom_size + 3 * g;
  }
  bay.x_max_m = pos[0][0] - half[0][0];
  bay.y_max_m = pos[1][1] - half[1][1];
  bay.y_min_m = pos[2][1] + half[2][1];
  // The bay's mouth: where the shorter side wall begins.
  bay.x_min_m = std::max(pos[1][0] - half[1][0], pos[2][0] - half[2][0]);
  if (bay.x_min_m >= bay.x_max_m || bay.y_min_m >= bay.y_max_m) {
    bay.error = "the slot's walls and backrest enclose no bay (left wall at +y, right at -y, backrest at +x)";
    return bay;
  }
  bay.valid = true;
  return bay;
}

BoxInBay LocateBox(const mjModel* m, const mjData* d, const WorldIndex& w, const SlotBay& bay) {
  const mjtNum* q = d->qpos + w.box_qpos;
  mjtNum body_r[9], geom_q[4], geom_r[9];
  mju_quat2Mat(body_r, q + 3);
  mju_mulQuat(geom_q, q + 3, m->geom_quat + 4 * w.box_geom);
  mju_quat2Mat(geom_r, geom_q);
  mjtNum centre[3];
  mju_rotVecMat(centre, m->geom_pos + 3 * w.box_geom, body_r);
  for (int k = 0; k < 3; ++k) centre[k] += q[k];
  const mjtNum* sp = d->xpos + 3 * w.slot_body;
  const mjtNum* s = d->xmat + 9 * w.slot_body;
  // World point → slot frame (x, y): the transpose of the slot's rotation.
  auto to_slot = [&](const mjtNum* p, double* out) {
    const double dx = p[0] - sp[0], dy = p[1] - sp[1], dz = p[2] - sp[2];
    out[0] = s[0] * dx + s[3] * dy + s[6] * dz;
    out[1] = s[1] * dx + s[4] * dy + s[7] * dz;
  };
  BoxInBay r;
  double c[2];
  to_slot(centre, c);
  r.x_m = c[0];
  r.y_m = c[1];
  const mjtNum* h = m->geom_size + 3 * w.box_geom;
  for (int sx = -1; sx <= 1; sx += 2) {
    for (int sy = -1; sy <= 1; sy += 2) {
      const mjtNum local[3] = {sx * h[0], sy * h[1], -h[2]};
      mjtNum corner[3];
      mju_rotVecMat(corner, local, geom_r);
      for (int k = 0; k < 3; ++k) corner[k] += centre[k];
      double cs[2];
      to_slot(corner, cs);
      const double ox = std::max({bay.x_min_m - cs[0], cs[0] - bay.x_max_m, 0.0});
      const double oy = std::max({bay.y_min_m - cs[1], cs[1] - bay.y_max_m, 0.0});
      r.outside_m = std::max(r.outside_m, std::hypot(ox, oy));
    }
  }
  // The face nearest the backrest is the one whose normal points most along slot +x; its
  // centre lies half the box's extent along that axis from the box's centre.
  const double ex_x = std::abs(s[0] * geom_r[0] + s[3] * geom_r[3] + s[6] * geom_r[6]);
  const double ey_x = std::abs(s[0] * geom_r[1] + s[3] * geom_r[4] + s[6] * geom_r[7]);
  const double face_x = ex_x >= ey_x ? c[0] + h[0] * ex_x : c[0] + h[1] * ey_x;
  r.seat_gap_m = bay.x_max_m - face_x;
  // The box looks the same turned half round.
  r.yaw_err_rad = std::remainder(std::atan2(geom_r[3], geom_r[0]) - std::atan2(s[3], s[0]), std::numbers::pi);
  return r;
}

BoxSlotGrader::BoxSlotGrader(const GradingConfig& g, double duration_s)
    : g_(g), time_limit_s_(g.time_limit_s < 0.0 ? duration_s : g.time_limit_s) {}

void BoxSlotGrader::Setup(const StepView& v) {
  set_up_ = true;
  bay_ = ReadSlotBay(v.m, *v.world);
  if (v.world->box_qpos < 0 || v.world->box_geom < 0) {
    bay_.valid = false;
    bay_.error = "the scene has no box (body 'box' with joint 'box_root' and geom 'box_geom')";
  }
  const long n = std::max(1L, std::lround(kRestWindowS / v.m->opt.timestep));
  speed_.assign(static_cast<std::size_t>(n), 0.0);
}

void BoxSlotGrader::Observe(const StepView& v) {
  if (!set_up_) Setup(v);
  const double dt = v.m->opt.timestep;
  t_s_ = v.d->time;
  const TruePose& p = v.robot_pose;
  max_pitch_ = std::max(max_pitch_, std::abs(p.pitch_rad));
  fall_.Check(v);
  if (has_last_) robot_path_m_ += std::hypot(p.x_m - robot_last_[0], p.y_m - robot_last_[1]);
  robot_last_[0] = p.x_m;
  robot_last_[1] = p.y_m;
  if (!bay_.valid) {
    has_last_ = true;
    return;
  }
  contact_.Observe(v);
  // The paper's pattern (Fig. 5B): π_s(P) before the hands first touch the box, π_s(D)
  // while they are on it.
  const bool sagittal_d = v.controller->u_s == Mode::kD;
  if (contact_.hand_contact()) touched_ = true;
  if (!touched_) {
    before_contact_s_ += dt;
    if (!sagittal_d) before_contact_p_s_ += dt;
  } else if (contact_.hand_contact()) {
    in_contact_s_ += dt;
    if (sagittal_d) in_contact_d_s_ += dt;
  }
  const WorldIndex& w = *v.world;
  last_ = LocateBox(v.m, v.d, w, bay_);
  const bool placed = last_.outside_m <= g_.slot_tol_m && std::abs(last_.seat_gap_m) <= g_.seat_tol_m;
  if (!placed) {
    placed_since_s_ = -1.0;
  } else if (placed_since_s_ < 0.0) {
    placed_since_s_ = t_s_;
  }
  const mjtNum* bq = v.d->qpos + w.box_qpos;
  const mjtNum* bv = v.d->qvel + w.box_qvel;  // a free joint's linear velocity is in the world frame
  const double speed = std::sqrt(bv[0] * bv[0] + bv[1] * bv[1] + bv[2] * bv[2]);
  speed_[static_cast<std::size_t>(speed_n_ % static_cast<long>(speed_.size()))] = speed;
  ++speed_n_;
  if (has_last_) box_path_m_ += std::hypot(bq[0] - box_last_[0], bq[1] - box_last_[1]);
  box_last_[0] = bq[0];
  box_last_[1] = bq[1];
  has_last_ = true;
  // Stuck: the hands push but the box does not move (an obstacle, or the box jammed).
  if (contact_.hand_contact() && contact_.hand_force_n() >= kPushingForceN && speed < g_.rest_speed_m_s) {
    stuck_time_s_ += dt;
  }
}

void BoxSlotGrader::Finish(const control::RobotController& /*ctrl*/, GradeReport* r) {
  char buf[240];
  UprightCriterion(max_pitch_, g_, fall_, r);
  const bool ok = set_up_ && bay_.valid;
  const char* no_box = !set_up_ ? "no step was observed" : bay_.error.c_str();
  const double yaw_err_deg = last_.yaw_err_rad * kRadToDeg;

  Criterion in{"box_in_slot", ok && last_.outside_m <= g_.slot_tol_m, last_.outside_m, g_.slot_tol_m, "m", ""};
  if (!in.pass) {
    std::snprintf(buf, sizeof(buf),
                  "a box corner ends %.3f m outside the bay (tolerance %.3f m); box centre (%.3f, %.3f) m, yaw "
                  "%.1f° in the slot frame",
                  last_.outside_m, g_.slot_tol_m, last_.x_m, last_.y_m, yaw_err_deg);
    in.reason = ok ? buf : no_box;
  }
  r->criteria.push_back(in);

  const double gap = last_.seat_gap_m;
  Criterion seated{"box_seated", ok && std::abs(gap) <= g_.seat_tol_m, gap, g_.seat_tol_m, "m", ""};
  if (!seated.pass) {
    std::snprintf(buf, sizeof(buf), "the box's face nearest the backrest ends %.3f m %s it (tolerance %.3f m)",
                  std::abs(gap), gap >= 0.0 ? "short of" : "past", g_.seat_tol_m);
    seated.reason = ok ? buf : no_box;
  }
  r->criteria.push_back(seated);

  const long n = std::min(speed_n_, static_cast<long>(speed_.size()));
  double sum = 0.0;
  for (long i = 0; i < n; ++i) sum += speed_[static_cast<std::size_t>(i)];
  const double mean_speed = n > 0 ? sum / static_cast<double>(n) : 0.0;
  const double window_s = static_cast<double>(n) * (speed_.empty() ? 0.0 : kRestWindowS / speed_.size());
  Criterion rest{
      "box_at_rest", ok && n > 0 && mean_speed < g_.rest_speed_m_s, mean_speed, g_.rest_speed_m_s, "m/s", ""};
  if (!rest.pass) {
    std::snprintf(buf, sizeof(buf), "mean box speed over the last %.2f s was %.3f m/s (limit %.3f m/s)", window_s,
                  mean_speed, g_.rest_speed_m_s);
    rest.reason = ok ? buf : no_box;
  }
  r->criteria.push_back(rest);

  const bool completed = ok && placed_since_s_ >= 0.0;
  const double done_s = completed ? placed_since_s_ : t_s_;
  Criterion tl{"time_limit", completed && done_s <= time_limit_s_, done_s, time_limit_s_, "s", ""};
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
  if (g_.fidelity) contact_.AddCriterion(g_, r);

  r->metrics.emplace_back("completion_time_s", completed ? placed_since_s_ : -1.0);  // −1: never in place
  r->metrics.emplace_back("box_path_m", box_path_m_);
  r->metrics.emplace_back("robot_path_m", robot_path_m_);
  r->metrics.emplace_back("peak_hand_force_n", contact_.peak_hand_force_n());
  r->metrics.emplace_back("box_final_x_m", last_.x_m);
  r->metrics.emplace_back("box_final_y_m", last_.y_m);
  r->metrics.emplace_back("box_final_yaw_err_deg", yaw_err_deg);
  r->metrics.emplace_back("max_abs_pitch_rad", max_pitch_);
  r->metrics.emplace_back("stuck_time_s", stuck_time_s_);
  r->metrics.emplace_back("contact_time_s", contact_.contact_time_s());
  r->metrics.emplace_back("p_share_before_contact",
                          before_contact_s_ > 0.0 ? before_contact_p_s_ / before_contact_s_ : 0.0);
  r->metrics.emplace_back("d_share_in_contact", in_contact_s_ > 0.0 ? in_contact_d_s_ / in_contact_s_ : 0.0);
  if (g_.fidelity) {
    r->metrics.emplace_back("contact_state_agreement", contact_.contact_state_agreement());
    r->metrics.emplace_back("moment_correlation", contact_.moment_correlation());
    r->metrics.emplace_back("hand_force_error_rms_fraction", contact_.force_error_rms_fraction());
    r->metrics.emplace_back("peak_contact_moment_nm", contact_.peak_contact_moment_nm());
  }
}

}  // namespace dlmsim::scenario
