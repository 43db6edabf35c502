#include "control/arm_math.h"

#include <algorithm>
#include <cmath>

#include "control/cart_pole.h"

namespace dlmsim::control {

ArmJacobianPinv DampedPseudoInverse(const ArmJacobian& j, const PinvParams& p) {
  const Eigen::Matrix3d jjt = j * j.transpose();
  // Fixed-size symmetric 3×3 eigen-decomposition (no allocation). compute() rather than the
  // closed-form computeDirect(): the latter loses digits on the small eigenvalue we divide by.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(jjt);
  const Eigen::Vector3d lambda = eig.eigenvalues().cwiseMax(0.0);  // σ², ascending
  const double sigma_min = std::sqrt(lambda(0));
  double mu2 = 0.0;
  if (sigma_min < p.sigma_min_m && p.sigma_min_m > 0.0) {
    const double s = sigma_min / p.sigma_min_m;
    mu2 = (1.0 - s * s) * p.damping_m * p.damping_m;
  }
  Eigen::Vector3d inv;
  for (int i = 0; i < 3; ++i) {
    const double d = lambda(i) + mu2;
    inv(i) = d > 1e-300 ? 1.0 / d : 0.0;  // exactly singular and undamped: drop the direction
  }
  const Eigen::Matrix3d jjt_inv = eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
  return j.transpose() * jjt_inv;
}

Eigen::Matrix3d TorsoToHeading(const RobotModel& model, double pitch_rad, double roll_rad) {
  const Eigen::Matrix3d r_root =
      (Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  return r_root * model.root_to_torso().linear();
}

Eigen::Vector3d GravityInTorso(const RobotModel& model, double pitch_rad, double roll_rad) {
  return TorsoToHeading(model, pitch_rad, roll_rad).transpose() * Eigen::Vector3d(0.0, 0.0, -kGravity);
}

}  // namespace dlmsim::control
