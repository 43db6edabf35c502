#include "control/arm_blend.h"

#include <algorithm>
#include <cmath>

namespace dlmsim::control {
namespace {

// Times within this of the blend's end count as the end, so 70 steps of 1 ms land on α = 1
// exactly even when the clock is a running sum of dt.
constexpr double kTimeTolS = 1e-9;

double TargetWeight(Mode m) { return m == Mode::kD ? 1.0 : 0.0; }

}  // namespace

ArmBlend::ArmBlend(double duration_s, Mode initial) : duration_s_(std::max(duration_s, 0.0)) { Reset(initial); }

void ArmBlend::Reset(Mode mode) {
  target_ = mode;
  start_weight_ = TargetWeight(mode);
  start_time_s_ = 0.0;
}

void ArmBlend::Start(Mode /*from_mode*/, Mode to_mode, double t_s) {
  if (to_mode == target_) return;
  start_weight_ = DWeight(t_s);
  start_time_s_ = t_s;
  target_ = to_mode;
}

double ArmBlend::DWeight(double t_s) const {
  const double goal = TargetWeight(target_);
  const double remaining_s = std::abs(goal - start_weight_) * duration_s_;
  const double elapsed_s = t_s - start_time_s_;
  if (!(elapsed_s < remaining_s - kTimeTolS)) return goal;  // done (also catches NaN times)
  if (elapsed_s <= 0.0) return start_weight_;
  const double step = elapsed_s / duration_s_;
  return goal > start_weight_ ? start_weight_ + step : start_weight_ - step;
}

double ArmBlend::Alpha(double t_s) const { return 1.0 - std::abs(TargetWeight(target_) - DWeight(t_s)); }

void ArmBlend::Blend(const ArmVector& tau_p, const ArmVector& tau_d, double t_s, ArmVector* tau) const {
  const double w = DWeight(t_s);
  for (int k = 0; k < kArmJoints; ++k) (*tau)[k] = (1.0 - w) * tau_p[k] + w * tau_d[k];
}

}  // namespace dlmsim::control
