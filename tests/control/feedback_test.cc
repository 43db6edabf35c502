#include "control/feedback.h"

#include <gtest/gtest.h>

#include <limits>

namespace dlmsim::control {
namespace {

// Eq. 4: F_xH = γ_H (ξ_R − ξ_H) + (γ_H/γ_R) F_xR^ext.
TEST(FeedbackTest, TheDcmTermPullsTheOperatorTowardTheRobot) {
  const FeedbackParams p;
  // The robot's DCM 0.01 ahead of the operator's: a push forward of γ_H · 0.01 = 8.3 N.
  EXPECT_NEAR(SagittalFeedbackForce(p, 0.03, 0.02, 0.0), 85.0 * 9.81 * 0.01, 1e-9);
  EXPECT_NEAR(SagittalFeedbackForce(p, 0.02, 0.03, 0.0), -85.0 * 9.81 * 0.01, 1e-9);
  EXPECT_EQ(SagittalFeedbackForce(p, 0.02, 0.02, 0.0), 0.0);
}

TEST(FeedbackTest, TheContactTermIsOffByDefaultAndScaledByTheWeightsWhenOn) {
  FeedbackParams p;
  EXPECT_EQ(SagittalFeedbackForce(p, 0.0, 0.0, -10.0), 0.0);  // the paper set it to 0
  p.contact_term = true;
  // 10 N pulling the robot's hands back feels like 10 · 85/12.6 = 67.5 N back to the operator.
  EXPECT_NEAR(SagittalFeedbackForce(p, 0.0, 0.0, -10.0), -10.0 * 85.0 / 12.6, 1e-9);
}

TEST(FeedbackTest, TheGainScalesTheDcmTermAndANegativeGainFlipsIt) {
  FeedbackParams p;
  p.force_gain = 0.0;
  EXPECT_EQ(SagittalFeedbackForce(p, 0.05, 0.0, 0.0), 0.0);
  p.force_gain = -0.5;  // §V-C's sign: the operator pushed back when the robot runs ahead
  EXPECT_NEAR(SagittalFeedbackForce(p, 0.05, 0.0, 0.0), -0.5 * 85.0 * 9.81 * 0.05, 1e-9);
  p.contact_term = true;  // the contact term keeps its sign
  EXPECT_NEAR(SagittalFeedbackForce(p, 0.0, 0.0, 5.0), 5.0 * 85.0 / 12.6, 1e-9);
}

TEST(FeedbackTest, TheForceIsSaturatedAtTheHmisLimitAndNeverNaN) {
  const FeedbackParams p;
  EXPECT_EQ(SagittalFeedbackForce(p, 1.0, 0.0, 0.0), 400.0);
  EXPECT_EQ(SagittalFeedbackForce(p, -1.0, 0.0, 0.0), -400.0);
  EXPECT_EQ(SagittalFeedbackForce(p, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0), 0.0);
}

}  // namespace
}  // namespace dlmsim::control
