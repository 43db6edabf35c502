// Divergence and simulator trouble end a run as an error naming the time and the cause, and
// the run still writes its summary and log (exit 3 from the command line).
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scenario/scenario.h"
#include "scratch_dir.h"
#include "sim/simulation.h"
#include "test_paths.h"

namespace dlmsim::sim {
namespace {

using ::testing::HasSubstr;

RunResult RunWith(const std::vector<std::string>& overrides) {
  std::vector<std::string> o = {"duration_s=4", "disturbance.push.t_s=1"};
  o.insert(o.end(), overrides.begin(), overrides.end());
  Simulation sim(scenario::LoadScenario(dlmsim::testing::SourceDir() + "/scenarios/station_keeping.yaml", o),
                 DefaultPaths());
  return sim.Run();
}

TEST(FaultTest, AHugeKickIsABadAccelerationAtItsTime) {
  const RunResult r = RunWith({"debug.kick_at_s=2", "debug.kick_rad_s=1e6"});
  ASSERT_TRUE(r.error);
  EXPECT_THAT(r.error_reason, HasSubstr("mjWARN_BADQACC"));
  EXPECT_THAT(r.error_reason, HasSubstr("t = 2.00"));
  EXPECT_NEAR(r.sim_time_s, 2.0, 0.01);
}

TEST(FaultTest, ARunawaySpeedIsCaughtBeforeMujocoComplains) {
  const RunResult r = RunWith({"debug.kick_at_s=1.5", "debug.kick_rad_s=5000"});
  ASSERT_TRUE(r.error);
  EXPECT_THAT(r.error_reason, HasSubstr("runaway"));
  EXPECT_THAT(r.error_reason, HasSubstr("t = 1.50"));
}

TEST(FaultTest, AFullContactBufferIsAnError) {
  const RunResult r = RunWith({"debug.nconmax=1"});
  ASSERT_TRUE(r.error);
  EXPECT_THAT(r.error_reason, HasSubstr("mjWARN_CONTACTFULL"));
}

TEST(FaultTest, AHealthyRunIsNotAnError) {
  const RunResult r = RunWith({});
  EXPECT_FALSE(r.error) << r.error_reason;
}

TEST(FaultTest, TheCommandLineExitsThreeAndStillWritesItsSummaryAndLog) {
  const dlmsim::testing::ScratchDir scratch("fault_cli");
  const std::string out = scratch / "run";
  std::ostringstream c;
  c << "'" << dlmsim::testing::Binary() << "' run '" << dlmsim::testing::SourceDir()
    << "/scenarios/station_keeping.yaml' --quiet --out '" << out
    << "' --set duration_s=4 --set disturbance.push.t_s=1 --set debug.kick_at_s=2 --set debug.kick_rad_s=1e6"
    << " 2>/dev/null";
  const std::string cmd = c.str();
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  std::ifstream in(out + "/summary.json");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_THAT(ss.str(), HasSubstr("\"verdict\": \"error\""));
  EXPECT_THAT(ss.str(), HasSubstr("mjWARN_BADQACC"));
  EXPECT_TRUE(std::filesystem::exists(out + "/log.csv"));
  EXPECT_GT(std::filesystem::file_size(out + "/log.csv"), 1000u);
}

}  // namespace
}  // namespace dlmsim::sim
