#include "control/contact_state.h"

#include <cmath>

namespace dlmsim::control {
namespace {

constexpr double kTimeTolS = 1e-9;  // 55 steps of 1 ms are 55 ms even with a summed clock

}  // namespace

bool HandTouching(const ContactParams& p, const std::array<double, kTouchAxes>& touch_n) {
  double sum = 0.0;
  for (const double f : touch_n) {
    if (std::isfinite(f) && f > 0.0) sum += f;
  }
  return sum >= p.threshold_n;
}

ContactMode ContactModeOf(bool left, bool right) {
  if (left && right) return ContactMode::kBoth;
  if (left) return ContactMode::kLeft;
  if (right) return ContactMode::kRight;
  return ContactMode::kNone;
}

bool ModeHasHand(ContactMode m, int side) {
  return m == ContactMode::kBoth || (side == 0 && m == ContactMode::kLeft) || (side == 1 && m == ContactMode::kRight);
}

void ContactState::Reset(ContactMode mode) {
  mode_ = candidate_ = mode;
  candidate_since_s_ = 0.0;
}

void ContactState::Update(double t_s, const std::array<std::array<double, kTouchAxes>, kArms>& touch_n,
                          const std::array<bool, kArms>& grip_closed) {
  const ContactMode raw =
      ContactModeOf(grip_closed[0] || HandTouching(p_, touch_n[0]), grip_closed[1] || HandTouching(p_, touch_n[1]));
  if (raw != candidate_) {  // a new candidate (or a flicker back): the dwell starts over
    candidate_ = raw;
    candidate_since_s_ = t_s;
  }
  if (candidate_ != mode_ && t_s - candidate_since_s_ >= p_.dwell_s - kTimeTolS) mode_ = candidate_;
}

}  // namespace dlmsim::control
