// Telelocomotion scenarios (issue: π_s and π_y in P and D, the link, the operator who feels
// the robot): the claims as assertions, each from a real closed-loop run.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "control/robot_controller.h"
#include "hmi/operator_pendulum.h"
#include "scenario/scenario.h"
#include "sim/run_helpers.h"
#include "sim/simulation.h"
#include "test_paths.h"

namespace dlmsim::sim {
namespace {

using run_helpers::Crit;
using run_helpers::Metric;
using run_helpers::RunScenario;

// The claims each shipped telelocomotion scenario makes as it is are asserted on the
// catalogue's runs: tests/sim/scenario_claims_test.cc.

TEST(TelelocomotionTest, WithoutTheResetsOfEq6AndEq12SwitchesBump) {
  for (const char* name : {"dcm_push", "turn_in_place"}) {
    const RunResult bad = RunScenario(name, {"controller.apply_switch_resets=false"});
    EXPECT_FALSE(Crit(bad, "bumpless_switches").pass) << name;
    EXPECT_GT(Crit(bad, "bumpless_switches").value, 1.0) << name;
  }
}

TEST(TelelocomotionTest, FortyMillisecondsOfLinkDelayStillPasses) {
  for (const char* name : {"station_keeping_P", "velocity_tracking"}) {
    const RunResult r = RunScenario(name, {"link.delay_ms=40"});
    EXPECT_EQ(r.verdict.verdict, "pass") << name << ": " << r.verdict.reason;
    EXPECT_EQ(Metric(r, "watchdog_events"), 0.0) << name;
  }
}

TEST(TelelocomotionTest, WatchdogHoldsTheRobotThroughAnOutageAndTheRunGoesOn) {
  std::string csv;
  const RunResult r = RunScenario("station_keeping_P", {"link.outage_start_s=10", "link.outage_duration_s=0.3"}, &csv);
  EXPECT_EQ(Metric(r, "watchdog_events"), 1.0);
  EXPECT_GT(Metric(r, "watchdog_hold_s"), 0.15);
  EXPECT_LT(Metric(r, "watchdog_hold_s"), 0.35);
  EXPECT_EQ(r.verdict.verdict, "pass") << r.verdict.reason;
  // Drift while the watchdog held: from the log, robot position over the hold.
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  // The watchdog column by name (the log grows columns over time).
  int watchdog_col = -1;
  {
    std::stringstream hs(line);
    std::string name;
    for (int i = 0; std::getline(hs, name, ','); ++i) {
      if (name == "watchdog") watchdog_col = i;
    }
  }
  ASSERT_GE(watchdog_col, 0) << "log.csv has no watchdog column";
  double x0 = NAN, y0 = NAN, worst = 0.0;
  int holding = 0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    const bool hold = v[static_cast<std::size_t>(watchdog_col)] > 0.5;
    if (!hold) continue;
    ++holding;
    if (std::isnan(x0)) {
      x0 = v[1];
      y0 = v[2];
    }
    worst = std::max(worst, std::hypot(v[1] - x0, v[2] - y0));
  }
  EXPECT_GT(holding, 20);
  EXPECT_LT(worst, 0.05);
}

// The moment-feedback button as the controller keeps it: each change received is logged
// with its time; a link gone silent (the watchdog's hold) presses no button, so the state
// holds through it; and on request (MomentFeedbackParams::on_request) nothing is sent while it
// is off, whatever the estimate says.
TEST(TelelocomotionTest, TheFeedbackButtonIsLoggedAndHeldThroughASilentLink) {
  const control::RobotModel model = control::RobotModel::FromUrdfFile(dlmsim::testing::UrdfPath());
  control::ControllerConfig cfg = control::DefaultControllerConfig(model);
  cfg.moment.on_request = true;
  cfg.moment.mode = control::MomentFeedbackMode::kFull;  // M_zR alone gives a moment to send
  control::RobotController ctrl(model, cfg);
  RobotSensors s;
  s.wheel_torque_nm = {0.5, -0.5};
  ctrl.Reset(s);
  HmiSample h;
  Command c;
  HapticFeedback fb;
  double sent_off = 0.0, sent_on = 0.0;
  for (int i = 1; i <= 600; ++i) {
    s.time_s = 0.001 * i;
    if (i <= 300) h.seq = static_cast<std::uint32_t>(i);  // from 0.3 s on the link is silent
    h.u_fb = i >= 100 && i < 450;                         // pressed at 0.1 s; let go at 0.45 s, in the hold: unheard
    ctrl.Update(s, h, &c, &fb);
    (ctrl.status().fb_button ? sent_on : sent_off) += std::abs(fb.moment_z_nm);
  }
  ASSERT_EQ(ctrl.toggle_count(), 1);
  EXPECT_TRUE(ctrl.toggle(0).on);
  EXPECT_NEAR(ctrl.toggle(0).time_s, 0.1, 1e-9);
  EXPECT_TRUE(ctrl.status().watchdog_hold);
  EXPECT_TRUE(ctrl.status().fb_button);
  EXPECT_EQ(sent_off, 0.0);
  EXPECT_GT(sent_on, 0.0);
}

TEST(TelelocomotionTest, RandomOperatorInputsNeverExceedTheHapticLimits) {
  const control::RobotModel model = control::RobotModel::FromUrdfFile(dlmsim::testing::UrdfPath());
  control::RobotController ctrl(model, control::DefaultControllerConfig(model));
  hmi::OperatorPendulum hmi(dlmsim::testing::ModelDir() + "/hmi.xml", hmi::HmiLimits{});
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RobotSensors s;
  ctrl.Reset(s);
  for (int i = 0; i < 200; ++i) {
    HmiSample h;
    h.seq = static_cast<std::uint32_t>(i + 1);
    h.theta_h_rad = 2.0 * u(rng);
    h.dtheta_h_rad_s = 50.0 * u(rng);
    h.phi_h_rad = 2.0 * u(rng);
    h.u_s = u(rng) > 0 ? Mode::kD : Mode::kP;
    h.u_y = u(rng) > 0 ? Mode::kD : Mode::kP;
    s.time_s = 0.001 * i;
    s.pitch_rad = 1.5 * u(rng);
    s.pitch_rate_rad_s = 40.0 * u(rng);
    Command c;
    HapticFeedback fb;
    ctrl.Update(s, h, &c, &fb);
    EXPECT_LE(std::abs(fb.force_x_n), 400.0);
    EXPECT_LE(std::abs(fb.moment_z_nm), 20.0);
    // The HMI saturates whatever it is sent.
    fb.force_x_n = 1e4 * u(rng);
    fb.moment_z_nm = i % 7 == 0 ? std::nan("") : 1e3 * u(rng);
    hmi.Step(0.0, 0.0, fb);
    EXPECT_LE(std::abs(hmi.applied_force_n()), 400.0);
    EXPECT_LE(std::abs(hmi.applied_moment_nm()), 20.0);
    EXPECT_TRUE(std::isfinite(hmi.applied_moment_nm()));
  }
}

}  // namespace
}  // namespace dlmsim::sim
