// Closed-loop balance: LQR K_vel holds the robot upright in place with a neutral operator,
// rejects a push, and the same scenario gives a bit-identical log.
#include <cmath>

#include <gtest/gtest.h>

#include "scenario/scenario.h"
#include "sim/run_helpers.h"
#include "sim/simulation.h"
#include "test_paths.h"

namespace dlmsim::sim {
namespace {

scenario::Scenario Load(const std::vector<std::string>& overrides) {
  return scenario::LoadScenario(dlmsim::testing::SourceDir() + "/scenarios/station_keeping.yaml", overrides);
}

using run_helpers::Crit;
using run_helpers::Metric;

TEST(BalanceTest, StationKeepingPassesAndRejectsThePush) {
  Simulation sim(Load({}), DefaultPaths());
  const RunResult r = sim.Run();
  ASSERT_FALSE(r.error) << r.error_reason;
  EXPECT_EQ(r.verdict.verdict, "pass") << r.verdict.reason;
  EXPECT_LT(Metric(r, "max_abs_pitch_rad"), 0.3);
  EXPECT_LT(Crit(r, "drift").value, 0.02);
  EXPECT_LT(Crit(r, "push_recovery").value, 0.05);
  // The push really moved it: recovery is not trivially zero.
  EXPECT_GT(Metric(r, "push_excursion_m"), 0.01);
}

TEST(BalanceTest, WithoutThePushTheRobotStaysWithinMillimetres) {
  Simulation sim(Load({"disturbance.push.t_s=-1", "duration_s=10"}), DefaultPaths());
  const RunResult r = sim.Run();
  ASSERT_FALSE(r.error);
  EXPECT_LT(Metric(r, "final_drift_m"), 0.01);
  EXPECT_LT(Metric(r, "max_abs_pitch_rad"), 0.05);
}

TEST(BalanceTest, AnUnrecoverablePushTopplesItAndTheGraderSaysSo) {
  // 200 N for 0.5 s is far beyond what 7 N·m wheels can catch.
  Simulation sim(Load({"disturbance.push.force_n=[200,0,0]", "disturbance.push.duration_s=0.5", "duration_s=14"}),
                 DefaultPaths());
  const RunResult r = sim.Run();
  EXPECT_EQ(r.verdict.verdict, "fail");
  EXPECT_FALSE(Crit(r, "robot_upright").pass);
  EXPECT_TRUE(sim.controller().status().fallen);
}

TEST(BalanceTest, SameScenarioAndSeedGiveAByteIdenticalLog) {
  Simulation a(Load({"duration_s=12"}), DefaultPaths());
  Simulation b(Load({"duration_s=12"}), DefaultPaths());
  a.Run();
  b.Run();
  const std::string la = a.log().ToCsv(), lb = b.log().ToCsv();
  EXPECT_GT(a.log().rows(), 2000u);
  EXPECT_EQ(la, lb);
  // A different seed may differ only where something random is used (the link here is
  // loss-free), so the same world gives the same log.
}

}  // namespace
}  // namespace dlmsim::sim
