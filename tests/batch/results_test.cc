// The batch's group table (batch/results.h).
#include "batch/results.h"

#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "batch/plan.h"

namespace dlmsim::batch {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

RunSpec Spec(int index, const std::string& force) {
  RunSpec r;
  r.index = index;
  r.id = "station_keeping-" + std::to_string(index);
  r.scenario = "station_keeping";
  r.group = {{"disturbance.push.force_n", force}};
  return r;
}

RunOutcome Outcome(const std::string& verdict) {
  RunOutcome o;
  o.verdict = verdict;
  return o;
}

// An interrupted batch: the 10 N group ran (one pass, one fail), the 150 N group never did.
TEST(GroupTableTest, AGroupWhoseRunsAllWereSkippedShowsNotRunInsteadOfARate) {
  const std::vector<RunSpec> runs = {Spec(0, "10"), Spec(1, "10"), Spec(2, "150"), Spec(3, "150")};
  const std::vector<RunOutcome> outcomes = {Outcome("pass"), Outcome("fail"), Outcome("skipped"), Outcome("skipped")};
  const std::string table = GroupTable(runs, outcomes);
  const auto line_of = [&](const std::string& label) {
    const auto at = table.find(label);
    return at == std::string::npos ? std::string() : table.substr(at, table.find('\n', at) - at);
  };
  EXPECT_THAT(line_of("disturbance.push.force_n=10 "), HasSubstr("50.0%"));
  EXPECT_THAT(line_of("disturbance.push.force_n=150"), HasSubstr("not run"));
  EXPECT_THAT(line_of("disturbance.push.force_n=150"), Not(HasSubstr("%")));
  // Over the whole batch some runs ran: a rate (1 pass of 4 runs).
  EXPECT_THAT(line_of("all "), HasSubstr("25.0%"));
}

}  // namespace
}  // namespace dlmsim::batch
