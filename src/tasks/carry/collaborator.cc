#include "tasks/carry/collaborator.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "tasks/carry/latch.h"

namespace dlmsim::tasks::carry {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Minimum-jerk blend 0 → 1 over s ∈ [0, 1]: how a person moves a load from rest to rest.
double MinJerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

double Dist3(const mjtNum* a, const mjtNum* b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

// The lead trajectory's timetable, from its start (tau = 0): forward [0, mv], pause, back
// [back, back + mv], pause, then +angle [r1, r1 + rs], pause, −angle [r2, r2 + 2 rs] (through
// 0 to −angle), pause, back to 0 [r3, r3 + rs].
struct LeadTimes {
  double mv, ps, rs, back, r1, r2, r3, end;
  explicit LeadTimes(const CollaboratorSettings& c)
      : mv(c.move_s),
        ps(c.pause_s),
        rs(c.rotate_s),
        back(mv + ps),
        r1(2.0 * (mv + ps)),
        r2(r1 + rs + ps),
        r3(r2 + 2.0 * rs + ps),
        end(r3 + rs) {}
};

}  // namespace

void CarryWorldSettings::Declare(Schema* k) {
  k->Vec3("world.bar.pose", &bar.pose, -1e3, 1e3);
  k->Number("world.bar.height_m", &bar.height_m, 0.05, 1.5);
  k->Number("world.bar.mass_kg", &bar.mass_kg, 0.05, 5.0);
  k->Number("world.bar.capture_m", &bar.capture_m, 0.0, 0.3);
  k->Number("world.bar.release_m", &bar.release_m, 0.001, 1.0);
  auto& c = collaborator;
  k->Enum("world.collaborator.mode", &c.mode, {"lead", "follow"});
  k->Number("world.collaborator.stiffness_n_m", &c.stiffness_n_m, 1.0, 1e4);
  k->Number("world.collaborator.damping_n_s_m", &c.damping_n_s_m, 0.0, 1e3);
  k->Number("world.collaborator.rot_stiffness_nm_rad", &c.rot_stiffness_nm_rad, 0.0, 1e3);
  k->Number("world.collaborator.rot_damping_nm_s_rad", &c.rot_damping_nm_s_rad, 0.0, 10.0);
  k->Number("world.collaborator.handover_s", &c.handover_s, 0.0, 60.0);
  k->Number("world.collaborator.wait_s", &c.wait_s, 0.0, 3600.0);
  k->Number("world.collaborator.forward_m", &c.forward_m, -3.0, 3.0);
  k->Number("world.collaborator.move_s", &c.move_s, 0.1, 60.0);
  k->Number("world.collaborator.rotate_deg", &c.rotate_deg, -60.0, 60.0);
  k->Number("world.collaborator.rotate_s", &c.rotate_s, 0.1, 60.0);
  k->Number("world.collaborator.pause_s", &c.pause_s, 0.0, 60.0);
  k->Number("world.collaborator.admittance_n_s_m", &c.admittance_n_s_m, 1.0, 1e4);
  k->Number("world.collaborator.rot_admittance_nm_s_rad", &c.rot_admittance_nm_s_rad, 0.01, 1e3);
  k->Number("world.collaborator.resist_at_s", &c.resist_at_s, -1.0, 3600.0);
  k->Number("world.collaborator.resist_s", &c.resist_s, 0.0, 3600.0);
  k->Number("world.collaborator.resist_admittance_n_s_m", &c.resist_admittance_n_s_m, 1.0, 1e5);
}

void EditBarModel(const BarSettings& bar, mjModel* m, const world::SceneIndex& w) {
  if (w.bar_qpos < 0 || w.bar_handle_site[0] < 0 || w.bar_handle_site[1] < 0 || w.bar_centre_site < 0 ||
      w.bar_grip_site < 0 || w.collaborator_mocap < 0 || w.latch_eq[0] < 0 || w.latch_eq[1] < 0 ||
      m->eq_type[w.latch_eq[0]] != mjEQ_CONNECT || m->eq_type[w.latch_eq[1]] != mjEQ_CONNECT) {
    throw InputError(
        "scene: the bar needs joint 'bar_root', sites 'bar_handle_left/right', 'bar_centre', 'bar_far_end', "
        "a mocap body 'collaborator_hand' and connect constraints 'latch_left/right'");
  }
  const double ratio = bar.mass_kg / m->body_mass[w.bar_body];
  m->body_mass[w.bar_body] = bar.mass_kg;
  for (int i = 0; i < 3; ++i) m->body_inertia[3 * w.bar_body + i] *= ratio;
  for (int e : w.latch_eq) SetLatch(m, e, nullptr);
}

void PlaceBar(const BarSettings& bar, const mjModel* m, mjData* d, const world::SceneIndex& w) {
  // The bar level at its height, the collaborator's hand at its far end (same orientation).
  mjtNum* q = d->qpos + w.bar_qpos;
  const mjtNum* centre = m->site_pos + 3 * w.bar_centre_site;  // in the bar frame
  const double yaw = bar.pose[2] * kDeg;
  world::YawQuat(yaw, q + 3);
  const double c = std::cos(yaw), sn = std::sin(yaw);
  q[0] = bar.pose[0] - (c * centre[0] - sn * centre[1]);
  q[1] = bar.pose[1] - (sn * centre[0] + c * centre[1]);
  q[2] = bar.height_m - centre[2];
  const mjtNum* grip = m->site_pos + 3 * w.bar_grip_site;
  mjtNum* h = d->mocap_pos + 3 * w.collaborator_mocap;
  h[0] = q[0] + c * grip[0] - sn * grip[1];
  h[1] = q[1] + sn * grip[0] + c * grip[1];
  h[2] = q[2] + grip[2];
  world::YawQuat(yaw, d->mocap_quat + 4 * w.collaborator_mocap);
}

Collaborator::Collaborator(const mjModel* m, const BarSettings& bar, const CollaboratorSettings& c,
                           const world::SceneIndex& w, const plant::RobotIndex& robot)
    : bar_(bar), c_(c), follow_(c.mode == "follow"), w_(w), robot_(robot) {
  // The collaborator's static share of the weight once the robot holds the other end: the
  // bar's CoM between the handles and the far end, along the bar's axis (its local x).
  const double x_com = m->body_ipos[3 * w.bar_body];
  const double x_handles = 0.5 * (m->site_pos[3 * w.bar_handle_site[0]] + m->site_pos[3 * w.bar_handle_site[1]]);
  const double x_grip = m->site_pos[3 * w.bar_grip_site];
  lift_share_ = std::clamp((x_com - x_handles) / (x_grip - x_handles), 0.0, 1.0);
  const mjtNum* q = m->body_quat + 4 * w.collaborator_body;
  hand_yaw_rad_ = 2.0 * std::atan2(q[3], q[0]);
}

bool Collaborator::WithinCapture(const mjData* d, const world::SceneIndex& w, const plant::RobotIndex& robot,
                                 double capture_m) {
  for (int a = 0; a < 2; ++a) {
    if (Dist3(d->xpos + 3 * robot.hand_body[a], d->site_xpos + 3 * w.bar_handle_site[a]) > capture_m) return false;
  }
  return true;
}

void Collaborator::Latch(mjModel* m, const mjData* d) {
  // The hand closes where it is on the bar: anchor 1 at the hand's centre, anchor 2 that
  // same point in the bar's frame, so the constraint starts satisfied.
  const mjtNum* p = d->xpos + 3 * w_.bar_body;
  const mjtNum* r = d->xmat + 9 * w_.bar_body;
  for (int a = 0; a < 2; ++a) {
    const mjtNum* h = d->xpos + 3 * robot_.hand_body[a];
    const mjtNum dh[3] = {h[0] - p[0], h[1] - p[1], h[2] - p[2]};
    mjtNum anchor[3];
    for (int i = 0; i < 3; ++i) anchor[i] = r[i] * dh[0] + r[3 + i] * dh[1] + r[6 + i] * dh[2];  // Rᵀ (h − p)
    SetLatch(m, w_.latch_eq[a], anchor);
  }
  latched_ = true;
  latch_time_s_ = d->time;
}

void Collaborator::CheckRelease(mjModel* m, const mjData* d) {
  const mjtNum* p = d->xpos + 3 * w_.bar_body;
  const mjtNum* r = d->xmat + 9 * w_.bar_body;
  bool slip = false;
  for (int a = 0; a < 2; ++a) {
    const mjtNum* anchor = m->eq_data + mjNEQDATA * w_.latch_eq[a] + 3;
    mjtNum world[3];
    for (int i = 0; i < 3; ++i)
      world[i] = p[i] + r[3 * i] * anchor[0] + r[3 * i + 1] * anchor[1] + r[3 * i + 2] * anchor[2];
    stretch_m_[a] = Dist3(world, d->xpos + 3 * robot_.hand_body[a]);
    slip |= stretch_m_[a] > bar_.release_m;
  }
  // A grip pulled open lets go of the bar (both hands: the carry is over).
  if (slip) {
    for (int e : w_.latch_eq) SetLatch(m, e, nullptr);
    latched_ = false;
    released_ = true;
  }
}

void Collaborator::StartTrajectory(const mjData* d) {
  trajectory_started_ = true;
  const mjtNum* h = d->mocap_pos + 3 * w_.collaborator_mocap;
  for (int i = 0; i < 3; ++i) hand0_[i] = h[i];
  yaw0_rad_ = hand_yaw_rad_;
  // "Forward" is along the bar from the robot's grip toward the collaborator.
  const mjtNum* r = d->xmat + 9 * w_.bar_body;
  const double n = std::max(1e-9, std::hypot(r[0], r[3]));
  axis_[0] = r[0] / n;
  axis_[1] = r[3] / n;
}

void Collaborator::MoveHand(mjData* d, double t_s, double dt_s) {
  mjtNum* h = d->mocap_pos + 3 * w_.collaborator_mocap;
  const double prev[3] = {h[0], h[1], h[2]};
  const double prev_yaw = hand_yaw_rad_;
  if (follow_) {
    // Admittance: the hand goes with the horizontal force it feels (the reaction of the
    // spring on the bar), and turns with the yaw moment; its height stays. The arm's own
    // damping acts on the hand's velocity too, so solve for it: B v = −(f_e + D v), with
    // f_e the spring force without the hand-velocity term (last step's state).
    if (latched_) {
      const bool resist = Resisting(t_s);
      const double b = resist ? c_.resist_admittance_n_s_m : c_.admittance_n_s_m;
      const double b_rot = c_.rot_admittance_nm_s_rad * (resist ? b / c_.admittance_n_s_m : 1.0);
      h[0] -= dt_s * elastic_n_[0] / (b + c_.damping_n_s_m);
      h[1] -= dt_s * elastic_n_[1] / (b + c_.damping_n_s_m);
      hand_yaw_rad_ -= dt_s * elastic_tz_nm_ / (b_rot + c_.rot_damping_nm_s_rad);
    }
  } else if (latched_ && t_s >= latch_time_s_ + c_.wait_s) {
    if (!trajectory_started_) StartTrajectory(d);
    // Forward, pause, back, pause, then +angle, pause, −angle, pause, back to 0.
    const double tau = t_s - latch_time_s_ - c_.wait_s;
    const LeadTimes lt(c_);
    const double mv = lt.mv, rs = lt.rs;
    double along = c_.forward_m * (MinJerk(tau / mv) - MinJerk((tau - lt.back) / mv));
    const double th = c_.rotate_deg * kDeg;
    const double beta =
        th * (MinJerk((tau - lt.r1) / rs) - 2.0 * MinJerk((tau - lt.r2) / (2.0 * rs)) + MinJerk((tau - lt.r3) / rs));
    if (tau >= lt.r1 && !pivot_set_) {
      // The bar turns about the robot's grip as it is when the turning starts.
      pivot_set_ = true;
      const mjtNum* a = d->site_xpos + 3 * w_.bar_handle_site[0];
      const mjtNum* b = d->site_xpos + 3 * w_.bar_handle_site[1];
      pivot_[0] = 0.5 * (a[0] + b[0]);
      pivot_[1] = 0.5 * (a[1] + b[1]);
      rot_hand0_[0] = hand0_[0] + along * axis_[0];
      rot_hand0_[1] = hand0_[1] + along * axis_[1];
    }
    if (pivot_set_) {
      const double cx = rot_hand0_[0] - pivot_[0], cy = rot_hand0_[1] - pivot_[1];
      const double cb = std::cos(beta), sb = std::sin(beta);
      h[0] = pivot_[0] + cb * cx - sb * cy;
      h[1] = pivot_[1] + sb * cx + cb * cy;
    } else {
      h[0] = hand0_[0] + along * axis_[0];
      h[1] = hand0_[1] + along * axis_[1];
    }
    h[2] = hand0_[2];
    hand_yaw_rad_ = yaw0_rad_ + beta;
  }
  mjtNum* q = d->mocap_quat + 4 * w_.collaborator_mocap;
  q[0] = std::cos(0.5 * hand_yaw_rad_);
  q[1] = 0.0;
  q[2] = 0.0;
  q[3] = std::sin(0.5 * hand_yaw_rad_);
  for (int i = 0; i < 3; ++i) hand_vel_[i] = (h[i] - prev[i]) / dt_s;
  hand_yaw_rate_ = (hand_yaw_rad_ - prev_yaw) / dt_s;
}

bool Collaborator::Resisting(double t_s, double after_s) const {
  if (!follow_ || latch_time_s_ < 0.0 || c_.resist_at_s < 0.0) return false;
  const double tau = t_s - latch_time_s_;
  return tau >= c_.resist_at_s && tau < c_.resist_at_s + c_.resist_s + after_s;
}

double Collaborator::RelaxTime() const { return 5.0 * (c_.admittance_n_s_m + c_.damping_n_s_m) / c_.stiffness_n_m; }

LeadPhase Collaborator::Phase(double t_s) const {
  if (follow_ || latch_time_s_ < 0.0) return LeadPhase::kNone;
  const double tau = t_s - latch_time_s_ - c_.wait_s;
  const LeadTimes lt(c_);
  if (tau < 0.0 || tau >= lt.end) return LeadPhase::kNone;
  const auto within = [tau](double from, double length) { return tau >= from && tau < from + length; };
  if (within(0.0, lt.mv) || within(lt.back, lt.mv)) return LeadPhase::kTranslate;
  if (within(lt.r1, lt.rs) || within(lt.r2, 2.0 * lt.rs) || within(lt.r3, lt.rs)) return LeadPhase::kRotate;
  return LeadPhase::kPause;
}

void Collaborator::Step(mjModel* m, mjData* d, double dt_s) {
  const double t = d->time;
  if (!latched_ && !released_ && WithinCapture(d, w_, robot_, bar_.capture_m)) Latch(m, d);
  if (latched_) CheckRelease(m, d);
  MoveHand(d, t, dt_s);

  // The bar's state from qpos/qvel (xpos is one step old after mj_step). Free joint: world
  // linear velocity, body-frame angular velocity.
  const mjtNum* qp = d->qpos + w_.bar_qpos;
  const mjtNum* qv = d->qvel + w_.bar_qvel;
  mjtNum r[9];
  mju_quat2Mat(r, qp + 3);
  const mjtNum* grip_local = m->site_pos + 3 * w_.bar_grip_site;
  const mjtNum* com_local = m->body_ipos + 3 * w_.bar_body;
  mjtNum arm[3], com_arm[3], omega[3], v_grip[3];
  mju_rotVecMat(arm, grip_local, r);
  mju_rotVecMat(com_arm, com_local, r);
  mju_rotVecMat(omega, qv + 3, r);
  mju_cross(v_grip, omega, arm);
  const mjtNum* h = d->mocap_pos + 3 * w_.collaborator_mocap;
  double f[3];
  for (int i = 0; i < 3; ++i) {
    const double grip = qp[i] + arm[i];
    v_grip[i] += qv[i];
    elastic_n_[i] = c_.stiffness_n_m * (h[i] - grip) - c_.damping_n_s_m * v_grip[i];
    f[i] = elastic_n_[i] + c_.damping_n_s_m * hand_vel_[i];
    spring_n_[i] = f[i];
  }
  // Wrist: rotate the bar toward the hand's orientation (the bar's frame = the hand's).
  mjtNum qinv[4], qerr[4], rotvec[3];
  mju_negQuat(qinv, qp + 3);
  mju_mulQuat(qerr, d->mocap_quat + 4 * w_.collaborator_mocap, qinv);
  mju_quat2Vel(rotvec, qerr, 1.0);
  const double hand_omega[3] = {0.0, 0.0, hand_yaw_rate_};
  double tau[3];
  for (int i = 0; i < 3; ++i) {
    tau[i] = c_.rot_stiffness_nm_rad * rotvec[i] + c_.rot_damping_nm_s_rad * (hand_omega[i] - omega[i]);
  }
  elastic_tz_nm_ = c_.rot_stiffness_nm_rad * rotvec[2] - c_.rot_damping_nm_s_rad * omega[2];
  // Feed-forward lift: the whole weight (at the CoM: held level) until the latch, then over
  // handover_s only the collaborator's end's share (at the grip; the robot's hands take the rest).
  const double weight = -m->body_mass[w_.bar_body] * m->opt.gravity[2];
  const double handed = latched_ && c_.handover_s > 0.0 ? std::clamp((t - latch_time_s_) / c_.handover_s, 0.0, 1.0)
                                                        : (latched_ ? 1.0 : 0.0);
  const double lift_com = (1.0 - handed) * weight, lift_grip = handed * lift_share_ * weight;
  const double at_grip[3] = {f[0], f[1], f[2] + lift_grip};
  // xfrc_applied acts at the CoM: move the grip force there with its moment.
  const double lever[3] = {arm[0] - com_arm[0], arm[1] - com_arm[1], arm[2] - com_arm[2]};
  mjtNum* x = d->xfrc_applied + 6 * w_.bar_body;
  x[0] = at_grip[0];
  x[1] = at_grip[1];
  x[2] = at_grip[2] + lift_com;
  x[3] = tau[0] + lever[1] * at_grip[2] - lever[2] * at_grip[1];
  x[4] = tau[1] + lever[2] * at_grip[0] - lever[0] * at_grip[2];
  x[5] = tau[2] + lever[0] * at_grip[1] - lever[1] * at_grip[0];
}

}  // namespace dlmsim::tasks::carry
