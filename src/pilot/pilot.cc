#include "pilot/pilot.h"

#include <algorithm>
#include <cmath>

namespace dlmsim::pilot {

OperatorEfforts BalanceStrategy::Step(const HmiSample& self, const Intent& intent, double dt_s) {
  constexpr double kG = 9.81;
  OperatorEfforts e;
  // Cancel the gravity term and add a second-order posture loop about the lean target, with
  // slow integral action (bounded) so a steady haptic push is eventually resisted.
  const double wn = p_.pitch_omega_n;
  const double err = self.theta_h_rad - intent.lean_rad;
  lean_integral_rad_s_ = std::clamp(lean_integral_rad_s_ + err * dt_s, -0.5, 0.5);
  e.ankle_torque_nm = -mass_kg_ * kG * com_height_m_ * std::sin(self.theta_h_rad) -
                      pitch_inertia_ * (wn * wn * (err + p_.pitch_integral_per_s * lean_integral_rad_s_) +
                                        2.0 * p_.pitch_zeta * wn * self.dtheta_h_rad_s);
  const double wy = p_.yaw_omega_n;
  e.yaw_moment_nm =
      -yaw_inertia_ * (wy * wy * (self.phi_h_rad - intent.yaw_rad) + 2.0 * p_.yaw_zeta * wy * self.dphi_h_rad_s);
  return e;
}

}  // namespace dlmsim::pilot
