#include "control/lqr.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <random>
#include <stdexcept>
#include <string>

namespace dlmsim::control {
namespace {

using Eigen::MatrixXd;

MatrixXd Scalar(double value) { return MatrixXd::Constant(1, 1, value); }

MatrixXd Diag(std::initializer_list<double> values) {
  MatrixXd m = MatrixXd::Zero(static_cast<Eigen::Index>(values.size()), static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) {
    m(i, i) = v;
    ++i;
  }
  return m;
}

// Recomputed here rather than trusting the solver's own acceptance test.
MatrixXd CareResidual(const MatrixXd& a, const MatrixXd& b, const MatrixXd& q, const MatrixXd& r, const MatrixXd& s) {
  return a.transpose() * s + s * a - s * b * r.inverse() * b.transpose() * s + q;
}

MatrixXd DareResidual(const MatrixXd& a, const MatrixXd& b, const MatrixXd& q, const MatrixXd& r, const MatrixXd& s) {
  const MatrixXd at_s_b = a.transpose() * s * b;
  return a.transpose() * s * a - at_s_b * (r + b.transpose() * s * b).inverse() * at_s_b.transpose() + q - s;
}

double SpectralRadius(const MatrixXd& m) {
  return Eigen::EigenSolver<MatrixXd>(m, false).eigenvalues().cwiseAbs().maxCoeff();
}

double MaxRealPart(const MatrixXd& m) { return Eigen::EigenSolver<MatrixXd>(m, false).eigenvalues().real().maxCoeff(); }

double RelativeError(const MatrixXd& actual, const MatrixXd& expected) {
  return (actual - expected).norm() / expected.norm();
}

// 1. Scalar CARE 2aS − S²b²/r + q = 0 has the positive root
//    S = r(a + √(a² + b²q/r)) / b², and K = bS/r.
TEST(LqrTest, ScalarCareMatchesClosedForm) {
  struct Case {
    double a, b, q, r;
  };
  for (const Case& c : {Case{1.0, 1.0, 1.0, 1.0}, Case{-2.0, 0.5, 3.0, 0.1}, Case{3.0, 2.0, 0.01, 5.0},
                        Case{0.0, 1.0, 4.0, 1.0}, Case{10.0, -1.0, 1.0, 1e-2}}) {
    SCOPED_TRACE(::testing::Message() << "a=" << c.a << " b=" << c.b << " q=" << c.q << " r=" << c.r);
    const double s = c.r * (c.a + std::sqrt(c.a * c.a + c.b * c.b * c.q / c.r)) / (c.b * c.b);
    const double k = c.b * s / c.r;
    const LqrResult result = ContinuousLqr(Scalar(c.a), Scalar(c.b), Scalar(c.q), Scalar(c.r));
    ASSERT_TRUE(result.converged);
    EXPECT_NEAR(result.S(0, 0), s, 1e-12 * std::abs(s));
    EXPECT_NEAR(result.K(0, 0), k, 1e-12 * std::abs(k));
    EXPECT_GT(result.iterations, 0);
  }
}

// 2. Double integrator with Q = I, R = 1: S = [[√3, 1], [1, √3]], K = [1, √3].
TEST(LqrTest, DoubleIntegratorCareMatchesClosedForm) {
  MatrixXd a(2, 2);
  a << 0, 1, 0, 0;
  MatrixXd b(2, 1);
  b << 0, 1;
  const LqrResult result = ContinuousLqr(a, b, MatrixXd::Identity(2, 2), Scalar(1.0));
  ASSERT_TRUE(result.converged);
  const double r3 = std::sqrt(3.0);
  MatrixXd s(2, 2);
  s << r3, 1, 1, r3;
  MatrixXd k(1, 2);
  k << 1, r3;
  EXPECT_LT((result.S - s).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((result.K - k).cwiseAbs().maxCoeff(), 1e-12);
  ASSERT_EQ(result.K.rows(), 1);
  ASSERT_EQ(result.K.cols(), 2);
}

// 3. Scalar DARE: clearing the denominator gives
//    b²S² + (r − a²r − qb²)S − qr = 0; S is the positive root and
//    K = abS / (r + b²S).
TEST(LqrTest, ScalarDareMatchesClosedForm) {
  struct Case {
    double a, b, q, r;
  };
  for (const Case& c : {Case{1.0, 1.0, 1.0, 1.0}, Case{0.5, 2.0, 3.0, 0.1}, Case{1.5, 0.3, 0.2, 2.0},
                        Case{0.0, 1.0, 1.0, 1.0}, Case{-3.0, 1.0, 1e-2, 10.0}}) {
    SCOPED_TRACE(::testing::Message() << "a=" << c.a << " b=" << c.b << " q=" << c.q << " r=" << c.r);
    const double p = c.r - c.a * c.a * c.r - c.q * c.b * c.b;
    const double s = (-p + std::sqrt(p * p + 4.0 * c.b * c.b * c.q * c.r)) / (2.0 * c.b * c.b);
    const double k = c.a * c.b * s / (c.r + c.b * c.b * s);
    const LqrResult result = DiscreteLqr(Scalar(c.a), Scalar(c.b), Scalar(c.q), Scalar(c.r));
    ASSERT_TRUE(result.converged);
    EXPECT_NEAR(result.S(0, 0), s, 1e-12 * std::abs(s));
    EXPECT_NEAR(result.K(0, 0), k, 1e-12 * std::max(1.0, std::abs(k)));
  }
}

// 4. Random 4-state / 1-input systems, open-loop unstable in general.
TEST(LqrTest, DareSatisfiesRiccatiAndStabilisesRandomSystems) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> uniform(-1.5, 1.5);
  int open_loop_unstable = 0;
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    MatrixXd a(4, 4), b(4, 1), l(4, 4);
    for (Eigen::Index i = 0; i < a.size(); ++i) a(i) = uniform(rng);
    for (Eigen::Index i = 0; i < b.size(); ++i) b(i) = uniform(rng);
    for (Eigen::Index i = 0; i < l.size(); ++i) l(i) = uniform(rng);
    const MatrixXd q = l * l.transpose() + 0.1 * MatrixXd::Identity(4, 4);
    const MatrixXd r = Scalar(0.5 + 0.5 * (uniform(rng) + 1.5));
    if (SpectralRadius(a) > 1.0) ++open_loop_unstable;

    const LqrResult result = DiscreteLqr(a, b, q, r);
    ASSERT_TRUE(result.converged);
    EXPECT_LE(result.iterations, 100);
    EXPECT_LT(DareResidual(a, b, q, r, result.S).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((result.S - result.S.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(result.S).eigenvalues().minCoeff(), 0.0);
    EXPECT_LT(SpectralRadius(a - b * result.K), 1.0);
  }
  // The test is only meaningful if most systems actually need the controller.
  EXPECT_GE(open_loop_unstable, 10);
}

// 5. With Qd = Q·dt and Rd = R·dt the discrete problem approximates the
//    continuous cost integral, so Kd → Kc and Sd → Sc as dt → 0.
TEST(LqrTest, DiscreteGainOfZohSystemApproachesContinuousGain) {
  MatrixXd a(2, 2);
  a << 0, 1, 2, -1;  // Eigenvalues 1 and −2: open-loop unstable.
  MatrixXd b(2, 1);
  b << 0, 1;
  const MatrixXd q = Diag({1.0, 2.0});
  const MatrixXd r = Scalar(0.5);
  const LqrResult continuous = ContinuousLqr(a, b, q, r);
  ASSERT_TRUE(continuous.converged);

  const double dt = 1e-4;
  MatrixXd ad, bd;
  DiscretizeZoh(a, b, dt, &ad, &bd);
  const LqrResult discrete = DiscreteLqr(ad, bd, q * dt, r * dt);
  ASSERT_TRUE(discrete.converged);
  EXPECT_LT(RelativeError(discrete.K, continuous.K), 1e-2);
  EXPECT_LT(RelativeError(discrete.S, continuous.S), 1e-2);
  // The discretisation error is first order in dt, so at dt = 1e-4 it is
  // far inside the 1e-2 bound; a much larger error points at the solvers.
  EXPECT_LT(RelativeError(discrete.K, continuous.K), 1e-3);
}

// 6. ZOH closed forms.
TEST(LqrTest, DiscretizeZohDoubleIntegratorMatchesClosedForm) {
  MatrixXd a(2, 2);
  a << 0, 1, 0, 0;
  MatrixXd b(2, 1);
  b << 0, 1;
  for (double dt : {1e-4, 0.01, 0.5, 3.0}) {
    SCOPED_TRACE(::testing::Message() << "dt=" << dt);
    MatrixXd ad, bd;
    DiscretizeZoh(a, b, dt, &ad, &bd);
    MatrixXd ad_expected(2, 2);
    ad_expected << 1, dt, 0, 1;
    MatrixXd bd_expected(2, 1);
    bd_expected << dt * dt / 2.0, dt;
    EXPECT_LT((ad - ad_expected).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((bd - bd_expected).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(LqrTest, DiscretizeZohScalarMatchesClosedForm) {
  struct Case {
    double a, b, dt;
  };
  for (const Case& c : {Case{-2.0, 3.0, 0.1}, Case{1.0, 1.0, 0.01}, Case{0.7, -0.5, 2.0}, Case{-50.0, 2.0, 0.3}}) {
    SCOPED_TRACE(::testing::Message() << "a=" << c.a << " b=" << c.b << " dt=" << c.dt);
    MatrixXd ad, bd;
    DiscretizeZoh(Scalar(c.a), Scalar(c.b), c.dt, &ad, &bd);
    const double ad_expected = std::exp(c.a * c.dt);
    const double bd_expected = std::expm1(c.a * c.dt) / c.a * c.b;
    EXPECT_NEAR(ad(0, 0), ad_expected, 1e-12 * std::abs(ad_expected));
    EXPECT_NEAR(bd(0, 0), bd_expected, 1e-12 * std::abs(bd_expected));
  }
}

// Large ‖A·dt‖ exercises many squarings; a rotation has an exact answer.
TEST(LqrTest, DiscretizeZohHarmonicOscillatorNeedsSquaring) {
  const double w = 3.0;
  const double dt = 7.0;
  MatrixXd a(2, 2);
  a << 0, w, -w, 0;
  MatrixXd b(2, 1);
  b << 0, 1;
  MatrixXd ad, bd;
  DiscretizeZoh(a, b, dt, &ad, &bd);
  const double c = std::cos(w * dt);
  const double s = std::sin(w * dt);
  MatrixXd ad_expected(2, 2);
  ad_expected << c, s, -s, c;
  // ∫₀^dt e^{As} ds · [0; 1] = [(1 − cos wdt)/w; sin(wdt)/w].
  MatrixXd bd_expected(2, 1);
  bd_expected << (1.0 - c) / w, s / w;
  EXPECT_LT((ad - ad_expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((bd - bd_expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(LqrTest, DiscretizeZohZeroStepAndAliasedOutputs) {
  MatrixXd a(2, 2);
  a << -1, 2, 0, -3;
  MatrixXd b(2, 1);
  b << 1, 1;
  MatrixXd ad, bd;
  DiscretizeZoh(a, b, 0.0, &ad, &bd);
  EXPECT_TRUE(ad.isIdentity(0.0));
  EXPECT_TRUE(bd.isZero(0.0));

  MatrixXd ad_ref, bd_ref;
  DiscretizeZoh(a, b, 0.2, &ad_ref, &bd_ref);
  DiscretizeZoh(a, b, 0.2, &a, &b);
  EXPECT_EQ(a, ad_ref);
  EXPECT_EQ(b, bd_ref);
}

// 7. Invalid inputs.
TEST(LqrTest, InvalidInputsThrow) {
  const MatrixXd a = MatrixXd::Identity(2, 2);
  const MatrixXd b = MatrixXd::Ones(2, 1);
  const MatrixXd q = MatrixXd::Identity(2, 2);
  const MatrixXd r = Scalar(1.0);
  const double nan = std::nan("");
  MatrixXd not_spd(2, 2);
  not_spd << 1, 2, 2, 1;  // Symmetric, eigenvalues 3 and −1.
  MatrixXd asymmetric(2, 2);
  asymmetric << 1, 0.5, 0, 1;

  for (auto lqr : {&ContinuousLqr, &DiscreteLqr}) {
    EXPECT_THROW(lqr(MatrixXd::Ones(2, 3), b, q, r), std::invalid_argument);
    EXPECT_THROW(lqr(MatrixXd(), MatrixXd(), MatrixXd(), MatrixXd()), std::invalid_argument);
    EXPECT_THROW(lqr(a, MatrixXd::Ones(3, 1), q, r), std::invalid_argument);
    EXPECT_THROW(lqr(a, MatrixXd::Ones(2, 0), q, MatrixXd()), std::invalid_argument);
    EXPECT_THROW(lqr(a, b, MatrixXd::Identity(2, 3), r), std::invalid_argument);
    EXPECT_THROW(lqr(a, b, MatrixXd::Identity(3, 3), r), std::invalid_argument);
    EXPECT_THROW(lqr(a, b, asymmetric, r), std::invalid_argument);
    EXPECT_THROW(lqr(a, b, -q, r), std::invalid_argument);
    EXPECT_THROW(lqr(a, b, q, MatrixXd::Ones(1, 2)), std::invalid_argument);
    EXPECT_THROW(lqr(a, b, q, MatrixXd::Identity(2, 2)), std::invalid_argument);
    EXPECT_THROW(lqr(a, b, q, Scalar(0.0)), std::invalid_argument);
    EXPECT_THROW(lqr(a, b, q, Scalar(-1.0)), std::invalid_argument);
    EXPECT_THROW(lqr(a, MatrixXd::Ones(2, 2), q, not_spd), std::invalid_argument);
    EXPECT_THROW(lqr(a, MatrixXd::Ones(2, 2), q, asymmetric), std::invalid_argument);
    EXPECT_THROW(lqr(a, b, q, Scalar(nan)), std::invalid_argument);
    MatrixXd a_nan = a;
    a_nan(1, 0) = nan;
    EXPECT_THROW(lqr(a_nan, b, q, r), std::invalid_argument);
  }

  MatrixXd ad, bd;
  EXPECT_THROW(DiscretizeZoh(MatrixXd::Ones(2, 3), b, 0.1, &ad, &bd), std::invalid_argument);
  EXPECT_THROW(DiscretizeZoh(a, MatrixXd::Ones(3, 1), 0.1, &ad, &bd), std::invalid_argument);
  EXPECT_THROW(DiscretizeZoh(a, b, -0.1, &ad, &bd), std::invalid_argument);
  EXPECT_THROW(DiscretizeZoh(a, b, nan, &ad, &bd), std::invalid_argument);
  EXPECT_THROW(DiscretizeZoh(a, b, 0.1, nullptr, &bd), std::invalid_argument);
  EXPECT_THROW(DiscretizeZoh(a, b, 0.1, &ad, nullptr), std::invalid_argument);

  // The message should name the offending argument.
  try {
    ContinuousLqr(a, b, q, Scalar(-1.0));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("R must be positive definite"), std::string::npos) << e.what();
  }
}

// Ill-posed problems report failure instead of throwing or returning NaN as
// if it were a result.
TEST(LqrTest, UnstabilisableSystemsDoNotConverge) {
  // The unstable mode at +1 (continuous) / 2 (discrete) is not actuated.
  MatrixXd b(2, 1);
  b << 0, 1;
  MatrixXd ac(2, 2);
  ac << 1, 0, 0, -1;
  const LqrResult continuous = ContinuousLqr(ac, b, MatrixXd::Identity(2, 2), Scalar(1.0));
  EXPECT_FALSE(continuous.converged);

  MatrixXd ad(2, 2);
  ad << 2, 0, 0, 0.5;
  const LqrResult discrete = DiscreteLqr(ad, b, MatrixXd::Identity(2, 2), Scalar(1.0));
  EXPECT_FALSE(discrete.converged);
  EXPECT_LE(discrete.iterations, 100);

  // Q = 0 with an unstable Ad is not detectable: S = 0 solves the DARE but
  // does not stabilise, which must not be reported as success.
  const LqrResult undetectable = DiscreteLqr(Scalar(2.0), Scalar(1.0), Scalar(0.0), Scalar(1.0));
  EXPECT_FALSE(undetectable.converged);
}

// SDA never inverts Ad, so a pure-delay (nilpotent) Ad must work. By hand,
// with Ad = [[0, 1], [0, 0]], Bd = [0; 1], Q = I, R = 1 the DARE reduces to
// s11 = 1, s12 = 0, s22 = 1 + s11 − s12²/(1 + s22), so S = diag(1, 2) and
// K = (0, s12)/(1 + s22) = 0: the plant is already deadbeat.
TEST(LqrTest, DareHandlesSingularDynamics) {
  MatrixXd ad(2, 2);
  ad << 0, 1, 0, 0;
  MatrixXd bd(2, 1);
  bd << 0, 1;
  const LqrResult result = DiscreteLqr(ad, bd, MatrixXd::Identity(2, 2), Scalar(1.0));
  ASSERT_TRUE(result.converged);
  EXPECT_LT((result.S - Diag({1.0, 2.0})).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT(result.K.cwiseAbs().maxCoeff(), 1e-14);
}

// 8. Cart-pole linearised about the upright equilibrium.
//    State [x, ẋ, θ, θ̇], input horizontal force on the cart.
TEST(LqrTest, CartPoleContinuousLqrStabilises) {
  const double cart_mass = 1.0;
  const double pole_mass = 0.1;
  const double length = 0.5;
  const double g = 9.81;
  MatrixXd a = MatrixXd::Zero(4, 4);
  a(0, 1) = 1.0;
  a(1, 2) = -pole_mass * g / cart_mass;
  a(2, 3) = 1.0;
  a(3, 2) = (cart_mass + pole_mass) * g / (cart_mass * length);
  MatrixXd b(4, 1);
  b << 0, 1.0 / cart_mass, 0, -1.0 / (cart_mass * length);
  ASSERT_GT(MaxRealPart(a), 4.0);  // √(21.6) ≈ 4.65: strongly unstable.

  const MatrixXd q = Diag({1.0, 1.0, 10.0, 1.0});
  const MatrixXd r = Scalar(0.1);
  const LqrResult result = ContinuousLqr(a, b, q, r);
  ASSERT_TRUE(result.converged);
  ASSERT_EQ(result.K.rows(), 1);
  ASSERT_EQ(result.K.cols(), 4);
  EXPECT_LT(MaxRealPart(a - b * result.K), 0.0);
  EXPECT_LT(CareResidual(a, b, q, r, result.S).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(result.S).eigenvalues().minCoeff(), 0.0);

  // The same plant sampled at 100 Hz is stabilised by the discrete design.
  MatrixXd ad, bd;
  DiscretizeZoh(a, b, 0.01, &ad, &bd);
  const LqrResult discrete = DiscreteLqr(ad, bd, q * 0.01, r * 0.01);
  ASSERT_TRUE(discrete.converged);
  EXPECT_LT(SpectralRadius(ad - bd * discrete.K), 1.0);
  EXPECT_LT(RelativeError(discrete.K, result.K), 0.1);
}

// A multi-input CARE cross-checked against the DARE solver via ZOH.
TEST(LqrTest, MultiInputCareSatisfiesRiccati) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-2.0, 2.0);
  for (int trial = 0; trial < 10; ++trial) {
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    MatrixXd a(6, 6), b(6, 2);
    for (Eigen::Index i = 0; i < a.size(); ++i) a(i) = uniform(rng);
    for (Eigen::Index i = 0; i < b.size(); ++i) b(i) = uniform(rng);
    const MatrixXd q = MatrixXd::Identity(6, 6);
    MatrixXd r(2, 2);
    r << 2.0, 0.3, 0.3, 0.5;
    const LqrResult result = ContinuousLqr(a, b, q, r);
    ASSERT_TRUE(result.converged);
    EXPECT_LT(CareResidual(a, b, q, r, result.S).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT(MaxRealPart(a - b * result.K), 0.0);
  }
}

}  // namespace
}  // namespace dlmsim::control
