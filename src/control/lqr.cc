#include "control/lqr.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace dlmsim::control {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;

// Relative tolerance for the symmetry / definiteness checks on Q and R; loose
// enough to accept matrices assembled with ordinary floating-point arithmetic.
constexpr double kInputTol = 1e-10;

// Both iterations converge quadratically, so 100 steps is far beyond what any
// well-posed problem needs; hitting the cap means the problem is ill-posed.
constexpr int kMaxSignIterations = 100;
constexpr double kSignTol = 1e-12;
constexpr int kMaxSdaIterations = 100;
constexpr double kSdaTol = 1e-12;

// Below this relative change, a change that stops shrinking means rounding
// noise has been reached; more iterations would not improve the answer.
constexpr double kStagnationTol = 1e-8;

// Sign-function scaling only pays off far from convergence; close to it,
// |det Z| ≈ 1 and scaling merely perturbs the quadratic phase.
constexpr double kStopScalingTol = 1e-2;

// Final acceptance test on the Riccati residual, relative to the size of its
// terms. Catches least-squares "solutions" of problems with no stabilising S.
constexpr double kResidualTol = 1e-8;

// With ||X||₁ <= 0.5 the [6/6] Padé approximant of e^X has a relative
// truncation error of about 2e-17, i.e. below double-precision round-off.
constexpr double kPadeNormBound = 0.5;

[[noreturn]] void Fail(const char* function, const std::string& what) {
  throw std::invalid_argument(std::string(function) + ": " + what);
}

std::string Shape(const MatrixXd& m) { return std::to_string(m.rows()) + "x" + std::to_string(m.cols()); }

double OneNorm(const MatrixXd& m) { return m.size() == 0 ? 0.0 : m.cwiseAbs().colwise().sum().maxCoeff(); }

double MaxAbs(const MatrixXd& m) { return m.size() == 0 ? 0.0 : m.cwiseAbs().maxCoeff(); }

bool IsSymmetric(const MatrixXd& m) { return MaxAbs(m - m.transpose()) <= kInputTol * std::max(1.0, MaxAbs(m)); }

// Returned by value so callers never write a matrix while reading its
// transpose (Eigen does not guard against that aliasing).
MatrixXd Symmetrize(const MatrixXd& m) { return 0.5 * (m + m.transpose()); }

void ValidateSystem(const char* function, const MatrixXd& a, const MatrixXd& b) {
  if (a.rows() == 0 || a.rows() != a.cols()) {
    Fail(function, "A must be square and non-empty, got " + Shape(a));
  }
  if (b.rows() != a.rows()) {
    Fail(function, "B must have " + std::to_string(a.rows()) + " rows to match A, got " + Shape(b));
  }
  if (!a.allFinite()) Fail(function, "A contains non-finite entries");
  if (!b.allFinite()) Fail(function, "B contains non-finite entries");
}

void ValidateLqrInputs(const char* function, const MatrixXd& a, const MatrixXd& b, const MatrixXd& q,
                       const MatrixXd& r) {
  ValidateSystem(function, a, b);
  const Index n = a.rows();
  const Index m = b.cols();
  if (m == 0) Fail(function, "B must have at least one column");
  if (q.rows() != q.cols()) {
    Fail(function, "Q must be square, got " + Shape(q));
  }
  if (q.rows() != n) {
    Fail(function, "Q must be " + std::to_string(n) + "x" + std::to_string(n) + " to match A, got " + Shape(q));
  }
  if (r.rows() != r.cols()) {
    Fail(function, "R must be square, got " + Shape(r));
  }
  if (r.rows() != m) {
    Fail(function,
         "R must be " + std::to_string(m) + "x" + std::to_string(m) + " to match the columns of B, got " + Shape(r));
  }
  if (!q.allFinite()) Fail(function, "Q contains non-finite entries");
  if (!r.allFinite()) Fail(function, "R contains non-finite entries");
  if (!IsSymmetric(q)) Fail(function, "Q must be symmetric");
  if (!IsSymmetric(r)) Fail(function, "R must be symmetric");
  const Eigen::SelfAdjointEigenSolver<MatrixXd> q_eig(q, Eigen::EigenvaluesOnly);
  if (q_eig.eigenvalues().minCoeff() < -kInputTol * std::max(1.0, MaxAbs(q))) {
    Fail(function, "Q must be positive semidefinite");
  }
  // Cholesky succeeds exactly when the (symmetric) R is positive definite.
  if (Eigen::LLT<MatrixXd>(r).info() != Eigen::Success) {
    Fail(function, "R must be positive definite");
  }
}

// e^X by scaling and squaring with a [6/6] Padé approximant.
MatrixXd MatrixExponential(const MatrixXd& x) {
  const Index n = x.rows();
  int squarings = 0;
  const double norm = OneNorm(x);
  if (norm > kPadeNormBound) {
    // norm / bound = f·2^e with f in [0.5, 1), so ||X / 2^e||₁ < bound.
    std::frexp(norm / kPadeNormBound, &squarings);
  }
  const MatrixXd y = x * std::ldexp(1.0, -squarings);

  // c_k = (2p−k)! p! / ((2p)! k! (p−k)!) for p = 6.
  constexpr double c[] = {1.0, 1.0 / 2.0, 5.0 / 44.0, 1.0 / 66.0, 1.0 / 792.0, 1.0 / 15840.0, 1.0 / 665280.0};
  const MatrixXd eye = MatrixXd::Identity(n, n);
  const MatrixXd y2 = y * y;
  const MatrixXd y4 = y2 * y2;
  const MatrixXd y6 = y4 * y2;
  // Splitting into even (V) and odd (U) parts gives numerator V + U and
  // denominator V − U from one set of powers.
  const MatrixXd u = y * (c[1] * eye + c[3] * y2 + c[5] * y4);
  const MatrixXd v = c[0] * eye + c[2] * y2 + c[4] * y4 + c[6] * y6;
  MatrixXd e = (v - u).partialPivLu().solve(v + u);
  for (int i = 0; i < squarings; ++i) e = e * e;  // Products never alias.
  return e;
}

// Convergence test shared by both iterations, from the latest relative change
// of the iterate and the one before it.
bool ReachedTolerance(double change, double tol, double previous_change) {
  if (change <= tol) return true;
  return change < kStagnationTol && change >= previous_change;
}

}  // namespace

LqrResult ContinuousLqr(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
  ValidateLqrInputs("ContinuousLqr", A, B, Q, R);
  const Index n = A.rows();
  const MatrixXd eye = MatrixXd::Identity(n, n);
  const Eigen::LLT<MatrixXd> r_llt(R);
  const MatrixXd g = Symmetrize(B * r_llt.solve(B.transpose()));

  // Hamiltonian H = [[A, −G], [−Q, −Aᵀ]]; its stable invariant subspace is
  // span([I; S]) and equals the null space of sign(H) + I.
  MatrixXd z(2 * n, 2 * n);
  z << A, -g, -Q, -A.transpose();

  LqrResult result;
  bool sign_converged = false;
  bool scale = true;
  double previous_change = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kMaxSignIterations; ++k) {
    const Eigen::PartialPivLU<MatrixXd> lu(z);
    // log|det Z| from the LU pivots; det itself over/underflows easily.
    const double log_abs_det = lu.matrixLU().diagonal().array().abs().log().sum();
    // A zero pivot means an eigenvalue at 0, i.e. on the imaginary axis.
    if (!std::isfinite(log_abs_det)) break;
    // Determinant scaling moves the eigenvalues' geometric mean to |λ| = 1,
    // which removes the slow linear phase for widely spread spectra.
    const double mu = scale ? std::exp(-log_abs_det / static_cast<double>(2 * n)) : 1.0;
    MatrixXd z_next = 0.5 * (mu * z + lu.inverse() / mu);
    result.iterations = k + 1;
    if (!z_next.allFinite()) break;
    const double change = OneNorm(z_next - z) / OneNorm(z_next);
    z = std::move(z_next);
    if (ReachedTolerance(change, kSignTol, previous_change)) {
      sign_converged = true;
      break;
    }
    if (change < kStopScalingTol) scale = false;
    previous_change = change;
  }

  // (sign(H) + I)[I; S] = 0 is 2n equations in n unknown columns; the
  // overdetermined system is consistent, so least squares recovers S and
  // averages out rounding in the two halves.
  MatrixXd lhs(2 * n, n);
  lhs << z.topRightCorner(n, n), z.bottomRightCorner(n, n) + eye;
  MatrixXd rhs(2 * n, n);
  rhs << -(z.topLeftCorner(n, n) + eye), -z.bottomLeftCorner(n, n);
  result.S = Symmetrize(lhs.colPivHouseholderQr().solve(rhs));
  result.K = r_llt.solve(B.transpose() * result.S);

  if (!sign_converged || !result.S.allFinite() || !result.K.allFinite()) {
    return result;
  }
  const MatrixXd& s = result.S;
  const MatrixXd residual = A.transpose() * s + s * A - s * g * s + Q;
  const double residual_scale = Q.norm() + 2.0 * A.norm() * s.norm() + g.norm() * s.squaredNorm();
  if (residual.norm() > kResidualTol * residual_scale) return result;
  const MatrixXd closed_loop = A - B * result.K;
  const Eigen::EigenSolver<MatrixXd> eig(closed_loop, false);
  result.converged = eig.eigenvalues().real().maxCoeff() < 0.0;
  return result;
}

LqrResult DiscreteLqr(const MatrixXd& Ad, const MatrixXd& Bd, const MatrixXd& Q, const MatrixXd& R) {
  ValidateLqrInputs("DiscreteLqr", Ad, Bd, Q, R);
  const Index n = Ad.rows();
  const MatrixXd eye = MatrixXd::Identity(n, n);

  // Structured doubling (SDA): A_k → 0 and H_k → S monotonically, each step
  // squaring the closed-loop contraction. Unlike symplectic-pencil methods
  // it never inverts Ad, so singular (e.g. delay) dynamics are fine.
  MatrixXd a_k = Ad;
  MatrixXd g_k = Symmetrize(Bd * Eigen::LLT<MatrixXd>(R).solve(Bd.transpose()));
  MatrixXd h_k = Q;

  LqrResult result;
  bool sda_converged = false;
  double previous_change = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kMaxSdaIterations; ++k) {
    // W = I + G H is always invertible: G, H ⪰ 0 make eig(GH) real and ≥ 0.
    const Eigen::PartialPivLU<MatrixXd> w_lu(eye + g_k * h_k);
    const MatrixXd w_inv_a = w_lu.solve(a_k);
    const MatrixXd w_inv_g = w_lu.solve(g_k);
    MatrixXd h_next = Symmetrize(h_k + a_k.transpose() * h_k * w_inv_a);
    g_k = Symmetrize(g_k + a_k * w_inv_g * a_k.transpose());
    a_k = a_k * w_inv_a;
    result.iterations = k + 1;
    // Diverging H (no stabilising solution) overflows; stop before NaNs.
    if (!h_next.allFinite() || !g_k.allFinite() || !a_k.allFinite()) {
      h_k = std::move(h_next);
      break;
    }
    const double h_norm = h_next.norm();
    const double change = h_norm == 0.0 ? 0.0 : (h_next - h_k).norm() / h_norm;
    h_k = std::move(h_next);
    if (ReachedTolerance(change, kSdaTol, previous_change)) {
      sda_converged = true;
      break;
    }
    previous_change = change;
  }

  result.S = std::move(h_k);
  if (!result.S.allFinite()) {
    result.K = MatrixXd::Constant(Bd.cols(), n, std::numeric_limits<double>::quiet_NaN());
    return result;
  }
  const MatrixXd& s = result.S;
  const MatrixXd bt_s = Bd.transpose() * s;
  const Eigen::LLT<MatrixXd> gain_llt(R + bt_s * Bd);
  result.K = gain_llt.solve(bt_s * Ad);
  if (!sda_converged || gain_llt.info() != Eigen::Success || !result.K.allFinite()) {
    return result;
  }
  const MatrixXd at_s_b = Ad.transpose() * s * Bd;
  const MatrixXd residual = Ad.transpose() * s * Ad - at_s_b * result.K + Q - s;
  const double residual_scale = Q.norm() + s.norm() + Ad.squaredNorm() * s.norm() + at_s_b.norm() * result.K.norm();
  if (residual.norm() > kResidualTol * residual_scale) return result;
  const MatrixXd closed_loop = Ad - Bd * result.K;
  const Eigen::EigenSolver<MatrixXd> eig(closed_loop, false);
  result.converged = eig.eigenvalues().cwiseAbs().maxCoeff() < 1.0;
  return result;
}

void DiscretizeZoh(const MatrixXd& A, const MatrixXd& B, double dt, MatrixXd* Ad, MatrixXd* Bd) {
  constexpr const char* kFunction = "DiscretizeZoh";
  ValidateSystem(kFunction, A, B);
  if (!std::isfinite(dt) || dt < 0.0) {
    Fail(kFunction, "dt must be finite and non-negative, got " + std::to_string(dt));
  }
  if (Ad == nullptr || Bd == nullptr) {
    Fail(kFunction, "output pointers must not be null");
  }
  const Index n = A.rows();
  const Index m = B.cols();
  // exp([[A B]; [0 0]]·dt) = [[Ad Bd]; [0 I]], so one exponential yields the
  // input integral without inverting A (which may be singular).
  MatrixXd augmented = MatrixXd::Zero(n + m, n + m);
  augmented.topLeftCorner(n, n) = A * dt;
  augmented.topRightCorner(n, m) = B * dt;
  const MatrixXd e = MatrixExponential(augmented);
  // Assign only after all reads of A and B so the outputs may alias them.
  *Ad = e.topLeftCorner(n, n);
  *Bd = e.topRightCorner(n, m);
}

}  // namespace dlmsim::control
