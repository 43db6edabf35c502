#include "control/feedback.h"

#include <algorithm>
#include <cmath>

namespace dlmsim::control {

double Saturate(double v, double limit) {
  if (!std::isfinite(v)) return 0.0;  // never pass a NaN to the operator
  return std::clamp(v, -limit, limit);
}

double SagittalFeedbackForce(const FeedbackParams& p, double xi_r, double xi_h, double f_ext_x_n) {
  // Eq. 4
  double f = p.force_gain * p.gamma_h_n * (xi_r - xi_h);
  if (p.contact_term) f += p.gamma_h_n / p.gamma_r_n * f_ext_x_n;
  return Saturate(f, p.force_limit_n);
}

}  // namespace dlmsim::control
