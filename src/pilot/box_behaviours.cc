#include "pilot/box_behaviours.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pilot/behaviours.h"
#include "pilot/box_plan.h"
#include "pilot/steering.h"

namespace dlmsim::pilot {
namespace {

// A hand touches the face when its centre is this close to the face's plane (the hand is a
// 2.5 cm sphere), m.
constexpr double kTouchGapM = 0.035;
// Hands stay this far inside the face's edges (the hand is a 2.5 cm sphere), m.
constexpr double kHandMarginM = 0.04;
// A box that has come this far in a stroke is under way: when it then stops dead it has hit
// something (a slipping breakaway stops and goes again in its first centimetres), m.
constexpr double kHaltAfterM = 0.1;
// A box whose centre is this close to the seat along the slot's axis is at the backrest, m.
constexpr double kAtSeatM = 0.05;
// A box's footprint this close to a side wall's open end touches it (the pilots' caught_within_m).
constexpr double kWallEndTouchM = 0.015;
// Box speed at which the pilot steers with full authority, m/s; how far off the face's
// normal it turns while the box is stuck, rad.
constexpr double kSteerSpeedMS = 0.1;
constexpr double kStuckSteerRad = 0.05;
// Below this box speed the pilot takes the box as stuck, m/s.
constexpr double kStuckSpeedMS = 0.02;
// How quickly the pilot moves its hands toward the contact offset it wants, 1/s.
constexpr double kShiftRatePerS = 2.0;

// The arms a share f of the way from `from` to `to`, joint by joint (`out` may be `to`): a
// phase that starts from the posture the last one left moves off it smoothly.
void BlendArms(const std::array<std::array<double, kArmJoints>, kArms>& from,
               const std::array<std::array<double, kArmJoints>, kArms>& to, double f,
               std::array<std::array<double, kArmJoints>, kArms>* out) {
  for (int a = 0; a < kArms; ++a) {
    for (int j = 0; j < kArmJoints; ++j) (*out)[a][j] = (1.0 - f) * from[a][j] + f * to[a][j];
  }
}

}  // namespace

void PushPosture::Declare(Schema* k) {
  k->Number("params.hand_forward_m", &forward_m, 0.0, 0.58);
  k->Number("params.hand_down_m", &down_m, 0.0, 0.58);
  k->Number("params.hand_spread_m", &spread_m, -0.2, 0.2);
}

void PushPosture::Apply(double shift_m, double lift_m, double weight, Intent* in,
                        const std::array<double, kArms>& reach_m, double narrow_m,
                        const std::array<double, kArms>& raise_m) const {
  const HumanArm arm;
  for (int side = 0; side < kArms; ++side) {
    // Shifting both hands left moves the left hand outward and the right hand inward.
    const double outward = spread_m - narrow_m + (side == 0 ? shift_m : -shift_m);
    const HandTarget t{weight * (forward_m + reach_m[side]), weight * outward,
                       down_m - weight * (lift_m + raise_m[side])};
    const auto q = ArmAnglesFor(arm, side, weight > 0.0 ? t : HandTarget{});
    for (int j = 0; j < kArmJoints; ++j) in->arm_q_rad[side][j] = q[j];
  }
}

void ArmLift::Declare(Schema* k) {
  k->Number("params.lift_m", &lift_m, 0.0, 0.3);
  k->Number("params.lift_pitch_comp_m_per_rad", &pitch_comp_m_per_rad, 0.0, 2.0);
  k->Number("params.lift_from_lean_rad", &from_lean_rad, 0.0, 0.3);
  k->Number("params.lift_full_lean_rad", &full_lean_rad, 0.0, 0.3);
}

std::array<double, kArms> ArmLift::Raise(const Observation& o) {
  if (lift_m <= 0.0) return {};
  effort_ = std::max(
      effort_,
      std::clamp((o.self.theta_h_rad - from_lean_rad) / std::max(1e-6, full_lean_rad - from_lean_rad), 0.0, 1.0));
  const double raise = pitch_comp_m_per_rad * std::max(0.0, o.robot_pitch_rad) + effort_ * lift_m;
  return {raise, raise};
}

void ApproachBox::Declare(Schema* k, ApproachBox* b) {
  b->posture_.Declare(k);
  k->Number("params.standoff_m", &b->standoff_m_, 0.0, 3.0);
  k->Number("params.offset_gain_m_per_rad", &b->offset_gain_m_per_rad_, 0.0, 2.0);
  k->Number("params.max_offset_m", &b->max_offset_m_, 0.0, 0.15);
  k->Number("params.speed_m_s", &b->speed_m_s_, 0.0, 1.0);
  k->Number("params.creep_m_s", &b->creep_m_s_, 0.0, 0.5);
  k->Number("params.k_v", &b->k_v_, 0.1, 10.0);
  k->Number("params.k_y", &b->k_y_, 0.1, 10.0);
  k->Number("params.yaw_gain_per_s", &b->yaw_gain_per_s_, 0.0, 50.0);
  k->Number("params.arms_s", &b->arms_s_, 0.0, 10.0);
}

void ApproachBox::Start(const Observation& o) {
  yaw_cmd_ = o.self.phi_h_rad;
  last_t_ = o.time_s;
}

void ApproachBox::Act(const Observation& o, double t, Intent* in) {
  const double dt = StepDt(o.time_s, &last_t_);
  const double h = BoxPushHeading(o);
  const double nx = std::cos(h), ny = std::sin(h);
  // Off-centre stance: push right of centre to turn the box left, and vice versa.
  const double turn = WrapAngle(PathHeading(o, 0.8) - h);
  const double offset = std::clamp(-offset_gain_m_per_rad_ * turn, -max_offset_m_, max_offset_m_);
  // The robot's lateral error from the line through the offset point along the push axis.
  const double rx = o.robot.x_m - o.box.x_m, ry = o.robot.y_m - o.box.y_m;
  const double lateral = -ny * rx + nx * ry - offset;
  const double gap = HandGap(o);
  // Line following: head back onto the line over a distance of about a metre.
  const double want_heading = WrapAngle(h - std::atan2(lateral, 0.6));
  in->yaw_rad = SteerTorso(o, &yaw_cmd_, want_heading, k_y_, 0.0, yaw_gain_per_s_, dt);
  // Fast while far, a creep for the last part so the hands meet the face gently.
  const double far = std::max(0.0, gap - standoff_m_);
  const double v = std::min(speed_m_s_, std::max(creep_m_s_, 0.8 * far));
  in->lean_rad = std::clamp(v / k_v_, -0.15, 0.15);
  posture_.Apply(0.0, 0.0, arms_s_ > 0.0 ? std::min(1.0, t / arms_s_) : 1.0, in);
}

void LineUp::Declare(Schema* k, LineUp* b) {
  b->posture_.Declare(k);
  k->Number("params.standoff_m", &b->standoff_m_, 0.05, 2.0);
  k->Number("params.turn_tol_rad", &b->turn_tol_rad_, 0.0, 0.5);
  k->Number("params.offset_gain_m_per_rad", &b->offset_gain_m_per_rad_, 0.0, 2.0);
  k->Number("params.max_offset_m", &b->max_offset_m_, 0.0, 0.1);
  k->Number("params.lookahead_m", &b->lookahead_m_, 0.1, 5.0);
  k->Number("params.pre_slot_m", &b->pre_slot_m_, 0.0, 3.0);
  k->Number("params.min_ahead_m", &b->min_ahead_m_, 0.05, 3.0);
  k->Number("params.speed_m_s", &b->speed_m_s_, 0.0, 1.0);
  k->Number("params.creep_m_s", &b->creep_m_s_, 0.0, 0.5);
  k->Number("params.k_v", &b->k_v_, 0.1, 10.0);
  k->Number("params.k_y", &b->k_y_, 0.1, 10.0);
  k->Number("params.yaw_gain_per_s", &b->yaw_gain_per_s_, 0.0, 50.0);
  k->Number("params.steer_lead", &b->steer_lead_, 0.0, 2.0);
  k->Number("params.tol_m", &b->tol_m_, 0.001, 0.2);
  k->Number("params.align_tol_rad", &b->align_tol_rad_, 0.001, 0.2);
  k->Number("params.arms_in", &b->arms_in_, 0.0, 1.0);
  k->Enum("params.face", &b->face_name_, {"back", "right", "left"});
  k->Number("params.done_gap_m", &b->done_gap_m_, -0.1, 0.3);
  k->Enum("params.done_at", &b->done_at_, {"touch", "stance"});
  k->Bool("params.mind_reach", &b->mind_reach_);
  k->Number("params.max_turn_rate_rad_s", &b->max_turn_rate_rad_s_, 0.0, 10.0);
  k->Number("params.side_turn_gain_m_per_rad", &b->side_turn_gain_m_per_rad_, 0.0, 1.0);
  k->Number("params.max_side_offset_m", &b->max_side_offset_m_, 0.0, 0.15);
}

void LineUp::Start(const Observation& o) {
  yaw_cmd_ = o.self.phi_h_rad;
  heading_cmd_ = o.robot.yaw_rad;
  last_t_ = o.time_s;
  stage_ = Stage::kGoto;
  creep_start_s_ = -1.0;
  done_ = false;
  face_ = BoxFaceNamed(face_name_);
  const double h = FaceHeading(o, face_);
  const double turn = WrapAngle(PathHeading(o, lookahead_m_, pre_slot_m_, min_ahead_m_) - h);
  offset_m_ =
      std::abs(turn) <= turn_tol_rad_ ? 0.0 : std::clamp(-offset_gain_m_per_rad_ * turn, -max_offset_m_, max_offset_m_);
  if (face_ != BoxFace::kBack) {
    // A side nudge goes through the face's centre, or, with side_turn_gain set, off it so the
    // push also turns the box toward the slot's heading: on the right face (pushing toward
    // the box's left) a contact behind the centre turns it clockwise, and the stance's
    // left-of-the-push offset is then toward the box's back; on the left face the signs both
    // flip, so one formula serves both. A box caught at the mouth with a corner over a side
    // wall is freed by that turn, and the stance moves back from the bay's walls.
    const double rel = WrapAngle(BoxPushHeading(o) - o.slot.yaw_rad);
    offset_m_ = std::clamp(side_turn_gain_m_per_rad_ * rel, -max_side_offset_m_, max_side_offset_m_);
  }
  // Already on the stance line (only the distance to the face is off): no need to turn
  // away and back, square up and creep in.
  const double lateral = -std::sin(h) * (o.robot.x_m - o.box.x_m) + std::cos(h) * (o.robot.y_m - o.box.y_m);
  if (std::abs(lateral - offset_m_) < tol_m_) stage_ = Stage::kAlign;
  done_ = stage_ == Stage::kAlign && done_at_ == "stance";
}

void LineUp::Act(const Observation& o, double, Intent* in) {
  const double dt = StepDt(o.time_s, &last_t_);
  const double h = FaceHeading(o, face_);
  const double nx = std::cos(h), ny = std::sin(h);
  // Stance: the robot's centre standoff behind the face, offset_m_ left of its centre line
  // (the hands' midpoint then lands offset_m_ from the face's centre).
  const double back = FaceDepth(o, face_) + standoff_m_;
  const double sx = o.box.x_m - back * nx - ny * offset_m_, sy = o.box.y_m - back * ny + nx * offset_m_;
  const double dx = sx - o.robot.x_m, dy = sy - o.robot.y_m;
  const double dist = std::hypot(dx, dy);
  double want = h, lean = 0.0;
  if (stage_ == Stage::kGoto) {
    if (dist < tol_m_) {
      stage_ = Stage::kAlign;
      done_ = done_ || done_at_ == "stance";
    } else {
      // Drive forward or back, whichever faces the stance point more nearly.
      const double toward = std::atan2(dy, dx);
      bool reverse = std::cos(WrapAngle(toward - o.robot.yaw_rad)) < 0.0;
      if (mind_reach_) {
        // The heading with the torso square, and how far either way the torso can take it.
        const double centre = o.robot.yaw_rad - k_y_ * o.self.phi_h_rad;
        const double reach = k_y_ * kYawLimitRad - 0.1;
        const bool fwd_ok = std::abs(WrapAngle(toward - centre)) < reach;
        const bool rev_ok = std::abs(WrapAngle(toward + std::numbers::pi - centre)) < reach;
        if (fwd_ok != rev_ok) reverse = rev_ok;
      }
      want = reverse ? WrapAngle(toward + std::numbers::pi) : toward;
      const double err = WrapAngle(want - o.robot.yaw_rad);
      // Turn on the spot first; drive once roughly facing the point.
      const double v = std::abs(err) > 0.15 ? 0.0 : std::min(speed_m_s_, 0.8 * dist) * std::cos(err);
      lean = (reverse ? -v : v) / k_v_;
    }
  }
  if (stage_ == Stage::kAlign && std::abs(WrapAngle(h - o.robot.yaw_rad)) < align_tol_rad_ &&
      std::abs(o.robot_yaw_rate_rad_s) < 0.05) {
    stage_ = Stage::kCreep;
  }
  if (stage_ == Stage::kCreep) {
    lean = creep_m_s_ / k_v_;
    if (creep_start_s_ < 0.0) creep_start_s_ = o.time_s;
    done_ = done_ || FaceGap(o, face_) < done_gap_m_;
  }
  if (max_turn_rate_rad_s_ > 0.0) {
    const double step = max_turn_rate_rad_s_ * dt;
    heading_cmd_ = WrapAngle(heading_cmd_ + std::clamp(WrapAngle(want - heading_cmd_), -step, step));
  } else {
    heading_cmd_ = want;
  }
  in->yaw_rad = SteerTorso(o, &yaw_cmd_, heading_cmd_, k_y_, steer_lead_, yaw_gain_per_s_, dt);
  in->lean_rad = std::clamp(lean, -0.1, 0.1);
  // Arms drawn in while manoeuvring next to the box, out again for the creep.
  const double out = creep_start_s_ < 0.0 ? 0.0 : std::min(1.0, (o.time_s - creep_start_s_) / 0.5);
  posture_.Apply(0.0, 0.0, arms_in_ + out * (1.0 - arms_in_), in);
}

void PushBox::Declare(Schema* k, PushBox* b) {
  b->posture_.Declare(k);
  k->Number("params.speed_m_s", &b->speed_m_s_, 0.0, 1.0);
  k->Number("params.final_speed_m_s", &b->final_speed_m_s_, 0.0, 1.0);
  k->Number("params.slow_within_m", &b->slow_within_m_, 0.0, 5.0);
  k->Number("params.lookahead_m", &b->lookahead_m_, 0.1, 5.0);
  b->lean_.Declare(k);
  k->Number("params.steer_gain", &b->steer_gain_, -1.0, 5.0);
  k->Number("params.max_steer_rad", &b->max_steer_rad_, 0.0, 1.0);
  k->Number("params.k_y", &b->k_y_, 0.1, 10.0);
  k->Number("params.yaw_gain_per_s", &b->yaw_gain_per_s_, 0.0, 50.0);
  k->Number("params.steer_lead", &b->steer_lead_, 0.0, 2.0);
  k->Number("params.shift_gain_m_per_rad", &b->shift_gain_m_per_rad_, 0.0, 2.0);
  k->Number("params.shift_damping_m_s_per_rad", &b->shift_damping_m_s_per_rad_, 0.0, 5.0);
  k->Number("params.max_shift_m", &b->max_shift_m_, 0.0, 0.15);
  k->Number("params.lift_m", &b->lift_m_, 0.0, 0.3);
}

void PushBox::Start(const Observation& o) {
  yaw_cmd_ = o.self.phi_h_rad;
  lean_.Start(o.time_s);
  yaw_bias_rad_ = 0.0;
  last_t_ = o.time_s;
  shift_m_ = 0.0;
  // Half the distance between the hands as seen: how far the midpoint may move.
  hand_half_span_m_ = 0.5 * std::hypot(o.hand_m[0][0] - o.hand_m[1][0], o.hand_m[0][1] - o.hand_m[1][1]);
}

void PushBox::Act(const Observation& o, double, Intent* in) {
  const double dt = StepDt(o.time_s, &last_t_);
  const SlotView v = BoxInSlotFrame(o);
  const double box_heading = BoxPushHeading(o);
  const double path = PathHeading(o, lookahead_m_);
  const double box_err = WrapAngle(path - box_heading);
  // The robot drives the path; the box, pushed by two hands across its face, turns toward
  // the pusher's heading. Over-steer by the box's lag (steer_gain), limited so the hands
  // stay square enough on the face.
  // The box goes where it is pushed: the robot drives the path heading (over-steering by
  // the box's own lag, steer_gain), never so far off the face's normal that a hand slips
  // off. A box that is not sliding cannot be steered: until it moves, stay square to it.
  const double moving = std::clamp(o.box_speed_m_s / kSteerSpeedMS, 0.0, 1.0);
  const double max_rel = kStuckSteerRad + moving * std::max(0.0, max_steer_rad_ - kStuckSteerRad);
  const double want = WrapAngle(box_heading + std::clamp(box_err + steer_gain_ * box_err, -max_rel, max_rel));
  const double yaw = SteerTorso(o, &yaw_cmd_, want, k_y_, steer_lead_, yaw_gain_per_s_ * moving, dt);
  // Speed loop: slow down for the last stretch into the bay.
  const double to_go = std::max(0.0, -v.along_m);
  const double v_want = to_go < slow_within_m_ ? final_speed_m_s_ + (speed_m_s_ - final_speed_m_s_) * to_go /
                                                                        std::max(1e-6, slow_within_m_)
                                               : speed_m_s_;
  lean_.Act(o, v_want, dt, in);
  // Likewise the torso: the moment feedback turns it, and the pilot holds the yaw it means.
  yaw_bias_rad_ = std::clamp(yaw_bias_rad_ + lean_.adapt_per_s * (yaw - o.self.phi_h_rad) * dt, -0.3, 0.3);
  in->yaw_rad = std::clamp(yaw + yaw_bias_rad_, -kYawLimitRad, kYawLimitRad);
  // r-adjustment: the contact point right of the face's centre turns the box left
  // (counter-clockwise). The pilot watches where its hands are on the face and moves them
  // toward the offset it wants, keeping both hands on the face.
  const double half_face = std::max(0.0, o.box_half_y_m - kHandMarginM);
  // PD on the box's heading: the box turns at a rate set by the offset, so its own yaw
  // rate (seen) damps the correction before it overshoots.
  const double want_offset =
      std::clamp(-shift_gain_m_per_rad_ * box_err + shift_damping_m_s_per_rad_ * o.box_yaw_rate_rad_s, -max_shift_m_,
                 max_shift_m_);
  const double target = std::clamp(want_offset, -half_face + hand_half_span_m_, half_face - hand_half_span_m_);
  shift_m_ = std::clamp(shift_m_ + kShiftRatePerS * dt * (target - HandOffset(o)), -0.15, 0.15);
  posture_.Apply(shift_m_, lift_m_, 1.0, in);
}

void PushLean::Declare(Schema* k) {
  k->Number("params.lean_ff_rad", &lean_ff_rad, -0.3, 0.3);
  k->Number("params.k_lean", &k_lean, 0.0, 5.0);
  k->Number("params.ki_lean", &ki_lean, 0.0, 5.0);
  k->Number("params.ramp_rad_s", &ramp_rad_s, 0.0, 1.0);
  k->Number("params.max_lean_rad", &max_lean_rad, 0.0, 0.4);
  k->Number("params.min_lean_rad", &min_lean_rad, -1.0, 0.4);
  k->Number("params.adapt_per_s", &adapt_per_s, 0.0, 10.0);
  k->Number("params.setpoint_weight", &setpoint_weight, 0.0, 1.0);
  k->Number("params.k_accel", &k_accel, 0.0, 2.0);
  k->Bool("params.own_speed", &own_speed);
  k->Number("params.creep_m_s", &creep_m_s, 0.0, 0.5);
  k->Number("params.overspeed_ratio", &overspeed_ratio, 0.0, 10.0);
  k->Number("params.overspeed_ease_rad_s", &overspeed_ease_rad_s, 0.0, 5.0);
}

void PushLean::Start(double t_s) {
  integral_rad_ = lean_ff_rad;
  bias_rad_ = 0.0;
  giving_s_ = t_s;
  last_speed_m_s_ = 0.0;
  accel_m_s2_ = 0.0;
}

void PushLean::Act(const Observation& o, double v_want_m_s, double dt_s, Intent* in, double cap_rad) {
  const double max_lean = std::min(max_lean_rad, cap_rad);
  // The speed the pilot regulates: the box's, or its own (the robot's) — a pusher whose
  // hands have come off a box that ran ahead must not lean on into the gap and charge it.
  const double v = own_speed ? o.robot_speed_m_s : o.box_speed_m_s;
  // Regulating its own speed, the pilot leans in by the ramp only while its hands are on a
  // box that does not move; with the box run ahead, it closes the gap at a creep.
  const bool touching = !own_speed || HandGap(o) < kTouchGapM;
  const double v_goal = touching ? v_want_m_s : std::min(v_want_m_s, creep_m_s);
  const double v_err = v_goal - v;
  const bool stuck = own_speed ? touching && std::abs(v) < kStuckSpeedMS : v < kStuckSpeedMS;
  const bool overspeed = overspeed_ratio > 0.0 && touching && v > overspeed_ratio * std::max(v_goal, kStuckSpeedMS);
  const double rate =
      stuck ? ramp_rad_s : (overspeed ? std::min(ki_lean * v_err, -overspeed_ease_rad_s) : ki_lean * v_err);
  const double lo = std::min(max_lean, std::max(-max_lean_rad, min_lean_rad));
  // Easing off a surge goes no further than upright: pulling back, the hands leave the face.
  const double floor_rad = overspeed ? std::min(std::max(lo, 0.0), integral_rad_) : lo;
  integral_rad_ = std::clamp(integral_rad_ + rate * dt_s, floor_rad, max_lean);
  // The speed's rate of change as seen, smoothed over ≈ 0.1 s.
  if (dt_s > 0.0) accel_m_s2_ += std::min(1.0, dt_s / 0.1) * ((v - last_speed_m_s_) / dt_s - accel_m_s2_);
  last_speed_m_s_ = v;
  const double lean =
      std::clamp(integral_rad_ + k_lean * (setpoint_weight * v_goal - v) - k_accel * accel_m_s2_, lo, max_lean);
  // Holding a lean against the haptic push: the posture target adapts (as in `lean`).
  bias_rad_ = std::clamp(bias_rad_ + adapt_per_s * (lean - o.self.theta_h_rad) * dt_s, -0.3, 0.3);
  in->lean_rad = lean + bias_rad_;
  if (o.box_speed_m_s >= kStuckSpeedMS || !at_max()) giving_s_ = o.time_s;
}

void HeldLean::Declare(Schema* k) {
  k->Number("params.lean_rad", &lean_rad, -0.3, 0.3);
  k->Number("params.adapt_per_s", &adapt_per_s, 0.0, 10.0);
}

void HeldLean::Act(const Observation& o, double dt_s, Intent* in) {
  bias_rad_ = std::clamp(bias_rad_ + adapt_per_s * (lean_rad - o.self.theta_h_rad) * dt_s, -0.3, 0.3);
  in->lean_rad = lean_rad + bias_rad_;
}

void PushStroke::Declare(Schema* k, PushStroke* b) {
  b->posture_.Declare(k);
  b->lean_.Declare(k);
  k->Number("params.speed_m_s", &b->speed_m_s_, 0.0, 1.0);
  k->Number("params.final_speed_m_s", &b->final_speed_m_s_, 0.0, 1.0);
  k->Number("params.slow_within_m", &b->slow_within_m_, 0.0, 5.0);
  k->Number("params.lookahead_m", &b->lookahead_m_, 0.1, 5.0);
  k->Number("params.pre_slot_m", &b->pre_slot_m_, 0.0, 3.0);
  k->Number("params.min_ahead_m", &b->min_ahead_m_, 0.05, 3.0);
  k->Number("params.stroke_m", &b->stroke_m_, 0.01, 10.0);
  k->Number("params.turn_stroke_m", &b->turn_stroke_m_, 0.01, 10.0);
  k->Number("params.turn_tol_rad", &b->turn_tol_rad_, 0.0, 0.5);
  k->Number("params.max_rel_rad", &b->max_rel_rad_, 0.0, 1.0);
  k->Number("params.max_drift_m", &b->max_drift_m_, 0.0, 0.3);
  k->Number("params.stuck_s", &b->stuck_s_, 0.0, 60.0);
  k->Number("params.tip_rad", &b->tip_rad_, 0.05, 1.0);
  k->Number("params.angle_gain", &b->angle_gain_, 0.0, 5.0);
  k->Number("params.angle_damping_s", &b->angle_damping_s_, 0.0, 20.0);
  k->Number("params.max_curvature_per_m", &b->max_curvature_per_m_, 0.0, 10.0);
  k->Number("params.shift_gain_m_per_rad", &b->shift_gain_m_per_rad_, 0.0, 2.0);
  k->Number("params.shift_damping_m_s_per_rad", &b->shift_damping_m_s_per_rad_, 0.0, 5.0);
  k->Number("params.max_offset_m", &b->max_offset_m_, 0.0, 0.1);
  k->Number("params.centre_rate_per_s", &b->centre_rate_per_s_, 0.0, 10.0);
  k->Number("params.max_shift_m", &b->max_shift_m_, 0.0, 0.15);
  k->Number("params.edge_margin_m", &b->edge_margin_m_, 0.0, 0.15);
  k->Number("params.max_narrow_m", &b->max_narrow_m_, 0.0, 0.1);
  k->Number("params.max_angle_rad", &b->max_angle_rad_, 0.0, 0.5);
  b->arm_lift_.Declare(k);
  k->Number("params.reach_gain", &b->reach_gain_, 0.0, 5.0);
  k->Number("params.max_reach_m", &b->max_reach_m_, 0.0, 0.1);
  k->Number("params.k_y", &b->k_y_, 0.1, 10.0);
  k->Number("params.yaw_gain_per_s", &b->yaw_gain_per_s_, 0.0, 50.0);
  k->Number("params.steer_lead", &b->steer_lead_, 0.0, 2.0);
  k->Number("params.jam_margin_rad", &b->jam_margin_rad_, 0.0, 0.3);
  k->Number("params.jam_s", &b->jam_s_, 0.0, 60.0);
  k->Number("params.stall_pitch_rad", &b->stall_pitch_rad_, 0.0, 1.0);
  k->Number("params.stall_s", &b->stall_s_, 0.0, 60.0);
  k->Number("params.halt_s", &b->halt_s_, 0.0, 10.0);
  k->Number("params.halt_within_m", &b->halt_within_m_, 0.0, 10.0);
  k->Number("params.halt_lean_ratio", &b->halt_lean_ratio_, 0.0, 1.0);
  k->Number("params.halt_light_rad", &b->halt_light_rad_, 0.0, 1.0);
  k->Number("params.bay_half_width_m", &b->bay_.half_width_m, 0.0, 5.0);
  k->Number("params.bay_mouth_m", &b->bay_.mouth_m, 0.0, 5.0);
  k->Number("params.align_check_m", &b->align_check_m_, 0.0, 5.0);
  k->Number("params.final_max_lean_rad", &b->final_max_lean_rad_, 0.0, 0.4);
  k->Number("params.coast_within_m", &b->coast_within_m_, 0.0, 1.0);
  k->Number("params.align_mouth_m", &b->align_mouth_m_, 0.0, 5.0);
  k->Number("params.align_yaw_rad", &b->align_yaw_rad_, 0.0, 1.0);
  k->Number("params.align_lateral_m", &b->align_lateral_m_, 0.0, 1.0);
  k->Number("params.turn_slow_rad", &b->turn_slow_rad_, 0.0, 5.0);
}

void PushStroke::Start(const Observation& o) {
  jammed_ = false;
  stalled_ = false;
  slid_ = false;
  start_s_ = o.time_s;
  start_along_m_ = BoxInSlotFrame(o).along_m;
  slide_lean_max_rad_ = 0.0;
  last_slide_lean_rad_ = 0.0;
  lean_.Start(o.time_s);
  yaw_cmd_ = o.self.phi_h_rad;
  last_t_ = o.time_s;
  box_x0_ = o.box.x_m;
  box_y0_ = o.box.y_m;
  offset0_m_ = HandOffset(o);
  arm_lift_.Start();
  shift_m_ = 0.0;
  narrow_m_ = 0.0;
  heading_cmd_ = o.robot.yaw_rad;
  const double turn = WrapAngle(PathHeading(o, lookahead_m_, pre_slot_m_, min_ahead_m_) - BoxPushHeading(o));
  turn_sign_ = std::abs(turn) <= turn_tol_rad_ ? 0 : (turn > 0.0 ? 1 : -1);
  done_ = false;
}

void PushStroke::Act(const Observation& o, double, Intent* in) {
  const double dt = StepDt(o.time_s, &last_t_);
  const double box_heading = BoxPushHeading(o);
  // Steering (angle_gain > 0): the robot and the box it pushes turn together like one
  // vehicle, the box sliding a little sideways on the floor as they go round. Only a gentle
  // curve keeps the hands from slipping on the face (a tight one drags the face round the
  // other way), so the heading the pilot asks for — the path's, over-steered by the box's
  // error — moves no faster than max_curvature_per_m per metre of box travel.
  if (angle_gain_ > 0.0) {
    const double turn_now = WrapAngle(PathHeading(o, lookahead_m_, pre_slot_m_, min_ahead_m_) - box_heading);
    const double target =
        WrapAngle(box_heading + std::clamp(angle_gain_ * turn_now - angle_damping_s_ * o.box_yaw_rate_rad_s,
                                           -max_angle_rad_, max_angle_rad_));
    const double step = max_curvature_per_m_ * o.box_speed_m_s * dt;
    heading_cmd_ = WrapAngle(heading_cmd_ + std::clamp(WrapAngle(target - heading_cmd_), -step, step));
  } else {
    heading_cmd_ = box_heading;  // square to the face, following the box as it turns
  }
  in->yaw_rad = SteerTorso(o, &yaw_cmd_, heading_cmd_, k_y_, steer_lead_, yaw_gain_per_s_, dt);
  // Slow down for the last stretch into the bay, and while the box must turn much: a box
  // pushed slower turns more per metre.
  const double to_go = std::max(0.0, -BoxInSlotFrame(o).along_m);
  double v_want = to_go < slow_within_m_
                      ? final_speed_m_s_ + (speed_m_s_ - final_speed_m_s_) * to_go / std::max(1e-6, slow_within_m_)
                      : speed_m_s_;
  if (turn_slow_rad_ > 0.0) {
    const double need = std::abs(WrapAngle(PathHeading(o, lookahead_m_, pre_slot_m_, min_ahead_m_) - box_heading));
    v_want = std::max(std::min(v_want, final_speed_m_s_), v_want / (1.0 + need / turn_slow_rad_));
  }
  // Near the seat the pilot leans no harder than final_max_lean_rad: the last centimetres
  // end against the backrest, and a box that stops dead under a hard lean spins the wheels.
  const bool coasting = coast_within_m_ > 0.0 && to_go < coast_within_m_ && start_along_m_ < -coast_within_m_;
  const double cap = coasting ? 0.0 : (final_max_lean_rad_ > 0.0 && to_go < slow_within_m_ ? final_max_lean_rad_ : 1.0);
  lean_.Act(o, v_want, dt, in, cap);
  // The robot drifts sideways along the face as it steers; the pilot moves both hands back
  // toward the contact offset the stroke began with (an unplanned offset turns the box).
  // With shift_gain set the pilot steers by the contact offset itself (the r-adjustment,
  // Fig. 5D/E): right of the face's centre turns the box left; the box's own turn rate damps
  // it. The arms hold that offset as the robot drifts along the face.
  double want_offset = offset0_m_;
  if (shift_gain_m_per_rad_ > 0.0) {
    const double err = WrapAngle(PathHeading(o, lookahead_m_, pre_slot_m_, min_ahead_m_) - box_heading);
    want_offset = std::clamp(-shift_gain_m_per_rad_ * err + shift_damping_m_s_per_rad_ * o.box_yaw_rate_rad_s,
                             -max_offset_m_, max_offset_m_);
  }
  shift_m_ =
      std::clamp(shift_m_ - centre_rate_per_s_ * dt * (HandOffset(o) - want_offset), -max_shift_m_, max_shift_m_);
  if (edge_margin_m_ > 0.0) {
    const double over = OuterHandLateral(o) - (o.box_half_y_m - edge_margin_m_);
    narrow_m_ = std::clamp(narrow_m_ + kShiftRatePerS * dt * over, 0.0, max_narrow_m_);
  }
  // Push out the hand on the side the contact offset should go to (left offset: the left
  // hand turns the box right).
  std::array<double, kArms> reach{};
  if (reach_gain_ > 0.0) {
    const double out = std::clamp(reach_gain_ * want_offset, -max_reach_m_, max_reach_m_);
    reach[out > 0.0 ? 0 : 1] = std::abs(out);
  }
  posture_.Apply(shift_m_, 0.0, 1.0, in, reach, narrow_m_, arm_lift_.Raise(o));
  // When to stop and re-plan.
  const double turn = WrapAngle(PathHeading(o, lookahead_m_, pre_slot_m_, min_ahead_m_) - box_heading);
  // A turning stroke is kept short: an off-centre push turns the box steadily for a few
  // centimetres of travel, then the turn runs away.
  const double limit_m = turn_sign_ != 0 && angle_gain_ <= 0.0 ? turn_stroke_m_ : stroke_m_;
  const bool far = std::hypot(o.box.x_m - box_x0_, o.box.y_m - box_y0_) >= limit_m;
  // Steering by the contact offset alone (no push angle), the stroke is over once the box
  // has turned to the path, or when it needs a turn a straight stroke cannot give.
  const bool by_offset = angle_gain_ <= 0.0 && shift_gain_m_per_rad_ <= 0.0;
  const bool turned = by_offset && turn_sign_ != 0 && turn * turn_sign_ <= 0.0;
  const bool needs_turn = by_offset && turn_sign_ == 0 && std::abs(turn) > 2.0 * turn_tol_rad_;
  const bool askew = std::abs(WrapAngle(o.robot.yaw_rad - box_heading)) > max_rel_rad_;
  // The arms are at the end of their shift and the contact still drifts: re-line-up.
  const bool drifted = std::abs(shift_m_) >= max_shift_m_ && std::abs(HandOffset(o) - want_offset) > max_drift_m_;
  // Jammed (against a wall's end, say): leaning as hard as the pilot will and the box has
  // not moved for stuck_s — back off and plan again rather than lean on until falling.
  const bool sliding = o.box_speed_m_s >= kStuckSpeedMS;
  if (sliding) last_sliding_s_ = o.time_s;
  const double still_s = o.time_s - std::max(last_sliding_s_, start_s_);  // in this stroke
  if (jam_margin_rad_ > 0.0) {
    if (sliding) sliding_lean_rad_ = std::max(sliding_lean_rad_, o.self.theta_h_rad);
    jammed_ = sliding_lean_rad_ >= 0.0 && still_s >= jam_s_ && o.self.theta_h_rad > sliding_lean_rad_ + jam_margin_rad_;
  }
  // Stalled: the robot pitches further than any push that moved a box needed, and the box
  // does not move — stop before it gives and the robot, leaning on it, falls after it.
  if (stall_pitch_rad_ > 0.0) {
    stalled_ = stalled_ || (still_s >= stall_s_ && std::abs(o.robot_pitch_rad) > stall_pitch_rad_);
    jammed_ = jammed_ || stalled_;
  }
  slid_ = slid_ || std::hypot(o.box.x_m - box_x0_, o.box.y_m - box_y0_) > kHaltAfterM;
  const SlotView sv = BoxInSlotFrame(o);
  const bool near_bay = std::hypot(sv.along_m, sv.lateral_m) < halt_within_m_;
  // Nearly at the bay but not lined up with it: pushed on, it would be caught on a side
  // wall's end. Stop short and line up again, off-centre for the turn it still needs.
  const bool misaligned = align_check_m_ > 0.0 && start_along_m_ < -align_check_m_ && sv.along_m > -align_check_m_ &&
                          sv.along_m < -align_mouth_m_ &&
                          (std::abs(sv.yaw_err_rad) > align_yaw_rad_ || std::abs(sv.lateral_m) > align_lateral_m_);
  // ... or at the seat, where the last push is short: the box against the backrest — once
  // it has moved in this stroke. A box that sits askew at the seat has not stopped dead:
  // halted at once, every push there ended 0.15 s in and the pilot backed off, lined up and
  // pushed again, unchanged, for the rest of the run (docs/slotting_notes.md, session 7).
  const bool at_seat = std::abs(sv.along_m) < kAtSeatM && last_sliding_s_ > start_s_;
  if (sliding) {
    slide_lean_max_rad_ = std::max(slide_lean_max_rad_, o.self.theta_h_rad);
    last_slide_lean_rad_ = o.self.theta_h_rad;
  }
  // Coasting into the seat, the pilot took its lean off on purpose: a box that stops there
  // halts; so does one seen against a side wall's open end, whatever the lean it met it with
  // (pushed on, it turns the robot off the face), and one still turned more than
  // align_yaw_rad from the path's heading: the pause is the pilot's chance to line up afresh,
  // off-centre for the turn (pushed on from where the hands are, it reaches the mouth turned).
  const bool at_wall_end = halt_lean_ratio_ > 0.0 && (CaughtAtMouth(o, bay_, 1, kWallEndTouchM) > 0.0 ||
                                                      CaughtAtMouth(o, bay_, -1, kWallEndTouchM) > 0.0);
  const bool leaning_on = halt_lean_ratio_ <= 0.0 || coasting || at_wall_end || std::abs(turn) > align_yaw_rad_ ||
                          slide_lean_max_rad_ >= halt_light_rad_ ||
                          last_slide_lean_rad_ >= halt_lean_ratio_ * slide_lean_max_rad_;
  const bool halted = halt_s_ > 0.0 && near_bay && (slid_ || at_seat) && still_s >= halt_s_ && leaning_on;
  jammed_ = jammed_ || halted;
  const bool stuck = stuck_s_ > 0.0 && lean_.stalled_s(o.time_s) > stuck_s_;
  // The robot tips further than any push needs (it leans on a box that will not give).
  const bool tipping = std::abs(o.robot_pitch_rad) > tip_rad_;
  done_ =
      done_ || far || turned || needs_turn || askew || drifted || stuck || tipping || stalled_ || halted || misaligned;
}

void BackOff::Declare(Schema* k, BackOff* b) {
  b->posture_.Declare(k);
  k->Number("params.speed_m_s", &b->speed_m_s_, 0.0, 1.0);
  k->Number("params.k_v", &b->k_v_, 0.1, 10.0);
  k->Number("params.ease_s", &b->ease_s_, 0.0, 5.0);
  k->Number("params.retract_s", &b->retract_s_, 0.0, 5.0);
  k->Number("params.retract", &b->retract_, 0.0, 1.0);
}

void BackOff::Start(const Observation& o) {
  yaw_cmd_ = o.self.phi_h_rad;
  lean0_rad_ = o.self.theta_h_rad;
  have_arms_ = false;
}

void BackOff::Act(const Observation&, double t, Intent* in) {
  // The arms start from wherever the last phase left them (a shifted push included): the
  // hands must not slide across the face on the way off it.
  if (!have_arms_) {
    arms0_ = in->arm_q_rad;
    have_arms_ = true;
  }
  // Stop pushing first (the lean eases to upright), then take the hands off the face (a
  // robot that turns or rocks while its hands still rest on the box drags the box round by
  // their friction), then back away.
  const double ease = ease_s_ > 0.0 ? std::min(1.0, t / ease_s_) : 1.0;
  const double f = retract_s_ > 0.0 ? std::clamp((t - ease_s_) / retract_s_, 0.0, 1.0) : 1.0;
  in->lean_rad = ease < 1.0 ? (1.0 - ease) * lean0_rad_ : (f < 1.0 ? 0.0 : -std::clamp(speed_m_s_ / k_v_, 0.0, 0.15));
  in->yaw_rad = yaw_cmd_;
  Intent back;
  posture_.Apply(0.0, 0.0, retract_, &back);
  BlendArms(arms0_, back.arm_q_rad, f, &in->arm_q_rad);
}

void LiftBox::Declare(Schema* k, LiftBox* b) {
  b->posture_.Declare(k);
  k->Number("params.lift_m", &b->lift_m_, 0.0, 0.3);
  k->Number("params.ramp_s", &b->ramp_s_, 0.0, 5.0);
  k->Number("params.hold_s", &b->hold_s_, 0.0, 30.0);
  b->lean_.Declare(k);
}

void LiftBox::Start(const Observation& o) {
  yaw_cmd_ = o.self.phi_h_rad;
  lean_.Start();
  last_t_ = o.time_s;
}

void LiftBox::Act(const Observation& o, double t, Intent* in) {
  // Up over ramp_s, held, then down again over ramp_s.
  const double up = ramp_s_ > 0.0 ? std::clamp(std::min(t, 2.0 * ramp_s_ + hold_s_ - t) / ramp_s_, 0.0, 1.0) : 1.0;
  const double dt = StepDt(o.time_s, &last_t_);
  lean_.Act(o, dt, in);
  in->yaw_rad = yaw_cmd_;
  posture_.Apply(0.0, up * lift_m_, 1.0, in);
}

void ProbePush::Declare(Schema* k, ProbePush* b) {
  b->posture_.Declare(k);
  k->Enum("params.hand", &b->hand_, {"left", "right"});
  k->Number("params.reach_m", &b->reach_m_, 0.0, 0.15);
  k->Number("params.ramp_s", &b->ramp_s_, 0.0, 5.0);
  b->lean_.Declare(k);
}

void ProbePush::Start(const Observation& o) {
  yaw_cmd_ = o.self.phi_h_rad;
  lean_.Start();
  last_t_ = o.time_s;
  have_arms_ = false;
}

void ProbePush::Act(const Observation& o, double t, Intent* in) {
  if (!have_arms_) {
    arms0_ = in->arm_q_rad;
    have_arms_ = true;
  }
  const double dt = StepDt(o.time_s, &last_t_);
  lean_.Act(o, dt, in);
  in->yaw_rad = yaw_cmd_;
  const double up = ramp_s_ > 0.0 ? std::min(1.0, t / ramp_s_) : 1.0;
  std::array<double, kArms> reach{};
  reach[hand_ == "left" ? 0 : 1] = up * reach_m_;
  posture_.Apply(0.0, 0.0, 1.0, in, reach);
  if (up < 1.0) BlendArms(arms0_, in->arm_q_rad, up, &in->arm_q_rad);
}

void Nudge::Declare(Schema* k, Nudge* b) {
  b->posture_.Declare(k);
  b->lean_.Declare(k);
  k->Enum("params.face", &b->face_name_, {"back", "right", "left"});
  k->Number("params.speed_m_s", &b->speed_m_s_, 0.0, 1.0);
  k->Number("params.moved_m", &b->moved_m_, 0.0, 2.0);
  k->Number("params.stuck_s", &b->stuck_s_, 0.0, 60.0);
  k->Number("params.k_y", &b->k_y_, 0.1, 10.0);
  k->Number("params.yaw_gain_per_s", &b->yaw_gain_per_s_, 0.0, 50.0);
  k->Number("params.steer_lead", &b->steer_lead_, 0.0, 2.0);
  k->Number("params.bay_clear_m", &b->bay_clear_m_, -1.0, 1.0);
  k->Number("params.max_moved_m", &b->max_moved_m_, 0.0, 5.0);
  k->Number("params.axis_tol_m", &b->axis_tol_m_, -1.0, 1.0);
  k->Number("params.bay_half_width_m", &b->bay_.half_width_m, 0.0, 5.0);
  k->Number("params.bay_mouth_m", &b->bay_.mouth_m, 0.0, 5.0);
}

void Nudge::Start(const Observation& o) {
  lean_.Start(o.time_s);
  face_ = BoxFaceNamed(face_name_);
  yaw_cmd_ = o.self.phi_h_rad;
  last_t_ = o.time_s;
  box_x0_ = o.box.x_m;
  box_y0_ = o.box.y_m;
  done_ = false;
}

void Nudge::Act(const Observation& o, double, Intent* in) {
  const double dt = StepDt(o.time_s, &last_t_);
  in->yaw_rad = SteerTorso(o, &yaw_cmd_, FaceHeading(o, face_), k_y_, steer_lead_, yaw_gain_per_s_, dt);
  lean_.Act(o, speed_m_s_, dt, in);
  posture_.Apply(0.0, 0.0, 1.0, in);
  const bool stuck = stuck_s_ > 0.0 && lean_.stalled_s(o.time_s) > stuck_s_;
  const double moved = std::hypot(o.box.x_m - box_x0_, o.box.y_m - box_y0_);
  // Caught at the mouth on the side pushed: on until that wall's end is clear of the box.
  const int side = face_ == BoxFace::kLeft ? 1 : -1;
  const bool clear = bay_clear_m_ < 0.0 || face_ == BoxFace::kBack || CaughtAtMouth(o, bay_, side, 0.0) < -bay_clear_m_;
  const bool on_axis = axis_tol_m_ < 0.0 || std::abs(BoxInSlotFrame(o).lateral_m) < axis_tol_m_;
  done_ = done_ || stuck || (moved >= moved_m_ && clear && on_axis) || moved >= max_moved_m_;
}

}  // namespace dlmsim::pilot
