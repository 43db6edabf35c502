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

TEST(TelelocomotionTest, VelocityModeKeepsStationAndDcmModeDrifts) {
  const RunResult p = RunScenario("station_keeping_P");
  const RunResult d = RunScenario("station_keeping_D");
  ASSERT_FALSE(p.error || d.error);
  EXPECT_EQ(p.verdict.verdict, "pass") << p.verdict.reason;
  EXPECT_LT(Crit(p, "drift").value, 0.05);
  // The paper's reason for P: the same swaying operator drifts the robot away in D.
  EXPECT_GT(Crit(d, "drift").value, 3.0 * Crit(p, "drift").value);
  EXPECT_EQ(d.verdict.verdict, "pass") << "station_keeping_D expects its drift failure: " << d.verdict.reason;
}

TEST(TelelocomotionTest, VelocityTrackingHoldsSpeedAndStopsWhereCommanded) {
  const RunResult r = RunScenario("velocity_tracking");
  EXPECT_EQ(r.verdict.verdict, "pass") << r.verdict.reason;
  EXPECT_LT(Crit(r, "speed_tracking").value, 0.10);
  EXPECT_NEAR(Metric(r, "steady_speed_m_s"), 3.0 * Metric(r, "steady_theta_h_rad"), 0.03);
  EXPECT_GT(Metric(r, "steady_speed_m_s"), 0.2);  // the operator really leaned ~0.1 rad
}

TEST(TelelocomotionTest, TurnInPlaceStopsWithoutAHeadingJumpAndTracksInP) {
  const RunResult r = RunScenario("turn_in_place");
  EXPECT_EQ(r.verdict.verdict, "pass") << r.verdict.reason;
  EXPECT_GE(Crit(r, "turned").value, 360.0);
  EXPECT_LT(Crit(r, "heading_jump").value, 1.0);
  EXPECT_LE(Crit(r, "heading_settles").value, 2.0);
  EXPECT_LT(Crit(r, "yaw_tracking").value, 3.0);
}

TEST(TelelocomotionTest, DcmPushAcceleratesAndTheOperatorFeelsTheWall) {
  const RunResult r = RunScenario("dcm_push");
  EXPECT_EQ(r.verdict.verdict, "pass") << r.verdict.reason;
  EXPECT_GT(Crit(r, "accelerates_with_lean").value, 0.05);
  EXPECT_GE(Crit(r, "feedback_opposes_lean").value, 0.9);
  EXPECT_LE(Metric(r, "peak_haptic_force_n"), 400.0);
}

TEST(TelelocomotionTest, SwitchesAreBumplessAndTheAblationWithoutResetsIsNot) {
  for (const char* name : {"dcm_push", "turn_in_place"}) {
    const RunResult ok = RunScenario(name);
    EXPECT_TRUE(Crit(ok, "bumpless_switches").pass) << name << ": " << Crit(ok, "bumpless_switches").reason;
    EXPECT_GT(ok.switches.size(), 0u) << name;
    const RunResult bad = RunScenario(name, {"controller.apply_switch_resets=false"});
    EXPECT_FALSE(Crit(bad, "bumpless_switches").pass) << name;
    EXPECT_GT(Crit(bad, "bumpless_switches").value, 1.0) << name;
  }
  // The shipped ablation declares that failure and so passes.
  const RunResult ablation = RunScenario("switch_without_reset");
  EXPECT_EQ(ablation.verdict.verdict, "pass") << ablation.verdict.reason;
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
