// Box behaviours of the slotting pilot (paper §V-A, Fig. 5): approach the box off-centre,
// push it home in π_s(D) steering by the robot's heading and by shifting the hand contact
// points (the r-adjustment, Fig. 5D/E), and lift with the arms to break stiction (Fig. 7).
// Closed loop on the box and slot the pilot sees; registered in behaviours.cc.
#ifndef DLMSIM_PILOT_BOX_BEHAVIOURS_H_
#define DLMSIM_PILOT_BOX_BEHAVIOURS_H_

#include "core/schema.h"
#include "pilot/arm_pose.h"
#include "pilot/scripted.h"

namespace dlmsim::pilot {

// The arm posture for pushing: both hands forward and down (operator's metres), shifted
// sideways together by shift_m (left positive) and raised by lift_m.
struct PushPosture {
  double forward_m = 0.30;
  double down_m = 0.45;
  double spread_m = -0.06;  // both hands outward (negative: in toward the midline)
  void Declare(Schema* k);
  void Apply(double shift_m, double lift_m, double weight, Intent* in) const;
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
  double lean_ff_rad_ = 0.04, k_lean_ = 0.1, ki_lean_ = 0.1, ramp_rad_s_ = 0.03, max_lean_rad_ = 0.16,
         adapt_per_s_ = 1.0;
  double steer_gain_ = 0.0, max_steer_rad_ = 0.3, k_y_ = 1.5, yaw_gain_per_s_ = 1.5, steer_lead_ = 0.5;
  double shift_gain_m_per_rad_ = 0.15, shift_damping_m_s_per_rad_ = 0.3, max_shift_m_ = 0.04, lift_m_ = 0.0;
  double yaw_cmd_ = 0.0, integral_rad_ = 0.0, bias_rad_ = 0.0, last_t_ = 0.0;
  double shift_m_ = 0.0, hand_half_span_m_ = 0.1, yaw_bias_rad_ = 0.0;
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
  double lift_m_ = 0.12, ramp_s_ = 0.4, hold_s_ = 1.0, lean_rad_ = 0.1, adapt_per_s_ = 1.0;
  double yaw_cmd_ = 0.0, bias_rad_ = 0.0, last_t_ = 0.0;
};

}  // namespace dlmsim::pilot

#endif  // DLMSIM_PILOT_BOX_BEHAVIOURS_H_
