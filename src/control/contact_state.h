// Hand contact sensing for the moment feedback (paper §IV, Eq. 25): a contact bit per hand
// from the tactile readings, and the four-state machine (none, left, right, both) that takes
// a new state only after it has held for 55 ms, so brief touches and flicker while a box
// slides do not toggle λ.
//
// Contact bit: the SUM of the hand's three face readings (N, RobotSensors::touch_n) at or
// above the threshold (default 1.0 N). The sum, not the max, because a corner or edge
// contact splits one force over two or three faces; the sum is the hand's total normal
// load either way. Negative or non-finite readings count as 0 N.
#ifndef DLMSIM_CONTROL_CONTACT_STATE_H_
#define DLMSIM_CONTROL_CONTACT_STATE_H_

#include <array>
#include <cstdint>

#include "core/types.h"

namespace dlmsim::control {

enum class ContactMode : std::uint8_t { kNone = 0, kLeft = 1, kRight = 2, kBoth = 3 };

struct ContactParams {
  double threshold_n = 1.0;  // on the sum of the three face readings
  double dwell_s = 0.055;    // a candidate state must hold this long to be taken
};

// The raw (undwelled) contact bit of one hand.
bool HandTouching(const ContactParams& p, const std::array<double, kTouchAxes>& touch_n);
ContactMode ContactModeOf(bool left, bool right);
bool ModeHasHand(ContactMode m, int side);

class ContactState {
 public:
  explicit ContactState(const ContactParams& p = {}) : p_(p) {}

  void Reset(ContactMode mode = ContactMode::kNone);
  // Once per control step, with the sensors' time stamp (s).
  // A hand whose grip is closed (RobotSensors::grip_closed) is in contact whatever its faces read.
  void Update(const RobotSensors& s) { Update(s.time_s, s.touch_n, s.grip_closed); }
  void Update(double t_s, const std::array<std::array<double, kTouchAxes>, kArms>& touch_n,
              const std::array<bool, kArms>& grip_closed = {});

  ContactMode mode() const { return mode_; }
  ContactMode candidate() const { return candidate_; }  // the raw state, possibly still dwelling
  bool InContact(int side) const { return ModeHasHand(mode_, side); }
  double Lambda(int side) const { return InContact(side) ? 1.0 : 0.0; }  // λ of Eq. 25
  std::array<double, kArms> Lambdas() const { return {Lambda(0), Lambda(1)}; }
  const ContactParams& params() const { return p_; }

 private:
  ContactParams p_;
  ContactMode mode_ = ContactMode::kNone;
  ContactMode candidate_ = ContactMode::kNone;
  double candidate_since_s_ = 0.0;
};

}  // namespace dlmsim::control

#endif  // DLMSIM_CONTROL_CONTACT_STATE_H_
