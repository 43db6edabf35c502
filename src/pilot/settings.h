// Human-like pilot settings (docs/design.md, "Operator and pilots"): reaction delay, motor noise, sway, gains and
// trigger latency, all seeded so the same seed gives the same run.
#ifndef DLMSIM_PILOT_SETTINGS_H_
#define DLMSIM_PILOT_SETTINGS_H_

#include <cstdint>
#include <random>

#include "core/schema.h"
#include "pilot/pilot.h"

namespace dlmsim::pilot {

// The operator's variability (docs/pilot_variability.md): quiet-stance postural sway and
// motor noise, seeded, so each seed is a different run. On by default at human levels, as a
// person on the HMI is never still; the built-in `neutral` pilot ("no operator") and a
// scenario or pilot file that sets them to 0 are noiseless.
struct PilotSettings {
  double reaction_delay_s = 0.15;  // what the pilot sees is this old
  double motor_noise_rad = 0.002;  // std of the lean/yaw target noise (low-passed at 2 Hz)
  double sway_rad = 0.01;          // peak of the natural postural sway added to the lean
  double sway_hz = 0.25;           // its centre frequency
  double trigger_latency_s = 0.1;  // from deciding on a mode to the trigger changing
  double gain = 1.0;               // scales the behaviours' feedback gains (how assertive)
  BalanceParams balance;
  std::uint64_t seed = 0;  // 0: use the scenario's seed
};

// Declares the settings keys under `prefix` ("settings" in a pilot file).
void DeclareSettings(Schema* schema, const std::string& prefix, PilotSettings* s);

// Settings with every field unset (NaN, seed 0): a scenario's `operator.*` overrides.
PilotSettings UnsetSettings();
// `base` with every field that is set in `overrides` replaced.
PilotSettings MergeSettings(const PilotSettings& base, const PilotSettings& overrides);

// Seeded sway and motor noise for one run.
class HumanVariability {
 public:
  HumanVariability(const PilotSettings& s, std::uint64_t seed);
  // Lean and yaw perturbations at time t (call once per 1 ms step, in order).
  void Sample(double t_s, double dt_s, double* lean_rad, double* yaw_rad);

 private:
  PilotSettings s_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double f1_hz_ = 0.25, f2_hz_ = 0.6, p1_ = 0.0, p2_ = 0.0;
  double noise_lean_ = 0.0, noise_yaw_ = 0.0;
};

}  // namespace dlmsim::pilot

#endif  // DLMSIM_PILOT_SETTINGS_H_
