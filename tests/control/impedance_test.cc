// π_A(D): Eq. 13–16 checked against their definitions on the URDF model.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "control/arm_ik.h"
#include "control/impedance.h"
#include "control/robot_model.h"
#include "test_paths.h"

namespace dlmsim::control {
namespace {

using ArmColumn = Eigen::Matrix<double, kArmJoints, 1>;

ArmColumn Col(const ArmVector& a) { return Eigen::Map<const ArmColumn>(a.data()); }

class ImpedanceTest : public ::testing::Test {
 protected:
  // Poses away from the straight-arm singularity, where J⁺ is the exact Moore–Penrose inverse.
  ArmVector RandomBentPose(int side) {
    const ArmChain& c = model_.arm(side);
    ArmVector q;
    for (int k = 0; k < kArmJoints; ++k) {
      const double hi = k == 3 ? -0.5 : c.upper_rad[k];
      std::uniform_real_distribution<double> u(c.lower_rad[k] + 0.05, hi - 0.05);
      q[k] = u(rng_);
    }
    return q;
  }
  ArmVector RandomVelocity() {
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    return {u(rng_), u(rng_), u(rng_), u(rng_)};
  }

  RobotModel model_ = RobotModel::FromUrdfFile(dlmsim::testing::UrdfPath());
  ImpedanceParams p_;
  Eigen::Vector3d g_{0.3, -0.2, -9.8};  // a tilted torso
  std::mt19937 rng_{21};
};

TEST_F(ImpedanceTest, DefaultsAreThePapers) {
  EXPECT_EQ(p_.kx_n_m, Eigen::Vector3d::Constant(180.0));
  EXPECT_EQ(p_.kdx_n_s_m, Eigen::Vector3d::Constant(20.0));
  EXPECT_DOUBLE_EQ(p_.epsilon, 0.15);
}

TEST_F(ImpedanceTest, HandAtTargetAndAtRestGivesGravityCompensation) {
  const ArmVector zero{};
  for (int side = 0; side < kArms; ++side) {
    for (int i = 0; i < 50; ++i) {
      const ArmVector q = i == 0 ? ArmVector{} : RandomBentPose(side);  // i = 0: the singular zero pose
      ImpedanceOutput out;
      ImpedanceTorque(model_, p_, side, q, zero, q, zero, g_, &out);
      const ArmVector g = model_.ArmGravity(side, q, g_);
      for (int k = 0; k < kArmJoints; ++k) EXPECT_NEAR(out.tau_nm[k], g[k], 1e-12);
      EXPECT_LT(out.f_s_n.norm(), 1e-12);
    }
  }
}

TEST_F(ImpedanceTest, SameHandOtherSwivelLeavesOnlyTheNullSpaceTask) {
  const ArmVector zero{};
  for (int side = 0; side < kArms; ++side) {
    for (int i = 0; i < 50; ++i) {
      const ArmVector q_des = RandomBentPose(side);
      ArmVector q;
      RobotArmIk(model_, side, model_.HandPosition(side, q_des), RobotArmSwivel(model_, side, q_des) + 0.2, &q);
      ImpedanceOutput out;
      ImpedanceTorque(model_, p_, side, q_des, zero, q, zero, g_, &out);
      const ArmVector g = model_.ArmGravity(side, q, g_);
      ASSERT_LT((out.x_m - out.x_des_m).norm(), 1e-9);
      for (int k = 0; k < kArmJoints; ++k) EXPECT_NEAR(out.tau_task_nm[k], g[k], 1e-6);  // τ_m = G
      const ArmJacobianPinv pinv = DampedPseudoInverse(model_.HandJacobian(side, q), p_.pinv);
      EXPECT_LT((pinv.transpose() * Col(out.tau_null_nm)).norm(), 1e-9);  // no hand force
    }
  }
}

TEST_F(ImpedanceTest, StaticDisplacementGivesTheSpringForce) {
  const ArmVector zero{};
  p_.epsilon = 0.0;  // the Cartesian task alone
  for (int side = 0; side < kArms; ++side) {
    for (int i = 0; i < 100; ++i) {
      const ArmVector q = RandomBentPose(side), q_des = RandomBentPose(side);
      ImpedanceOutput out;
      ImpedanceTorque(model_, p_, side, q_des, zero, q, zero, g_, &out);
      const Eigen::Vector3d dx = model_.HandPosition(side, q_des) - model_.HandPosition(side, q);
      EXPECT_LT((out.f_s_n - 180.0 * dx).norm(), 1e-9);  // F = K_x Δx
      // Solving τ = Jᵀ F + G back for F.
      const ArmJacobian j = model_.HandJacobian(side, q);
      const ArmColumn tau_minus_g = Col(out.tau_nm) - Col(model_.ArmGravity(side, q, g_));
      const Eigen::Vector3d f = DampedPseudoInverse(j, p_.pinv).transpose() * tau_minus_g;
      EXPECT_LT((f - 180.0 * dx).norm(), 1e-8);
      EXPECT_LT((j.transpose() * f - tau_minus_g).norm(), 1e-9);  // τ is in the range of Jᵀ
    }
  }
}

TEST_F(ImpedanceTest, HandVelocityIsDamped) {
  for (int side = 0; side < kArms; ++side) {
    const ArmVector q = RandomBentPose(side), dq = RandomVelocity();
    ImpedanceOutput out;
    ImpedanceTorque(model_, p_, side, q, dq, q, dq, g_, &out);
    const Eigen::Vector3d v = model_.HandJacobian(side, q) * Col(dq);
    EXPECT_LT((out.dx_m_s - v).norm(), 1e-12);
    EXPECT_LT((out.f_s_n + 20.0 * v).norm(), 1e-9);  // F = −K_dx ẋ
  }
}

TEST_F(ImpedanceTest, NullSpaceTorqueProducesNoHandForce) {
  for (int side = 0; side < kArms; ++side) {
    for (int i = 0; i < 100; ++i) {
      const ArmVector q = RandomBentPose(side), q_des = RandomBentPose(side);
      const ArmVector dq = RandomVelocity(), dq_des = RandomVelocity();
      ImpedanceOutput out;
      ImpedanceTorque(model_, p_, side, q_des, dq_des, q, dq, g_, &out);
      const ArmJacobian j = model_.HandJacobian(side, q);
      const ArmColumn tau_n = Col(out.tau_null_nm);
      EXPECT_GT(tau_n.norm(), 1e-6);  // there is a null-space torque to test
      EXPECT_LT((DampedPseudoInverse(j, p_.pinv).transpose() * tau_n).norm(), 1e-9 * (1.0 + tau_n.norm()));
      // It is ε P [K_p Δq + K_d Δq̇] with P the projector onto the null space of J.
      const Eigen::Matrix4d proj = NullSpaceProjector(j, p_.pinv);
      EXPECT_LT((proj * proj - proj).norm(), 1e-9);
      EXPECT_LT((j * proj).norm(), 1e-9);
      ArmColumn task;
      for (int k = 0; k < kArmJoints; ++k) {
        task(k) = p_.kp[k] * (q_des[k] - q[k]) + p_.kd[k] * (dq_des[k] - dq[k]);
      }
      EXPECT_LT((tau_n - 0.15 * proj * task).norm(), 1e-9);
    }
  }
}

TEST_F(ImpedanceTest, EpsilonScalesTheNullSpaceTorque) {
  const ArmVector q = RandomBentPose(0), q_des = RandomBentPose(0), dq = RandomVelocity(), zero{};
  ImpedanceOutput base, doubled, off;
  ImpedanceTorque(model_, p_, 0, q_des, zero, q, dq, g_, &base);
  p_.epsilon = 0.30;
  ImpedanceTorque(model_, p_, 0, q_des, zero, q, dq, g_, &doubled);
  p_.epsilon = 0.0;
  ImpedanceTorque(model_, p_, 0, q_des, zero, q, dq, g_, &off);
  for (int k = 0; k < kArmJoints; ++k) {
    EXPECT_NEAR(doubled.tau_null_nm[k], 2.0 * base.tau_null_nm[k], 1e-12);
    EXPECT_EQ(off.tau_null_nm[k], 0.0);
    EXPECT_NEAR(doubled.tau_task_nm[k], base.tau_task_nm[k], 1e-12);  // the primary task is unchanged
  }
}

TEST_F(ImpedanceTest, StraightArmSingularityStaysFiniteAndContinuous) {
  const ArmVector q_des{0.2, 0.3, -0.8, -1.0}, dq{};
  ImpedanceOutput prev;
  for (int i = 0; i <= 200; ++i) {  // the elbow straightens through the singularity
    const ArmVector q{0.0, 0.0, 0.0, -0.2 + 0.001 * i};
    ImpedanceOutput out;
    ImpedanceTorque(model_, p_, 0, q_des, dq, q, dq, g_, &out);
    for (int k = 0; k < kArmJoints; ++k) {
      ASSERT_TRUE(std::isfinite(out.tau_nm[k]));
      if (i > 0) {
        EXPECT_LT(std::abs(out.tau_null_nm[k] - prev.tau_null_nm[k]), 0.2) << "step " << i;
      }
    }
    prev = out;
  }
}

}  // namespace
}  // namespace dlmsim::control
