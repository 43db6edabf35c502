// Linear-quadratic regulator design for small continuous- and discrete-time
// systems, plus zero-order-hold discretisation. Intended for start-up use:
// everything is dynamically sized and allocates freely.

#ifndef DLMSIM_CONTROL_LQR_H_
#define DLMSIM_CONTROL_LQR_H_

// GCC 12 emits false -Wmaybe-uninitialized warnings from inside Eigen 3.4's
// Householder and self-adjoint kernels; silence them for Eigen's text only so
// -Werror builds that see Eigen through -I (not -isystem) still compile.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <Eigen/Dense>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace dlmsim::control {

// Output of an LQR design for a system with n states and m inputs.
//
// `converged` is true only if the Riccati iteration met its tolerance AND the
// result is finite, satisfies the Riccati equation to a small relative
// residual, and gives a strictly stable closed loop. Otherwise K and S are a
// best effort (possibly non-finite) and must not be used for control.
struct LqrResult {
  Eigen::MatrixXd K;  // m x n feedback gain, u = -K x.
  Eigen::MatrixXd S;  // n x n symmetric stabilising Riccati solution.
  bool converged = false;
  int iterations = 0;  // Sign-function (CARE) or doubling (DARE) steps.
};

// Continuous time: dx/dt = A x + B u, minimising ∫ xᵀQx + uᵀRu dt with
// u = -Kx. Solves the CARE AᵀS + SA − SBR⁻¹BᵀS + Q = 0 and returns
// K = R⁻¹BᵀS. Requires (A, B) stabilisable and no unobservable modes of
// (A, Q) on the imaginary axis for `converged` to be true.
//
// Throws std::invalid_argument if A is not square, B does not have rows(A)
// rows, Q is not a symmetric positive semidefinite rows(A) x rows(A) matrix,
// R is not a symmetric positive definite cols(B) x cols(B) matrix, or any
// input is non-finite.
LqrResult ContinuousLqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                        const Eigen::MatrixXd& R);

// Discrete time: x[k+1] = Ad x[k] + Bd u[k], minimising Σ xᵀQx + uᵀRu with
// u = -Kx. Solves the DARE S = AᵀSA − AᵀSB(R + BᵀSB)⁻¹BᵀSA + Q and returns
// K = (R + BᵀSB)⁻¹BᵀSA. Requires (Ad, Bd) stabilisable and (Ad, Q)
// detectable for `converged` to be true. Ad may be singular.
//
// Throws std::invalid_argument under the same conditions as ContinuousLqr.
LqrResult DiscreteLqr(const Eigen::MatrixXd& Ad, const Eigen::MatrixXd& Bd, const Eigen::MatrixXd& Q,
                      const Eigen::MatrixXd& R);

// Zero-order-hold discretisation of dx/dt = A x + B u at step dt:
// Ad = e^{A dt}, Bd = ∫₀^dt e^{A s} ds B, taken from the exponential of the
// augmented matrix [[A B]; [0 0]]·dt. Ad and Bd may alias A and B.
//
// Throws std::invalid_argument if A is not square, B does not have rows(A)
// rows, dt is negative or non-finite, an input is non-finite, or an output
// pointer is null.
void DiscretizeZoh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt, Eigen::MatrixXd* Ad,
                   Eigen::MatrixXd* Bd);

}  // namespace dlmsim::control

#endif  // DLMSIM_CONTROL_LQR_H_
