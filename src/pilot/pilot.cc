#include "pilot/pilot.h"

#include <cmath>

namespace dlmsim::pilot {

void NeutralPilot::Act(const Observation& /*obs*/, Intent* intent) { *intent = Intent{}; }

OperatorEfforts Balance(const BalanceParams& p, double mass_kg, double com_height_m, double pitch_inertia,
                        double yaw_inertia, const HmiSample& self, const Intent& intent) {
  constexpr double kG = 9.81;
  OperatorEfforts e;
  // Pendulum on the ankle: I θ̈ = m g h sin θ + τ_ankle (+ the haptic moment). Cancel the
  // gravity term and add a second-order posture loop about the lean target.
  const double wn = p.pitch_omega_n;
  e.ankle_torque_nm =
      -mass_kg * kG * com_height_m * std::sin(self.theta_h_rad) -
      pitch_inertia * (wn * wn * (self.theta_h_rad - intent.lean_rad) + 2.0 * p.pitch_zeta * wn * self.dtheta_h_rad_s);
  const double wy = p.yaw_omega_n;
  e.yaw_moment_nm =
      -yaw_inertia * (wy * wy * (self.phi_h_rad - intent.yaw_rad) + 2.0 * p.yaw_zeta * wy * self.dphi_h_rad_s);
  return e;
}

}  // namespace dlmsim::pilot
