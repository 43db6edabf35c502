#include "control/robot_controller.h"

#include <algorithm>
#include <cmath>

namespace dlmsim::control {

ControllerConfig DefaultControllerConfig(const RobotModel& model) {
  ControllerConfig c;
  const BodyParameters& b = model.body();
  c.loco.yaw_inertia = b.yaw_inertia;
  c.loco.wheel_radius_m = b.wheel_radius_m;
  c.loco.track_m = b.track_m;
  c.loco.omega_r = std::sqrt(kGravity / b.com_height_m);
  c.feedback.gamma_r_n = b.total_mass_kg * kGravity;
  c.moment.i_zr = b.yaw_inertia;
  return c;
}

RobotController::RobotController(const RobotModel& model, const ControllerConfig& config)
    : model_(model),
      config_(config),
      design_(DesignSagittal(model.body(), config.vel_weights, config.dcm_q_diag, config.dcm_r, config.dt_s)),
      estimator_(config.loco.wheel_radius_m),
      sagittal_(design_, config.loco),
      yaw_(config.loco),
      arms_(model, config.manipulation),
      contact_(config.contact),
      wrench_(model) {}

void RobotController::Reset(const RobotSensors& s) {
  last_fresh_s_ = s.time_s;
  estimator_.Reset(s);
  estimator_.Update(s, LeanOffset(s), &status_.base);
  sagittal_.ResetPosition(status_.base);
  yaw_.ResetOffset(status_.base.yaw_rad, 0.0);
  arms_.Reset(Mode::kP);
  started_ = true;
}

double RobotController::LeanOffset(const RobotSensors& s) const {
  // Pitch that puts the body CoM (which moves with the arms) over the axle.
  const Eigen::Vector3d c = model_.BodyCom(s.arm_q_rad);
  return -std::atan2(c.x(), c.z());
}

void RobotController::RecordSwitch(const SwitchEvent& e) {
  if (switch_count_ >= kMaxSwitches) {
    ++switches_dropped_;  // reported (summary.json overflows) and failing bumpless_switches
    return;
  }
  switches_[switch_count_++] = e;
}

void RobotController::ApplyModeChanges(const HmiSample& h) {
  // Mode changes take effect at the start of a control update (prepared off the hot path,
  // applied at the update boundary), so the step is computed wholly under one law.
  const BaseState& b = status_.base;
  if (h.u_s != status_.u_s) {
    SwitchEvent e{0.0, Mapping::kSagittal,  status_.u_s, h.u_s, last_sagittal_torque_nm_, 0.0,
                  0.0, sagittal_.x_des_m(), 0.0};
    SagittalController old_law = sagittal_;
    e.torque_old_law_nm =
        old_law.Update(status_.u_s, b, h.theta_h_rad, h.dtheta_h_rad_s, config_.dt_s) * config_.loco.wheel_radius_m;
    SagittalController reset_law = sagittal_;
    reset_law.ResetPosition(b);
    e.torque_reset_law_nm =
        reset_law.Update(h.u_s, b, h.theta_h_rad, h.dtheta_h_rad_s, config_.dt_s) * config_.loco.wheel_radius_m;
    if (status_.u_s == Mode::kD && h.u_s == Mode::kP && config_.apply_switch_resets) {
      sagittal_.ResetPosition(b);  // Eq. 6: +x_des = −x_R
    }
    e.ref_after = sagittal_.x_des_m();
    status_.u_s = h.u_s;
    RecordSwitch(e);
    pending_s_ = switch_count_ - 1;
  }
  if (h.u_y != status_.u_y) {
    SwitchEvent e{0.0, Mapping::kYaw, status_.u_y, h.u_y, last_yaw_torque_nm_, 0.0, 0.0, yaw_.yaw_des_rad(), 0.0};
    YawController old_law = yaw_;
    e.torque_old_law_nm = old_law.Update(status_.u_y, b, h.phi_h_rad, h.dphi_h_rad_s);
    e.ref_before = status_.u_y == Mode::kP ? yaw_.yaw_des_rad() : b.yaw_rad;
    YawController reset_law = yaw_;
    if (h.u_y == Mode::kP) reset_law.ResetOffset(b.yaw_rad, h.phi_h_rad);
    e.torque_reset_law_nm = reset_law.Update(h.u_y, b, h.phi_h_rad, h.dphi_h_rad_s);
    if (status_.u_y == Mode::kD && h.u_y == Mode::kP && config_.apply_switch_resets) {
      yaw_.ResetOffset(b.yaw_rad, h.phi_h_rad);  // Eq. 12: +φ_offset = −φ_R − k_y −φ_H
    }
    status_.u_y = h.u_y;
    e.ref_after = h.u_y == Mode::kP ? config_.loco.k_y * h.phi_h_rad + yaw_.offset_rad() : b.yaw_rad;
    RecordSwitch(e);
    pending_y_ = switch_count_ - 1;
  }
  if (h.u_a != status_.u_a) {
    SwitchEvent e{0.0, Mapping::kArms, status_.u_a, h.u_a, 0.0, 0.0, 0.0, 0.0, 0.0};
    status_.u_a = h.u_a;
    RecordSwitch(e);
  }
}

void RobotController::Update(const RobotSensors& s, const HmiSample& sample, Command* cmd, HapticFeedback* fb) {
  if (!started_) Reset(s);
  const double dt = config_.dt_s;
  estimator_.Update(s, LeanOffset(s), &status_.base);
  const BaseState& b = status_.base;

  // Link watchdog: no fresh operator sample for longer than watchdog_s puts the robot in a
  // safe hold (π_s P at zero speed where it is, π_y P on the present heading, arms held)
  // until samples return; both edges reset the references so neither one lurches.
  if (sample.seq != last_seq_) {
    last_seq_ = sample.seq;
    last_fresh_s_ = s.time_s;
  }
  const bool stale = s.time_s - last_fresh_s_ > config_.watchdog_s;
  if (stale && !status_.watchdog_hold) {
    status_.watchdog_hold = true;
    ++status_.watchdog_events;
    sagittal_.ResetPosition(b);
    yaw_.ResetOffset(b.yaw_rad, 0.0);
    hold_arm_q_ = s.arm_q_rad;
  } else if (!stale && status_.watchdog_hold) {
    status_.watchdog_hold = false;
    if (sample.u_s == Mode::kP) sagittal_.ResetPosition(b);
    if (sample.u_y == Mode::kP) yaw_.ResetOffset(b.yaw_rad, sample.phi_h_rad);
  }
  HmiSample held_sample;
  if (status_.watchdog_hold) {
    status_.watchdog_hold_s += dt;
    held_sample.arm_q_rad = hold_arm_q_;  // neutral lean and yaw, all P, arms where they were
    held_sample.seq = sample.seq;
    held_sample.u_fb = status_.fb_button;  // a silent link presses no button
  }
  const HmiSample& h = status_.watchdog_hold ? held_sample : sample;

  const int first_new_switch = switch_count_;
  const long dropped_before = switches_dropped_;
  ApplyModeChanges(h);
  for (int i = first_new_switch; i < switch_count_; ++i) switches_[i].time_s = s.time_s;
  if (dropped_before == 0 && switches_dropped_ > 0) first_dropped_switch_s_ = s.time_s;
  if (h.u_fb != status_.fb_button) {
    status_.fb_button = h.u_fb;
    if (toggle_count_ < kMaxToggles) {
      toggles_[toggle_count_++] = {s.time_s, h.u_fb};
    } else if (toggles_dropped_++ == 0) {  // reported in summary.json's overflows
      first_dropped_toggle_s_ = s.time_s;
    }
  }

  if (!status_.fallen && std::abs(b.theta_rad) > config_.fall_pitch_rad) {
    status_.fallen = true;
    status_.fall_time_s = s.time_s;
  }

  const double r = config_.loco.wheel_radius_m;
  if (status_.fallen) {
    // Safe state: wheels damped, arms holding where they are with gravity compensation.
    for (int w = 0; w < 2; ++w) cmd->wheel_torque_nm[w] = -config_.fallen_wheel_damping * s.wheel_rate_rad_s[w];
    status_.wheel_force_n = status_.sagittal_torque_nm = status_.yaw_torque_nm = 0.0;
  } else {
    const double force = sagittal_.Update(status_.u_s, b, h.theta_h_rad, h.dtheta_h_rad_s, dt);
    // Balance before heading: the yaw torque gets only the wheels' headroom left by the
    // sagittal torque, so a large heading step cannot saturate the wheels and take the
    // pitch loop's authority away (the robot would fall).
    const double headroom = std::max(0.0, model_.body().wheel_effort_nm - 0.5 * std::abs(force * r));
    const double tau_y = std::clamp(yaw_.Update(status_.u_y, b, h.phi_h_rad, h.dphi_h_rad_s), -headroom, headroom);
    status_.wheel_force_n = force;
    status_.sagittal_torque_nm = force * r;
    status_.yaw_torque_nm = tau_y;
    // Sagittal torque split equally; yaw torque added differentially (+ turns left).
    cmd->wheel_torque_nm[0] = 0.5 * status_.sagittal_torque_nm - tau_y;
    cmd->wheel_torque_nm[1] = 0.5 * status_.sagittal_torque_nm + tau_y;
  }
  if (pending_s_ >= 0) {
    switches_[pending_s_].torque_after_nm = status_.sagittal_torque_nm;
    pending_s_ = -1;
  }
  if (pending_y_ >= 0) {
    switches_[pending_y_].torque_after_nm = status_.yaw_torque_nm;
    pending_y_ = -1;
  }
  last_sagittal_torque_nm_ = status_.sagittal_torque_nm;
  last_yaw_torque_nm_ = status_.yaw_torque_nm;

  // Arms (π_A, Eq. 13–17): gravity in the torso frame from the IMU attitude (legs are rigid);
  // a fall or a silent link holds them where they are.
  const Eigen::Vector3d g_torso = GravityInTorso(model_, s.pitch_rad, s.roll_rad);
  arms_.SetHoldPose(status_.fallen || status_.watchdog_hold, s);
  arms_.Update(s, h, g_torso, s.time_s, &cmd->arm_torque_nm);
  // Contact sensing and the external wrench from measured motor torques (Eq. 25).
  contact_.Update(s);
  wrench_.Update(s, contact_.Lambdas());
  status_.contact = contact_.mode();
  for (int a = 0; a < kArms; ++a) {
    status_.hand_force_n[a] = wrench_.hand_force_heading_n(a);
    status_.hand_pos_m[a] = arms_.status(a).x_m;
    status_.arm_alpha[a] = arms_.status(a).d_weight;
  }
  status_.moment_ext_z_nm = wrench_.moment_ext_nm().z();
  status_.force_ext_x_n = wrench_.force_x_ext_n();
  // Eq. 23 with Eq. 26 (full or contact-only), saturated at the HMI's 20 N·m; on request,
  // only while the operator's button is on.
  status_.moment_fb_nm =
      config_.moment.on_request && !status_.fb_button
          ? 0.0
          : MomentFeedback(config_.moment, WheelYawMoment(model_.body(), s.wheel_torque_nm), status_.moment_ext_z_nm);

  status_.x_des_m = sagittal_.x_des_m();
  status_.dx_des_m_s = sagittal_.dx_des_m_s();
  status_.yaw_des_rad = yaw_.yaw_des_rad();
  status_.theta_des_rad = sagittal_.theta_des_rad();
  // DCMs of Eq. 3 / Eq. 4 from the robot's pitch and the operator's sample.
  status_.xi_r = b.theta_rad + b.dtheta_rad_s / config_.loco.omega_r;
  status_.xi_h = h.theta_h_rad + h.dtheta_h_rad_s / config_.loco.omega_h;
  status_.theta_h_rad = h.theta_h_rad;
  status_.phi_h_rad = h.phi_h_rad;
  fb->time_s = s.time_s;
  fb->force_x_n = SagittalFeedbackForce(config_.feedback, status_.xi_r, status_.xi_h, status_.force_ext_x_n);
  fb->moment_z_nm = status_.moment_fb_nm;
}

}  // namespace dlmsim::control
