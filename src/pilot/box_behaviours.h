// Box behaviours of the slotting pilot (paper §V-A, Fig. 5): approach the box off-centre,
// push it home in π_s(D) steering by the robot's heading and by shifting the hand contact
// points (the r-adjustment, Fig. 5D/E), and lift with the arms to break stiction (Fig. 7).
// Closed loop on the box and slot the pilot sees; registered in behaviours.cc.
#ifndef DLMSIM_PILOT_BOX_BEHAVIOURS_H_
#define DLMSIM_PILOT_BOX_BEHAVIOURS_H_

#include <array>
#include <string>

#include "core/schema.h"
#include "pilot/arm_pose.h"
#include "pilot/box_plan.h"
#include "pilot/scripted.h"

namespace dlmsim::pilot {

// The arm posture for pushing: both hands forward and down (operator's metres), shifted
// sideways together by shift_m (left positive) and raised by lift_m; reach_m puts one hand
// further forward than the other (left, right).
struct PushPosture {
  double forward_m = 0.30;
  double down_m = 0.45;
  double spread_m = -0.06;  // both hands outward (negative: in toward the midline)
  void Declare(Schema* k);
  // narrow_m draws both hands in toward each other (on top of spread_m); raise_m lifts each
  // hand further (left, right), on top of lift_m.
  void Apply(double shift_m, double lift_m, double weight, Intent* in, const std::array<double, kArms>& reach_m = {},
             double narrow_m = 0.0, const std::array<double, kArms>& raise_m = {}) const;
};

// The arm lift (paper §V-A: "an upward lift with the arms, to break stiction"). Pushing, the
// robot leans, and its hands — carried by the torso, ≈ 0.4 m ahead of the wheel axle — sink
// down the face and drag the box down into the floor. The pilot raises its own hands as it
// sees the robot pitch (pitch_comp_m_per_rad of own-hand raise per radian), and lifts by
// lift_m more once it leans into the push: a hand held on the face by its friction then
// presses up, lifting the box by at most the hand friction times the push.
struct ArmLift {
  double lift_m = 0.0;                // own-hand raise for the lift (0: no lift), m
  double pitch_comp_m_per_rad = 0.4;  // own-hand raise per radian of the robot's seen pitch
  // The lift comes in with the push, from lean from_lean_rad to full_lean_rad of the pilot's
  // own lean: raised while the hand barely presses on the face, the hand would slide up it
  // (to the box's top edge) and lift nothing once the push builds.
  double from_lean_rad = 0.02, full_lean_rad = 0.06;
  void Declare(Schema* k);
  void Start() { effort_ = 0.0; }
  // The raise of each hand (operator's metres, for PushPosture::Apply's raise_m). Once in,
  // the lift stays in for the push: let go as the lean eases, the hands would drop onto the
  // face, press the box down and stop it dead.
  std::array<double, kArms> Raise(const Observation& o);

 private:
  double effort_ = 0.0;
};

// Drives (P/P) to a stance behind the box's pushed face, offset sideways toward the side
// that makes the first push turn the box toward the slot, then creeps forward with the
// arms out until the hands touch.
class ApproachBox final : public Behaviour {
 public:
  static void Declare(Schema* k, ApproachBox* b);
  void Start(const Observation& o) override;
  void Act(const Observation& o, double t, Intent* in) override;

 private:
  PushPosture posture_;
  double standoff_m_ = 0.25, offset_gain_m_per_rad_ = 0.1, max_offset_m_ = 0.03;
  double speed_m_s_ = 0.25, creep_m_s_ = 0.06, k_v_ = 3.0, k_y_ = 1.5, yaw_gain_per_s_ = 2.0;
  double arms_s_ = 1.0;
  double yaw_cmd_ = 0.0, last_t_ = 0.0;
};

// Lines up for the next push stroke (P/P): picks the stance from the box and slot it sees —
// behind the pushed face, square to it, offset sideways when the box must turn (right of
// centre turns it left) — turns toward the stance and drives there, turns square to the
// face, then creeps forward until the hands touch. A differential drive cannot step
// sideways, so it turns, drives and turns rather than steering onto a line.
class LineUp final : public Behaviour {
 public:
  static void Declare(Schema* k, LineUp* b);
  void Start(const Observation& o) override;
  void Act(const Observation& o, double t, Intent* in) override;
  // Creeping in and the hands within done_gap_m of the face (for a side face, where the
  // back face's hand gap of the phase conditions does not apply); with done_at: stance, as
  // soon as the robot stands at the stance (before squaring up: a phase that must switch
  // π_y to re-centre the torso's reach comes between).
  bool Done() const override { return done_; }

 private:
  enum class Stage { kGoto, kAlign, kCreep };
  PushPosture posture_;
  double standoff_m_ = 0.35, turn_tol_rad_ = 0.05, offset_gain_m_per_rad_ = 0.2, max_offset_m_ = 0.02;
  double lookahead_m_ = 0.8, pre_slot_m_ = 0.0, min_ahead_m_ = 0.15;
  double speed_m_s_ = 0.2, creep_m_s_ = 0.05, k_v_ = 3.0, k_y_ = 1.5;
  double yaw_gain_per_s_ = 2.0, steer_lead_ = 0.5, tol_m_ = 0.02, align_tol_rad_ = 0.01;
  double arms_in_ = 0.7;  // arm reach while manoeuvring, share of the push posture
  // The face to line up on: back (the push toward the slot), or the box's right or left
  // side (a sideways nudge); a side face is lined up on at its centre.
  std::string face_name_ = "back";
  BoxFace face_ = BoxFace::kBack;
  // A side face's stance moves along the face by this much per radian of the box's heading
  // off the slot's (0: at the face's centre), at most max_side_offset_m, so the nudge turns
  // the box toward the slot's heading as it moves it.
  double side_turn_gain_m_per_rad_ = 0.0, max_side_offset_m_ = 0.08;
  double done_gap_m_ = 0.03;
  std::string done_at_ = "touch";
  // Mind the torso's reach: π_y(P) puts the heading within k_y·π/3 of its offset (the
  // heading with the torso square), so drive forward or back, whichever heading the torso
  // can reach (the nearer if both); and square up no further than it can.
  bool mind_reach_ = false;
  // The heading asked for turns toward the one wanted at most this fast (0: at once). A
  // turn on the spot asked for at once spins the robot at ≈3 rad/s; braking that, a wheel
  // slips, the odometry runs away and the robot falls.
  double max_turn_rate_rad_s_ = 0.0, heading_cmd_ = 0.0;
  bool done_ = false;
  double yaw_cmd_ = 0.0, last_t_ = 0.0, offset_m_ = 0.0, creep_start_s_ = -1.0;
  Stage stage_ = Stage::kGoto;
};

// The lean a pusher holds, found by feel: the pilot does not know the box's mass or
// friction, so while the box is stuck it leans in slowly (ramp) until it gives, and once it
// slides a PI loop on the box's speed keeps it going without shoving a light box away.
struct PushLean {
  double lean_ff_rad = 0.04, k_lean = 0.1, ki_lean = 0.1, ramp_rad_s = 0.03, max_lean_rad = 0.16, adapt_per_s = 1.0;
  // The least lean while pushing; 0 keeps a pusher from pulling back off the face when a
  // light box runs ahead of the speed wanted (default: as far back as forward).
  double min_lean_rad = -1.0;
  // How much of the speed wanted the proportional term sees (setpoint weight b: the lean is
  // the integral + k_lean·(b·v_want − v)). With 1, a pusher leans in by k_lean·v_want at once
  // against a box that has not moved yet, and the box, once it gives, surges; with 0 the
  // lean builds by the ramp and eases as the box speeds up.
  double setpoint_weight = 1.0;
  // Easing as the box speeds up: the lean is lowered by k_accel per m/s² of the box's seen
  // acceleration (a pusher sees and feels the box give and takes weight off before it runs).
  double k_accel = 0.0;
  // Regulate the robot's own speed rather than the box's (the same while the hands push it).
  bool own_speed = false;
  double creep_m_s = 0.05;  // own speed back onto a box that ran ahead (own_speed)
  // With overspeed_ratio set: going faster than overspeed_ratio times the speed wanted, the
  // pilot takes its lean off at overspeed_ease_rad_s (a box that breaks free near the bay
  // surges; the slow PI would still be leaning when it hits the backrest or a wall's end).
  double overspeed_ratio = 0.0, overspeed_ease_rad_s = 0.3;
  void Declare(Schema* k);
  void Start(double t_s);
  // The lean has reached its cap: the pilot will not push harder.
  bool at_max() const { return integral_rad_ >= max_lean_rad - 1e-9; }
  // Sets in->lean_rad for the box speed wanted, leaning no further than cap_rad.
  void Act(const Observation& o, double v_want_m_s, double dt_s, Intent* in, double cap_rad = 1.0);
  // How long the pilot has leant as hard as it will without the box moving (s).
  double stalled_s(double t_s) const { return t_s - giving_s_; }

 private:
  double integral_rad_ = 0.0, bias_rad_ = 0.0;
  double giving_s_ = 0.0;  // last time the box moved or the lean was below its cap
  double last_speed_m_s_ = 0.0, accel_m_s2_ = 0.0;
};

// A fixed lean held against the haptic push: the posture target adapts (as in `lean`).
struct HeldLean {
  explicit HeldLean(double lean) : lean_rad(lean) {}
  double lean_rad, adapt_per_s = 1.0;
  void Declare(Schema* k);
  void Start() { bias_rad_ = 0.0; }
  void Act(const Observation& o, double dt_s, Intent* in);

 private:
  double bias_rad_ = 0.0;
};

// Pushes the box into the slot in π_s(D): a speed loop on the box's speed sets the lean
// (DCM) target; π_y(P) steers the robot's heading onto the pure-pursuit path heading with
// over-steer on the box's heading error; the hands shift sideways to turn the box (r).
class PushBox final : public Behaviour {
 public:
  static void Declare(Schema* k, PushBox* b);
  void Start(const Observation& o) override;
  void Act(const Observation& o, double t, Intent* in) override;

 private:
  PushPosture posture_;
  double speed_m_s_ = 0.15, final_speed_m_s_ = 0.06, slow_within_m_ = 0.6, lookahead_m_ = 0.8;
  PushLean lean_;
  double steer_gain_ = 0.0, max_steer_rad_ = 0.3, k_y_ = 1.5, yaw_gain_per_s_ = 1.5, steer_lead_ = 0.5;
  double shift_gain_m_per_rad_ = 0.15, shift_damping_m_s_per_rad_ = 0.3, max_shift_m_ = 0.04, lift_m_ = 0.0;
  double yaw_cmd_ = 0.0, last_t_ = 0.0;
  double shift_m_ = 0.0, hand_half_span_m_ = 0.1, yaw_bias_rad_ = 0.0;
};

// One push stroke of the slotting pilot (paper §V-A, Fig. 5): in π_s(D) the robot pushes
// square to the box's face from where the approach put it; the contact offset the approach
// chose turns the box (the r-adjustment, Fig. 5D/E). The stroke ends (Done) — and the pilot
// backs off to re-plan from what it sees — once the box has gone stroke_m, has turned to
// the heading the path wants, needs a turn it is not getting, or is no longer square to
// the robot (a hand about to lose the face).
class PushStroke final : public Behaviour {
 public:
  static void Declare(Schema* k, PushStroke* b);
  void Start(const Observation& o) override;
  void Act(const Observation& o, double t, Intent* in) override;
  bool Done() const override { return done_; }
  // With jam_margin_rad set: the box has not moved for jam_s while the pilot leans more
  // than jam_margin_rad beyond the most it has leant while this box was sliding (its own
  // lean, felt; remembered across strokes) — pushing harder than it takes to move this box,
  // and it does not move: something holds it. With stall_pitch_rad set, also when the box
  // has not moved for stall_s with the robot pitched beyond stall_pitch_rad (seen).
  bool Jammed() const override { return jammed_; }

 private:
  PushPosture posture_;
  PushLean lean_;
  double jam_margin_rad_ = 0.0, jam_s_ = 2.0, sliding_lean_rad_ = -1.0, last_sliding_s_ = -1e9, start_s_ = 0.0;
  // With stall_pitch_rad set, also jammed (and the stroke over) once the box has not moved
  // for stall_s while the robot pitches beyond stall_pitch_rad: in π_s(D) against a box that
  // will not give the robot leans on it further and further, and falls when it gives.
  double stall_pitch_rad_ = 0.0, stall_s_ = 1.0;
  // With halt_s set, also jammed (and over) once a box that has come 10 cm in this stroke
  // (at the seat: that has moved at all) stops dead for halt_s: it has hit something (the
  // backrest, a wall's end) and the robot, leaning on it, must stop pushing at once (paper
  // §V-A: "once the box stops moving, the pilot ceases pushing").
  double halt_s_ = 0.0, halt_within_m_ = 0.8;  // ... with its centre within halt_within_m of the seat
  // With halt_lean_ratio set, a box that stops has halted only if, when it last moved, the
  // pilot was leaning at least that share of the most it leant while the box slid in this
  // stroke (its own lean, felt): a box that comes to rest as the pilot eases off a surge has
  // hit nothing, and the pilot leans in again rather than stopping to line up afresh. One
  // that hits the backrest or a wall's end stops under the lean that was sliding it.
  // Only for a box that slid under less than halt_light_rad of lean: leaning in again on a heavy
  // box near the bay's mouth is the stall regime (a lean near stall_pitch_rad), so one that
  // stops is halted and the pilot lines up afresh, eased or not.
  double halt_lean_ratio_ = 0.0, halt_light_rad_ = 1.0, slide_lean_max_rad_ = 0.0, last_slide_lean_rad_ = 0.0;
  BayView bay_;  // the bay as seen, for a box against a side wall's open end
  bool slid_ = false;
  // With turn_slow_rad set, the speed wanted is divided by 1 + (turn the path wants, rad) /
  // turn_slow_rad (never below final_speed_m_s).
  double turn_slow_rad_ = 0.0;
  // With align_check_m set, the stroke is also over once the box's centre is within
  // align_check_m of the seat, not yet past align_mouth_m of it (the mouth), and turned more
  // than align_yaw_rad from the slot's axis or more than align_lateral_m off it.
  // Checked only on a stroke that began further out (a stroke begun inside the zone is the
  // one that turns the box the rest of the way).
  double align_check_m_ = 0.0, align_mouth_m_ = 0.3, align_yaw_rad_ = 0.1, align_lateral_m_ = 0.1;
  double start_along_m_ = 0.0;
  double final_max_lean_rad_ = 0.0;  // lean cap within slow_within_m of the seat (0: none)
  // With coast_within_m set, a stroke begun further out than coast_within_m from the seat
  // stops leaning once the box is within it: the box slides the last centimetres on its own
  // momentum and the robot's, rather than meeting the backrest under a lean.
  double coast_within_m_ = 0.0;
  bool jammed_ = false, stalled_ = false;
  double speed_m_s_ = 0.15, final_speed_m_s_ = 0.06, slow_within_m_ = 0.6, lookahead_m_ = 0.8;
  double pre_slot_m_ = 0.0, min_ahead_m_ = 0.15;
  double stroke_m_ = 0.5, turn_stroke_m_ = 0.08, turn_tol_rad_ = 0.05, max_rel_rad_ = 0.14, max_drift_m_ = 0.05;
  double stuck_s_ = 3.0;                            // give up a stroke stuck this long at full lean
  double tip_rad_ = 0.3;                            // ... or when the robot pitches beyond this
  double angle_gain_ = 0.0, max_angle_rad_ = 0.05;  // push angle per rad of turn wanted
  double angle_damping_s_ = 0.0;                    // ... less this per rad/s of box turn rate
  double max_curvature_per_m_ = 0.4, heading_cmd_ = 0.0;
  double shift_gain_m_per_rad_ = 0.0, shift_damping_m_s_per_rad_ = 0.0, max_offset_m_ = 0.03;
  double centre_rate_per_s_ = 0.0, max_shift_m_ = 0.08, shift_m_ = 0.0;
  // Keep the outer hand this far inside the face's edge by drawing the hands together
  // (0: off): a hand at the edge slides round the corner onto the side face, and the
  // other hand alone then turns the box the wrong way. At most max_narrow_m.
  double edge_margin_m_ = 0.0, max_narrow_m_ = 0.05, narrow_m_ = 0.0;
  ArmLift arm_lift_;
  // The r-adjustment's push-out (Fig. 5E, RHx): the hand on the side the box should turn
  // away from reaches further by reach_gain per metre of contact offset wanted, at most max_reach_m.
  double reach_gain_ = 0.0, max_reach_m_ = 0.04;
  double k_y_ = 1.5, yaw_gain_per_s_ = 1.0, steer_lead_ = 0.3;
  double yaw_cmd_ = 0.0, last_t_ = 0.0, box_x0_ = 0.0, box_y0_ = 0.0, offset0_m_ = 0.0;
  int turn_sign_ = 0;  // +1 turning left, −1 right, 0 a straight stroke
  bool done_ = false;
};

// Backs away from the box in π_s(P): hands drawn back off the face, then a lean back with
// the heading held — the pause between push strokes in which the pilot re-plans.
class BackOff final : public Behaviour {
 public:
  static void Declare(Schema* k, BackOff* b);
  void Start(const Observation& o) override;
  void Act(const Observation& o, double t, Intent* in) override;

 private:
  PushPosture posture_;
  double speed_m_s_ = 0.15, k_v_ = 3.0, ease_s_ = 0.0, retract_s_ = 0.4, retract_ = 0.8;
  double yaw_cmd_ = 0.0, lean0_rad_ = 0.0;
  std::array<std::array<double, kArmJoints>, kArms> arms0_{};
  bool have_arms_ = false;
};

// Lifts the hands (arm raise) while keeping the push lean, to unload the box's stuck corner
// and break stiction; lowers them again after hold_s.
class LiftBox final : public Behaviour {
 public:
  static void Declare(Schema* k, LiftBox* b);
  void Start(const Observation& o) override;
  void Act(const Observation& o, double t, Intent* in) override;

 private:
  PushPosture posture_;
  HeldLean lean_{0.1};
  double lift_m_ = 0.12, ramp_s_ = 0.4, hold_s_ = 1.0;
  double yaw_cmd_ = 0.0, last_t_ = 0.0;
};

// The pilot's probe of a box that will not move (paper Fig. 7, t = 31–32 s): holding the
// push lean, reach one hand further into the face. Against a box held at that hand's side
// the push loads the hand and the contact moment rises (felt with moment feedback on);
// against a box free on that side the box would turn. The pilot reads the felt moment.
class ProbePush final : public Behaviour {
 public:
  static void Declare(Schema* k, ProbePush* b);
  void Start(const Observation& o) override;
  void Act(const Observation& o, double t, Intent* in) override;

 private:
  PushPosture posture_;
  std::string hand_ = "right";
  HeldLean lean_{0.12};
  double reach_m_ = 0.06, ramp_s_ = 1.0;
  double yaw_cmd_ = 0.0, last_t_ = 0.0;
  // The arms start from where the last phase left them (a lifted push's hands included) and
  // move to the probe's posture over ramp_s: dropped at once, the hands slide down the face
  // and the robot, leaning on the box, falls onto it.
  std::array<std::array<double, kArmJoints>, kArms> arms0_{};
  bool have_arms_ = false;
};

// A short sideways nudge (π_s(D)) on the face the line-up put the hands on: square to that
// face, hands centred, the lean found by feel as in a push stroke (PushLean) for a slow box
// speed. Done once the box has moved moved_m, or it has not moved for stuck_s at full lean.
// The stuck-box pilot uses it on the side of a box whose held corner it has felt, to move
// the box off the obstacle before pushing on, and on the side of a box caught at the bay's
// mouth, to move it clear of the wall's end.
class Nudge final : public Behaviour {
 public:
  static void Declare(Schema* k, Nudge* b);
  void Start(const Observation& o) override;
  void Act(const Observation& o, double t, Intent* in) override;
  bool Done() const override { return done_; }

 private:
  PushPosture posture_;
  PushLean lean_;
  std::string face_name_ = "right";
  BoxFace face_ = BoxFace::kRight;
  double speed_m_s_ = 0.05, moved_m_ = 0.06, stuck_s_ = 4.0, k_y_ = 1.5, yaw_gain_per_s_ = 1.0, steer_lead_ = 0.3;
  // With bay_clear_m set, a box caught at the bay's mouth is nudged on past moved_m until the
  // end of the side wall on the pushed side is bay_clear_m clear of it (CaughtAtMouth), at
  // most max_moved_m in all.
  BayView bay_;
  double bay_clear_m_ = -1.0, max_moved_m_ = 5.0;
  // With axis_tol_m set, on past moved_m until the box's centre is within axis_tol_m of the
  // slot's axis (a box that would pass beside the bay).
  double axis_tol_m_ = -1.0;
  double yaw_cmd_ = 0.0, last_t_ = 0.0, box_x0_ = 0.0, box_y0_ = 0.0;
  bool done_ = false;
};

}  // namespace dlmsim::pilot

#endif  // DLMSIM_PILOT_BOX_BEHAVIOURS_H_
