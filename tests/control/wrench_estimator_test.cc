// External wrench estimate (Eq. 25), its sign convention, and the moment feedback (Eq. 23,
// 26) with its hard saturation.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "control/arm_math.h"
#include "control/cart_pole.h"
#include "control/contact_state.h"
#include "control/robot_model.h"
#include "control/wrench_estimator.h"
#include "test_paths.h"

namespace dlmsim::control {
namespace {

using ArmColumn = Eigen::Matrix<double, kArmJoints, 1>;

class WrenchEstimatorTest : public ::testing::Test {
 protected:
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
  // Motor torques that hold the arm still against gravity and an environment force f_env on the hand.
  ArmVector StaticTorques(int side, const ArmVector& q, const Eigen::Vector3d& f_env_torso,
                          const Eigen::Vector3d& g_torso) const {
    const ArmVector g = model_.ArmGravity(side, q, g_torso);
    const ArmColumn jt_f = model_.HandJacobian(side, q).transpose() * f_env_torso;
    ArmVector tau;
    for (int k = 0; k < kArmJoints; ++k) tau[k] = g[k] - jt_f(k);
    return tau;
  }

  RobotModel model_ = RobotModel::FromUrdfFile(dlmsim::testing::UrdfPath());
  WrenchEstimatorParams params_;
  std::mt19937 rng_{33};
};

TEST_F(WrenchEstimatorTest, RecoversAKnownHandForceWhenInContactOnly) {
  std::uniform_real_distribution<double> f(-40.0, 40.0);
  const Eigen::Vector3d g_torso = GravityInTorso(model_, 0.1, -0.05);
  for (int side = 0; side < kArms; ++side) {
    for (int i = 0; i < 100; ++i) {
      const ArmVector q = RandomBentPose(side);
      const Eigen::Vector3d f_env(f(rng_), f(rng_), f(rng_));
      const ArmVector tau = StaticTorques(side, q, f_env, g_torso);
      EXPECT_LT((EstimateHandForce(model_, params_, side, q, tau, g_torso, 1.0) - f_env).norm(), 1e-6);
      EXPECT_EQ(EstimateHandForce(model_, params_, side, q, tau, g_torso, 0.0), Eigen::Vector3d::Zero());
      EXPECT_LT((EstimateHandForce(model_, params_, side, q, tau, g_torso, 0.5) - 0.5 * f_env).norm(), 1e-6);
    }
  }
}

// A straight arm pushed along itself rests on its elbow stop (the stuck-box probe reaches
// past the arm's length). The stop's torque is in the elbow's measured residual but is no
// contact: weighted out, the estimate explains the shoulders' torques and stays the size of
// the push; left in, it came out through (Jᵀ)⁺'s singular direction as a force of hundreds
// of newtons (before this weighting the stuck-box run's moment estimate correlated r = −0.59
// with the truth).
TEST_F(WrenchEstimatorTest, AJointOnItsStopIsLeftOutOfTheFit) {
  const int side = 1;
  const ArmChain& c = model_.arm(side);
  const ArmVector q = {0.25, 0.03, -0.45, c.upper_rad[3] + 0.013};  // the probe's pose, elbow past its stop
  const Eigen::Vector3d g_torso = GravityInTorso(model_, 0.06, 0.0);
  const Eigen::Vector3d f_env(-40.0, 0.0, 0.0);  // the box pushing the hand back
  ArmVector tau = StaticTorques(side, q, f_env, g_torso);
  tau[3] += 3.4;  // the stop takes part of the elbow's load
  const Eigen::Vector3d f_hat = EstimateHandForce(model_, params_, side, q, tau, g_torso, 1.0);
  EXPECT_LT(f_hat.norm(), 1.2 * f_env.norm()) << f_hat.transpose();
  const ArmColumn jt_err = model_.HandJacobian(side, q).transpose() * (f_hat - f_env);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(jt_err(k), 0.0, 0.05 * 40.0 * 0.5) << "shoulder joint " << k;
  WrenchEstimatorParams unweighted = params_;
  unweighted.stop_band_rad = 0.0;
  EXPECT_GT(EstimateHandForce(model_, unweighted, side, q, tau, g_torso, 1.0).norm(), 3.0 * f_env.norm());
  // Away from the stops the weighting changes nothing (the bent poses above are exact).
  const ArmVector bent = {0.25, 0.03, -0.45, -1.0};
  const ArmVector tau_bent = StaticTorques(side, bent, f_env, g_torso);
  EXPECT_LT((EstimateHandForce(model_, params_, side, bent, tau_bent, g_torso, 1.0) - f_env).norm(), 1e-6);
}

TEST_F(WrenchEstimatorTest, PushingABoxForwardGivesANegativeSagittalForce) {
  // The motors push the hands forward with 30 N each (what the hand applies to the box);
  // the estimate is the box's reaction on the hands.
  WrenchEstimator est(model_);
  RobotSensors s;
  s.pitch_rad = 0.15;  // leaning into the box
  const Eigen::Matrix3d to_heading = TorsoToHeading(model_, s.pitch_rad, s.roll_rad);
  const Eigen::Vector3d g_torso = GravityInTorso(model_, s.pitch_rad, s.roll_rad);
  const Eigen::Vector3d push_heading(30.0, 0.0, 0.0);
  for (int a = 0; a < kArms; ++a) {
    s.arm_q_rad[a] = {a == 0 ? 0.2 : -0.2, a == 0 ? 0.1 : -0.1, -1.0, -1.2};
    s.arm_torque_nm[a] = StaticTorques(a, s.arm_q_rad[a], -(to_heading.transpose() * push_heading), g_torso);
  }
  est.Update(s, {1.0, 1.0});
  for (int a = 0; a < kArms; ++a) EXPECT_LT((est.hand_force_heading_n(a) + push_heading).norm(), 1e-6);
  EXPECT_NEAR(est.force_x_ext_n(), -60.0, 1e-6);
  EXPECT_NEAR(est.moment_ext_nm().z(), 0.0, 1e-6);  // symmetric push: no yaw moment
  est.Update(s, {0.0, 0.0});
  EXPECT_EQ(est.force_x_ext_n(), 0.0);
  EXPECT_EQ(est.moment_ext_nm(), Eigen::Vector3d::Zero());
}

TEST_F(WrenchEstimatorTest, OppositeHandForcesMakeAPureYawMoment) {
  WrenchEstimator est(model_);
  RobotSensors s;
  const Eigen::Vector3d g_torso = GravityInTorso(model_, 0.0, 0.0);
  const double f = 25.0;
  for (int a = 0; a < kArms; ++a) s.arm_q_rad[a] = {a == 0 ? 0.3 : -0.3, a == 0 ? 0.2 : -0.2, -1.2, -1.0};
  // The box pushes the left hand forward and the right hand back (env on hand, torso = heading here).
  s.arm_torque_nm[0] = StaticTorques(0, s.arm_q_rad[0], Eigen::Vector3d(f, 0, 0), g_torso);
  s.arm_torque_nm[1] = StaticTorques(1, s.arm_q_rad[1], Eigen::Vector3d(-f, 0, 0), g_torso);
  est.Update(s, {1.0, 1.0});
  const double y_l = model_.HandPosition(0, s.arm_q_rad[0]).y(), y_r = model_.HandPosition(1, s.arm_q_rad[1]).y();
  // M_z = Σ (r_x F_y − r_y F_x) = −f (y_l − y_r): the CoM's offsets cancel for opposite forces.
  EXPECT_NEAR(est.moment_ext_nm().z(), -f * (y_l - y_r), 1e-6);
  EXPECT_LT(est.moment_ext_nm().z(), 0.0);  // turns the robot clockwise (right)
  EXPECT_NEAR(est.moment_ext_nm().x(), 0.0, 1e-6);
  EXPECT_NEAR(est.moment_ext_nm().y(), 0.0, 1e-6);
  EXPECT_NEAR(est.force_x_ext_n(), 0.0, 1e-6);
  // Lever arms: CoM → hand, symmetric about the sagittal plane.
  EXPECT_NEAR(est.lever_heading_m(0).y(), -est.lever_heading_m(1).y(), 1e-9);
  // Only the left hand in contact: M_z = −r_y,l f.
  est.Update(s, {1.0, 0.0});
  EXPECT_NEAR(est.moment_ext_nm().z(), -est.lever_heading_m(0).y() * f, 1e-6);
}

TEST_F(WrenchEstimatorTest, ContactStateDrivesLambda) {
  WrenchEstimator est(model_);
  ContactState contact;
  RobotSensors s;
  const Eigen::Vector3d g_torso = GravityInTorso(model_, 0.0, 0.0);
  s.arm_q_rad[0] = {0.1, 0.2, -1.0, -1.0};
  s.arm_torque_nm[0] = StaticTorques(0, s.arm_q_rad[0], Eigen::Vector3d(-20, 5, 0), g_torso);
  s.arm_q_rad[1] = {-0.1, -0.2, -1.0, -1.0};
  s.arm_torque_nm[1] = StaticTorques(1, s.arm_q_rad[1], Eigen::Vector3d(-20, -5, 0), g_torso);
  s.touch_n[0] = {8.0, 0.0, 0.0};
  for (int k = 0; k <= 55; ++k) {
    s.time_s = 0.001 * k;
    contact.Update(s);
    est.Update(s, contact.Lambdas());
    if (k < 55) {
      EXPECT_EQ(est.hand_force_torso_n(0), Eigen::Vector3d::Zero()) << k;
    }
  }
  EXPECT_LT((est.hand_force_torso_n(0) - Eigen::Vector3d(-20, 5, 0)).norm(), 1e-6);
  EXPECT_EQ(est.hand_force_torso_n(1), Eigen::Vector3d::Zero());  // the right hand has no contact bit
}

TEST_F(WrenchEstimatorTest, WheelYawMomentSign) {
  BodyParameters b;
  b.track_m = 0.23;
  b.wheel_radius_m = 0.06;
  EXPECT_NEAR(WheelYawMoment(b, {-1.0, 1.0}), 0.23 / 0.06, 1e-12);  // right forward: turns left (+z)
  EXPECT_EQ(WheelYawMoment(b, {2.0, 2.0}), 0.0);
}

TEST_F(WrenchEstimatorTest, MomentFeedbackModesAndGains) {
  MomentFeedbackParams p;
  EXPECT_EQ(p.mode, MomentFeedbackMode::kContactOnly);
  EXPECT_DOUBLE_EQ(p.k_fb, 0.5);
  EXPECT_NEAR(MomentFeedback(p, 0.7, 2.0), 3.0 * 0.5 * 2.0, 1e-12);  // M_zR ignored
  p.mode = MomentFeedbackMode::kFull;
  EXPECT_NEAR(MomentFeedback(p, 0.7, 2.0), 3.0 * (0.7 + 0.5 * 2.0), 1e-12);
  p.k_fb = 0.0;
  EXPECT_EQ(MomentFeedback(p, 0.7, 2.0), 0.0);  // gain 0: off
  p.mode = MomentFeedbackMode::kContactOnly;
  EXPECT_EQ(MomentFeedback(p, 0.7, 2.0), 0.0);
}

TEST_F(WrenchEstimatorTest, MomentFeedbackIsAlwaysSaturatedAndFinite) {
  std::mt19937 rng(44);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> kind(0, 5);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto draw = [&]() {
    switch (kind(rng)) {
      case 0:
        return nan;
      case 1:
        return u(rng) > 0 ? inf : -inf;
      case 2:
        return 1e12 * u(rng);
      case 3:
        return 100.0 * u(rng);
      default:
        return 5.0 * u(rng);
    }
  };
  int saturated = 0;
  for (int i = 0; i < 200; ++i) {
    MomentFeedbackParams p;
    p.mode = i % 2 ? MomentFeedbackMode::kFull : MomentFeedbackMode::kContactOnly;
    p.k_fb = i % 7 == 0 ? draw() : 2.0 * std::abs(u(rng));
    const double m = MomentFeedback(p, draw(), draw());
    ASSERT_TRUE(std::isfinite(m)) << i;
    ASSERT_LE(std::abs(m), 20.0) << i;
    saturated += std::abs(m) == 20.0;
  }
  EXPECT_GT(saturated, 0);
  // Huge and NaN torques through the estimator end finite and bounded too.
  WrenchEstimator est(model_);
  RobotSensors s;
  s.arm_q_rad[0] = {0.1, 0.2, -1.0, -1.0};
  s.arm_torque_nm[0] = {1e15, nan, -1e15, 3.0};
  est.Update(s, {1.0, 1.0});
  const double m = MomentFeedback(MomentFeedbackParams{}, 0.0, est.moment_ext_nm().z());
  EXPECT_TRUE(std::isfinite(m));
  EXPECT_LE(std::abs(m), 20.0);
}

}  // namespace
}  // namespace dlmsim::control
