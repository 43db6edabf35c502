// The run list of a batch: expansion of batch files (grid x seeds, runs entries, set), stable
// readable run ids, strict file:line:key errors, and round-robin shards.
#include "batch/plan.h"

#include <stdlib.h>

#include <filesystem>
#include <regex>
#include <set>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "batch_test_util.h"
#include "core/error.h"
#include "scratch_dir.h"

namespace dlmsim::batch {
namespace {

using batch_test::kStationKeeping;
using batch_test::WriteText;
using ::testing::HasSubstr;
using ::testing::StartsWith;

class PlanTest : public ::testing::Test {
 protected:
  std::string File(const std::string& name, const std::string& text) { return scratch_.Write(name, text); }
  // The InputError message ExpandPlan throws for `text`, or "" when it accepts it.
  std::string ErrorOf(const std::string& text) {
    const std::string path = File("bad.yaml", text);
    try {
      ExpandPlan({path}, {});
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  dlmsim::testing::ScratchDir scratch_{"plan_test"};
  const std::string dir_ = scratch_.path();
};

TEST_F(PlanTest, ExpandsGridTimesSeedsInOrder) {
  const std::string path = File("sweep.yaml", "name: sweep\nscenarios: [" + kStationKeeping +
                                                  "]\n"
                                                  "set: {duration_s: 2, disturbance.push.t_s: 1}\n"
                                                  "grid:\n"
                                                  "  world.box.mass_kg: [5, 10.5]\n"
                                                  "  world:\n"
                                                  "    box: {friction: [0.2, 0.35, 0.5]}\n"
                                                  "seeds: 4\n"
                                                  "group_by: world.box.mass_kg\n");
  const Plan plan = ExpandPlan({path}, {"link.loss=0.1"});
  EXPECT_EQ(plan.name, "sweep");
  ASSERT_EQ(plan.runs.size(), 2u * 3u * 4u);
  const std::regex id_re("station_keeping-[0-9]{4}-[0-9a-f]{8}");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const RunSpec& r = plan.runs[i];
    EXPECT_EQ(r.index, static_cast<int>(i));
    EXPECT_TRUE(std::regex_match(r.id, id_re)) << r.id;
    ids.insert(r.id);
    ASSERT_EQ(r.overrides.size(), 6u);
    EXPECT_EQ(r.overrides[0], "duration_s=2");
    EXPECT_EQ(r.overrides[1], "disturbance.push.t_s=1");
    EXPECT_EQ(r.overrides[5], "link.loss=0.1");  // the command line's --set comes last
  }
  EXPECT_EQ(ids.size(), plan.runs.size());
  // The last grid key varies fastest, seeds fastest of all.
  EXPECT_EQ(plan.runs[0].overrides[2], "world.box.mass_kg=5");
  EXPECT_EQ(plan.runs[0].overrides[3], "world.box.friction=0.2");
  EXPECT_EQ(plan.runs[0].overrides[4], "seed=1");
  EXPECT_EQ(plan.runs[3].overrides[4], "seed=4");
  EXPECT_EQ(plan.runs[4].overrides[3], "world.box.friction=0.35");
  EXPECT_EQ(plan.runs[12].overrides[2], "world.box.mass_kg=10.5");
  ASSERT_EQ(plan.runs[12].group.size(), 1u);
  EXPECT_EQ(plan.runs[12].group[0].first, "world.box.mass_kg");
  EXPECT_EQ(plan.runs[12].group[0].second, "10.5");
  // Stable: the same inputs give the same ids.
  const Plan again = ExpandPlan({path}, {"link.loss=0.1"});
  for (std::size_t i = 0; i < plan.runs.size(); ++i) EXPECT_EQ(plan.runs[i].id, again.runs[i].id);
  // Different overrides, different hash.
  const Plan other = ExpandPlan({path}, {"link.loss=0.2"});
  EXPECT_NE(plan.runs[0].id, other.runs[0].id);
  EXPECT_EQ(plan.runs[0].id.substr(0, 21), other.runs[0].id.substr(0, 21));
}

TEST_F(PlanTest, RunsEntriesAndPlainScenarios) {
  const std::string path = File("runs.yaml", "scenarios: [" + kStationKeeping +
                                                 "]\n"
                                                 "runs:\n"
                                                 "  - set: {feedback.moment_gain: 0}\n"
                                                 "  - scenario: " +
                                                 kStationKeeping +
                                                 "\n"
                                                 "    set: {world.box.pose: [1, 2, 3]}\n");
  const Plan plan = ExpandPlan({kStationKeeping, path}, {});
  ASSERT_EQ(plan.runs.size(), 3u);
  EXPECT_TRUE(plan.runs[0].overrides.empty());
  EXPECT_EQ(plan.runs[1].overrides, std::vector<std::string>{"feedback.moment_gain=0"});
  EXPECT_EQ(plan.runs[2].overrides, std::vector<std::string>{"world.box.pose=[1, 2, 3]"});
  EXPECT_EQ(plan.runs[0].group[0].second, "station_keeping");  // default grouping: the scenario
  EXPECT_EQ(PlanToJson(PlanFromJson(PlanToJson(plan), "plan.json")), PlanToJson(plan));
}

TEST_F(PlanTest, DetectsBatchFiles) {
  EXPECT_FALSE(IsBatchFile(kStationKeeping));
  EXPECT_TRUE(IsBatchFile(File("b.yaml", "scenarios: [" + kStationKeeping + "]\n")));
  EXPECT_TRUE(IsBatchFile(File("g.yaml", "grid: {}\n")));
  EXPECT_FALSE(IsBatchFile(dir_ + "/missing.yaml"));
}

TEST_F(PlanTest, BadBatchFilesNameFileLineAndKey) {
  const std::string sk = "scenarios: [" + kStationKeeping + "]\n";
  const std::string f = dir_ + "/bad.yaml";
  EXPECT_THAT(ErrorOf(sk + "grid:\n  world.box.mass_kg: [5, heavy]\n"),
              StartsWith(f + ":3: world.box.mass_kg: expected a number"));
  EXPECT_THAT(ErrorOf(sk + "gird: {}\n"), StartsWith(f + ":2: gird: unknown key of a batch file"));
  EXPECT_THAT(ErrorOf("scenarios: [nope.yaml]\n"), StartsWith(f + ":1: scenarios: no such scenario file"));
  EXPECT_THAT(ErrorOf(sk + "grid:\n  world.box.mas_kg: [5]\n"),
              StartsWith(f + ":3: grid.world.box.mas_kg: not a scenario key"));
  EXPECT_THAT(ErrorOf(sk + "grid:\n  world.box.mass_kg: 5\n"),
              StartsWith(f + ":3: grid.world.box.mass_kg: expected a non-empty list"));
  EXPECT_THAT(ErrorOf(sk + "group_by: link.loss\n"), StartsWith(f + ":2: group_by: 'link.loss' is not a key"));
  EXPECT_THAT(ErrorOf(sk + "seeds: 0\n"), StartsWith(f + ":2: seeds: expected a count"));
  EXPECT_THAT(ErrorOf(sk + "timeout_s: -1\n"), StartsWith(f + ":2: timeout_s:"));
  EXPECT_THAT(ErrorOf("runs:\n  - set: {duration_s: 2}\n"), StartsWith(f + ":2: runs[0]: no scenario"));
  EXPECT_THAT(ErrorOf(sk + "runs:\n  - foo: 1\n"), StartsWith(f + ":3: runs[0].foo: unknown key"));
  EXPECT_THAT(ErrorOf(sk + "set:\n  duration_s: 2\n  disturbance.push.t_s: 5\n"),
              StartsWith(f + ":4: disturbance.push.t_s: expected a time within duration_s"));
  EXPECT_THAT(ErrorOf(sk + "name: 'a b'\n"), StartsWith(f + ":2: name:"));
  EXPECT_THAT(ErrorOf("scenarios: [" + File("inner.yaml", sk) + "]\n"), HasSubstr("batch files do not nest"));
}

TEST_F(PlanTest, CommandLineOverridesAreChecked) {
  try {
    ExpandPlan({kStationKeeping}, {"nope=1"});
    FAIL() << "accepted an unknown key";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--set nope: unknown key"));
  }
}

TEST_F(PlanTest, ShardsAreRoundRobinBalancedAndDisjoint) {
  std::vector<RunSpec> runs(10);
  for (int i = 0; i < 10; ++i) runs[i].index = i;
  std::set<int> seen;
  std::size_t smallest = 100, largest = 0;
  for (int i = 0; i < 3; ++i) {
    const auto part = SelectShard(runs, ParseShard(std::to_string(i) + "/3"));
    smallest = std::min(smallest, part.size());
    largest = std::max(largest, part.size());
    for (const auto& r : part) {
      EXPECT_EQ(r.index % 3, i);
      EXPECT_TRUE(seen.insert(r.index).second);
    }
  }
  EXPECT_EQ(seen.size(), 10u);
  EXPECT_LE(largest - smallest, 1u);
  for (const std::string bad : {"2/2", "0/0", "a/b", "-1/2", "1", "1/", "/2", "0/2x"}) {
    EXPECT_THROW(ParseShard(bad), InputError) << bad;
  }
}

}  // namespace
}  // namespace dlmsim::batch
