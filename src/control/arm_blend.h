// The π_A(P) ↔ π_A(D) switch (paper §III-B): the arm torque moves linearly from the old
// controller's to the new one's over 70 ms, parameterized by α(t) ∈ [0, 1].
//
//   τ = (1 − α) τ_from + α τ_to,   α = 0 at the switch, 1 once the new controller owns the arm.
//
// Internally the state is the weight of the D torque, w_D ∈ [0, 1] (w_D = 0: pure P), moving
// toward the target mode at the constant rate 1 / 70 ms. A switch during a blend starts from
// the present w_D, so the torque never jumps: reversing at α = 0.4 restarts with α = 0.6 and
// finishes in 0.4 × 70 ms. One object per arm; it neither allocates nor reads a clock.
#ifndef DLMSIM_CONTROL_ARM_BLEND_H_
#define DLMSIM_CONTROL_ARM_BLEND_H_

#include "control/arm_math.h"
#include "core/types.h"

namespace dlmsim::control {

class ArmBlend {
 public:
  static constexpr double kDefaultDurationS = 0.070;

  explicit ArmBlend(double duration_s = kDefaultDurationS, Mode initial = Mode::kP);

  // Settles in `mode` with no blend in progress (start-up, or after a safe state).
  void Reset(Mode mode);
  // Begins the move to `to_mode` at t_s. A no-op if `to_mode` is already the target. The
  // blend starts from the weight in effect at t_s (not from `from_mode`, which is only the
  // caller's record of what it believes the old mode was: continuity wins).
  void Start(Mode from_mode, Mode to_mode, double t_s);

  // Progress of the latest switch toward target(): 0 at the switch, exactly 1 once done.
  double Alpha(double t_s) const;
  // Weight of the D torque at t_s (0 = pure π_A(P), 1 = pure π_A(D)).
  double DWeight(double t_s) const;
  bool Blending(double t_s) const { return Alpha(t_s) < 1.0; }
  // τ = (1 − w_D) τ_P + w_D τ_D.
  void Blend(const ArmVector& tau_p, const ArmVector& tau_d, double t_s, ArmVector* tau) const;

  Mode target() const { return target_; }
  double duration_s() const { return duration_s_; }

 private:
  double duration_s_;
  Mode target_ = Mode::kP;
  double start_time_s_ = 0.0;
  double start_weight_ = 0.0;  // w_D at start_time_s_
};

}  // namespace dlmsim::control

#endif  // DLMSIM_CONTROL_ARM_BLEND_H_
