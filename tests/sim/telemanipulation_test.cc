// Telemanipulation in closed loop (issue: π_A, contact sensing, whole-body moment
// feedback): the robot pushes the heavy box with both hands and turns it, and what the
// operator is told about the contact (Eq. 25) follows what MuJoCo says happened.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scratch_dir.h"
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

// Moment feedback on request (paper §V-C: the pilot asks for it when it needs it). With
// feedback.moment_switch: button the operator is sent M_zH^fb only while its button is on.
// The box_push pilot presses it for the first 0.4 m of the push and lets go; the controller
// logs both changes, and sends nothing while the button is off, though the estimate (Eq. 25)
// runs throughout.
TEST(TelemanipulationTest, MomentFeedbackOnRequestFollowsTheButton) {
  dlmsim::testing::ScratchDir dir("fb_button");
  const std::string pilot =
      dir.Write("pilot.yaml",
                "name: box_push_felt\n"
                "settings: {reaction_delay_s: 0.15}\n"
                "phases:\n"
                "  - name: approach\n"
                "    behaviour: approach_box\n"
                "    modes: {s: P, y: P, a: P}\n"
                "    params: {max_offset_m: 0.0}\n"
                "    until: {box_gap_below_m: 0.03, timeout_s: 20}\n"
                "  - name: felt\n"
                "    behaviour: push_box\n"
                "    modes: {s: D, fb: on}\n"
                "    params: &push {lift_m: 0.08, speed_m_s: 0.12, lean_ff_rad: 0.1, k_lean: 0.1,\n"
                "                   ki_lean: 0.03, ramp_rad_s: 0.004, max_lean_rad: 0.13,\n"
                "                   yaw_gain_per_s: 0.4, steer_lead: 0.3, shift_gain_m_per_rad: 0.05}\n"
                "    until: {box_moved_m: 0.4, timeout_s: 20}\n"
                "  - name: push\n"
                "    behaviour: push_box\n"
                "    modes: {fb: off}\n"
                "    params: *push\n"
                "    until: {box_moved_m: 0.4, timeout_s: 10}\n"
                "  - {name: stand_back, behaviour: hold, modes: {s: P}}\n");
  std::string csv;
  const RunResult r = run_helpers::RunScenario("box_push", {"feedback.moment_switch=button", "pilot=" + pilot}, &csv);
  ASSERT_FALSE(r.error) << r.error_reason;
  ASSERT_EQ(r.feedback_toggles.size(), 2u);
  EXPECT_TRUE(r.feedback_toggles[0].on);
  EXPECT_FALSE(r.feedback_toggles[1].on);
  const double on_s = r.feedback_toggles[1].time_s - r.feedback_toggles[0].time_s;
  EXPECT_GT(on_s, 1.0);
  EXPECT_EQ(Metric(r, "feedback_toggles"), 2.0);
  EXPECT_NEAR(Metric(r, "feedback_on_time_s"), on_s, 0.002);

  std::istringstream in(csv);
  std::string line, cell;
  std::getline(in, line);
  std::map<std::string, int> col;
  {
    std::istringstream h(line);
    for (int i = 0; std::getline(h, cell, ','); ++i) col[cell] = i;
  }
  ASSERT_TRUE(col.count("u_fb") && col.count("moment_fb_nm") && col.count("moment_ext_nm"));
  double felt_nm = 0.0, sent_while_off_nm = 0.0, estimated_after_nm = 0.0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream row(line);
    while (std::getline(row, cell, ',')) v.push_back(std::stod(cell));
    const bool on = v[col["u_fb"]] == 1.0;
    const double fb = std::abs(v[col["moment_fb_nm"]]);
    if (on) felt_nm = std::max(felt_nm, fb);
    if (!on) sent_while_off_nm = std::max(sent_while_off_nm, fb);
    if (!on && v[0] > r.feedback_toggles[1].time_s) {
      estimated_after_nm = std::max(estimated_after_nm, std::abs(v[col["moment_ext_nm"]]));
    }
  }
  EXPECT_GT(felt_nm, 0.1);
  EXPECT_EQ(sent_while_off_nm, 0.0);
  EXPECT_GT(estimated_after_nm, 0.1);
  EXPECT_GT(Metric(r, "peak_haptic_moment_nm"), 0.1);
}

}  // namespace
}  // namespace dlmsim::sim
