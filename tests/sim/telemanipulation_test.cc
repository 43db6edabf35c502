// Telemanipulation in closed loop (issue: π_A, contact sensing, whole-body moment
// feedback): the robot pushes the heavy box with both hands and turns it, and what the
// operator is told about the contact (Eq. 25) follows what MuJoCo says happened.
#include <gtest/gtest.h>

#include "sim/run_helpers.h"

namespace dlmsim::sim {
namespace {

using run_helpers::Crit;
using run_helpers::Metric;

RunResult RunBoxPush(const std::vector<std::string>& overrides = {}) {
  return run_helpers::RunScenario("box_push", overrides);
}

TEST(TelemanipulationTest, EstimatedContactMomentFollowsTheTruthWhilePushing) {
  const RunResult r = RunBoxPush();
  ASSERT_FALSE(r.error) << r.error_reason;
  EXPECT_EQ(r.verdict.verdict, "pass") << r.verdict.reason;
  EXPECT_GE(Crit(r, "feedback_fidelity").value, 0.8);          // moment correlation
  EXPECT_LE(Metric(r, "hand_force_error_rms_fraction"), 0.2);  // hand force error RMS
  EXPECT_GE(Metric(r, "box_travel_m"), 0.8);
  EXPECT_GE(Metric(r, "box_turn_deg"), 10.0);
  EXPECT_GT(Metric(r, "contact_time_s"), 3.0);
  // The push is in π_s(D): the approach before contact in P, the push after it in D.
  EXPECT_GT(Metric(r, "mode_share_s_D"), 0.2);
  EXPECT_GT(Metric(r, "mode_share_s_P"), 0.2);
  // The operator felt the turn (moment feedback on) and never beyond the HMI's limit.
  EXPECT_GT(Metric(r, "peak_haptic_moment_nm"), 0.5);
  EXPECT_LE(Metric(r, "peak_haptic_moment_nm"), 20.0);
}

TEST(TelemanipulationTest, MomentGainZeroSilencesTheOperatorNotTheEstimate) {
  const RunResult r = RunBoxPush({"feedback.moment_gain=0"});
  ASSERT_FALSE(r.error) << r.error_reason;
  EXPECT_EQ(Metric(r, "peak_haptic_moment_nm"), 0.0);
  EXPECT_GE(Crit(r, "feedback_fidelity").value, 0.8);  // the estimate does not depend on the gain
}

}  // namespace
}  // namespace dlmsim::sim
