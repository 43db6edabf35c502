#include "grading/criteria.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

namespace dlmsim::grading {
namespace {

// A wheel whose rim moves over the floor faster than this is slipping, not rolling.
constexpr double kSlipSpeedMS = 0.1;
// The robot is set on its wheels at t = 0 and the soft wheel contact takes the first few of its
// 4 ms time constants to carry the weight: the rims move up to 0.05 m/s meanwhile, then less
// than 1 mm/s while the robot balances. Slip is counted from then on.
constexpr double kPlacementSettleS = 0.05;

}  // namespace

void CommonGrading::Declare(Schema* k) {
  k->Number("grading.upright_pitch_rad", &upright_pitch_rad, 0.0, 1.6);
  k->Number("grading.bumpless_nm", &bumpless_nm, 0.0, 100.0);
  k->Number("grading.haptic_force_n", &haptic_force_n, 0.0, 1e4);
  k->Number("grading.haptic_moment_nm", &haptic_moment_nm, 0.0, 1e3);
}

void FallContactDetector::Reset(const mjModel* m, const plant::RobotIndex& robot, const world::SceneIndex& scene) {
  floor_geom_ = scene.floor_geom;
  detected_ = false;
  time_s_ = -1.0;
  forbidden_.assign(m->ngeom, 0);
  for (int g = 0; g < m->ngeom; ++g) {
    const int body = m->geom_bodyid[g];
    const char* name = mj_id2name(m, mjOBJ_BODY, body);
    const bool wheel = name && std::string_view(name).find("wheel") != std::string_view::npos;
    forbidden_[g] = m->body_rootid[body] == robot.root_body && !wheel;
  }
}

bool FallContactDetector::Check(const StepView& v) {
  if (detected_) return true;
  if (floor_geom_ < 0) return false;
  for (int i = 0; i < v.d->ncon; ++i) {
    const mjContact& c = v.d->contact[i];
    const int other = c.geom1 == floor_geom_ ? c.geom2 : (c.geom2 == floor_geom_ ? c.geom1 : -1);
    if (other >= 0 && forbidden_[other]) {
      detected_ = true;
      time_s_ = v.d->time;
      return true;
    }
  }
  return false;
}

void UprightWatch::Observe(const StepView& v) {
  const double pitch = std::abs(v.robot_pose.pitch_rad);
  if (pitch > max_pitch_rad_) {
    max_pitch_rad_ = pitch;
    max_pitch_t_s_ = v.d->time;
  }
  fall_.Check(v);  // torso or arm touching the floor means the robot fell
}

void UprightWatch::AddCriterion(const CommonGrading& g, GradeReport* r, bool with_time) const {
  char buf[160];
  Criterion up{"robot_upright",
               max_pitch_rad_ < g.upright_pitch_rad && !fall_.detected(),
               max_pitch_rad_,
               g.upright_pitch_rad,
               "rad",
               "",
               "largest |pitch| of the robot base over the run; fails also if its body or an arm touched the floor"};
  if (!up.pass) {
    if (fall_.detected()) {
      std::snprintf(buf, sizeof(buf), "robot body touched the floor at t = %.3f s", fall_.time_s());
    } else if (with_time) {
      std::snprintf(buf, sizeof(buf), "|pitch| reached %.3f rad at t = %.3f s", max_pitch_rad_, max_pitch_t_s_);
    } else {
      std::snprintf(buf, sizeof(buf), "|pitch| reached %.3f rad", max_pitch_rad_);
    }
    up.reason = buf;
  }
  r->criteria.push_back(up);
}

void CommonMetrics::Reset(const mjModel* m, const RunIndices& ids) {
  floor_geom_ = ids.scene->floor_geom;
  for (int w = 0; w < 2; ++w) {
    Wheel& wh = wheels_[w];
    const int dof = ids.robot->wheel_qvel[w];
    wh.body = m->dof_bodyid[dof];
    const int jnt = m->dof_jntid[dof];
    for (int i = 0; i < 3; ++i) wh.axle_local[i] = m->jnt_axis[3 * jnt + i];
    // The wheel's floor contact: its sphere (plant/urdf_to_mjcf.cc), whose radius is the
    // rolling radius.
    wh.geom = -1;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] == wh.body && m->geom_type[g] == mjGEOM_SPHERE) {
        wh.geom = g;
        wh.radius_m = m->geom_size[3 * g];
        break;
      }
    }
  }
}

void CommonMetrics::Observe(const StepView& v, double dt_s) {
  time_s_ += dt_s;
  // Wheel slip, for each wheel on the floor this step.
  bool slipping = false;
  for (const Wheel& wh : wheels_) {
    if (wh.geom < 0 || floor_geom_ < 0 || v.d->time < kPlacementSettleS) continue;
    bool on_floor = false;
    for (int i = 0; i < v.d->ncon && !on_floor; ++i) {
      const mjContact& c = v.d->contact[i];
      on_floor = (c.geom1 == wh.geom && c.geom2 == floor_geom_) || (c.geom2 == wh.geom && c.geom1 == floor_geom_);
    }
    if (!on_floor) continue;
    mjtNum vel[6];  // [angular, linear] in world axes, at the wheel's centre
    mj_objectVelocity(v.m, v.d, mjOBJ_BODY, wh.body, vel, 0);
    mjtNum axle[3];
    mju_rotVecMat(axle, wh.axle_local, v.d->xmat + 9 * wh.body);
    // Rolling direction: the axle crossed with the vertical, level.
    const double fx = axle[1], fy = -axle[0], fn = std::hypot(fx, fy);
    if (fn < 1e-6) continue;  // the wheel on its side
    const double along = (vel[3] * fx + vel[4] * fy) / fn;
    const double spin = vel[0] * axle[0] + vel[1] * axle[1] + vel[2] * axle[2];
    const double slip = std::abs(along - wh.radius_m * spin);
    slip_peak_m_s_ = std::max(slip_peak_m_s_, slip);
    slipping = slipping || slip > kSlipSpeedMS;
  }
  if (slipping) slip_time_s_ += dt_s;
  const auto& c = *v.controller;
  if (c.u_s == Mode::kD) time_d_s_[0] += dt_s;
  if (c.u_y == Mode::kD) time_d_s_[1] += dt_s;
  if (c.u_a == Mode::kD) time_d_s_[2] += dt_s;
  if (c.fb_button) feedback_on_s_ += dt_s;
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
  report->metrics.emplace_back("wheel_slip_peak_m_s", slip_peak_m_s_);
  report->metrics.emplace_back("wheel_slip_time_s", slip_time_s_);
  // The moment-feedback button (summary.json's feedback_button lists each change).
  report->metrics.emplace_back("feedback_toggles", static_cast<double>(ctrl.toggle_count() + ctrl.toggles_dropped()));
  report->metrics.emplace_back("feedback_on_time_s", feedback_on_s_);
  report->metrics.emplace_back("feedback_on_share", time_s_ > 0.0 ? feedback_on_s_ / time_s_ : 0.0);
  if (ctrl.toggles_dropped() > 0) {
    report->overflows.push_back({"feedback_button_log", control::RobotController::kMaxToggles, ctrl.toggles_dropped(),
                                 ctrl.first_dropped_toggle_s()});
  }

  char buf[200];
  // The operator never receives more than the HMI's limits.
  const double use = std::max(peak_force_n_ / g_.haptic_force_n, peak_moment_nm_ / g_.haptic_moment_nm);
  Criterion hl{"haptic_limits",
               use <= 1.0,
               use,
               1.0,
               "fraction of limit",
               "",
               "peak haptic force or moment on the operator as a share of the HMI's limit (the larger of the two)"};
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
  Criterion bs{"bumpless_switches",
               worst <= g_.bumpless_nm,
               std::max(0.0, worst),
               g_.bumpless_nm,
               "N·m",
               "",
               "worst wheel-torque jump at a pi_s or pi_y switch beyond what the new law demands with its "
               "references reset (Eq. 6, Eq. 12)"};
  if (ctrl.switch_log_overflowed()) {
    // Switches past the log's capacity were not checked: the criterion cannot vouch for them.
    report->overflows.push_back(
        {"switch_log", control::RobotController::kMaxSwitches, ctrl.switches_dropped(), ctrl.first_dropped_switch_s()});
    bs.pass = false;
    std::snprintf(buf, sizeof(buf), "switch log full: %ld switches from t = %.3f s on were not recorded or checked",
                  ctrl.switches_dropped(), ctrl.first_dropped_switch_s());
    bs.reason = buf;
  } else if (!bs.pass) {
    const auto& e = ctrl.switch_event(worst_i);
    std::snprintf(buf, sizeof(buf), "%s %s→%s at t = %.3f s jumped %.2f N·m beyond the reset law",
                  e.mapping == control::Mapping::kSagittal ? "pi_s" : "pi_y", e.from == Mode::kP ? "P" : "D",
                  e.to == Mode::kP ? "P" : "D", e.time_s, worst);
    bs.reason = buf;
  }
  report->criteria.push_back(bs);
}

}  // namespace dlmsim::grading
