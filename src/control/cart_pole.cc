#include "control/cart_pole.h"

#include "control/lqr.h"

namespace dlmsim::control {

CartPoleLinearization LinearizeCartPole(const BodyParameters& b, double g) {
  // Lagrangian of wheels (mass m_w, spin inertia I_w, radius r) and body (mass M, CoM l
  // above the axle, pitch inertia J about the axle); the motor torque τ = F r acts between
  // wheel and body: generalised forces Q_x = F, Q_θ = −r F. Linearised at θ = 0:
  //   [a b; b J] [ẍ; θ̈] = [F; M g l θ − r F],  a = M + m_w + I_w / r², b = M l.
  const double r = b.wheel_radius_m;
  const double m_body = b.body_mass_kg;
  const double l = b.body_com_height_m;
  const double a = m_body + b.wheel_mass_kg + b.wheel_spin_inertia / (r * r);
  const double c = m_body * l;
  const double j = b.body_pitch_inertia_axle;
  const double det = a * j - c * c;
  CartPoleLinearization lin;
  lin.A.setZero();
  lin.A(0, 2) = 1.0;
  lin.A(1, 3) = 1.0;
  lin.A(2, 1) = -c * m_body * g * l / det;
  lin.A(3, 1) = a * m_body * g * l / det;
  lin.B.setZero();
  lin.B(2) = (j + c * r) / det;
  lin.B(3) = -(a * r + c) / det;
  return lin;
}

LqrWeights DefaultVelocityWeights() {
  LqrWeights w;
  w.q_diag << 1.5e4, 3.0e4, 5.0e2, 1.0;
  w.r = 1.0;
  return w;
}

SagittalGains DesignVelocityGains(const BodyParameters& body, const LqrWeights& w, double dt_s) {
  SagittalGains g;
  g.model = LinearizeCartPole(body);
  g.Q = w.q_diag.asDiagonal();
  g.R = w.r;
  g.dt_s = dt_s;
  g.discrete = true;
  Eigen::MatrixXd ad, bd;
  DiscretizeZoh(g.model.A, g.model.B, dt_s, &ad, &bd);
  const LqrResult res = DiscreteLqr(ad, bd, g.Q, Eigen::MatrixXd::Constant(1, 1, g.R));
  g.K = res.K.row(0);
  g.converged = res.converged;
  return g;
}

}  // namespace dlmsim::control
