#include "core/nearest_name.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace dlmsim {
namespace {

TEST(EditDistanceTest, CountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(EditDistance("seed", "seed"), 0u);
  EXPECT_EQ(EditDistance("sed", "seed"), 1u);           // insertion
  EXPECT_EQ(EditDistance("mass_kgg", "mass_kg"), 1u);   // deletion
  EXPECT_EQ(EditDistance("sway_rod", "sway_rad"), 1u);  // substitution
  EXPECT_EQ(EditDistance("gian", "gain"), 1u);          // adjacent swap, one edit
  EXPECT_EQ(EditDistance("", "link"), 4u);
  EXPECT_EQ(EditDistance("pilot", "world"), 5u);  // only the l in common, out of step
  EXPECT_EQ(EditDistance("ab", "ba"), EditDistance("ba", "ab"));
}

TEST(NearestNamesTest, ATypoFindsItsNameAndADifferentWordFindsNone) {
  const std::vector<std::string> keys = {"controller", "duration_s", "link", "pilot", "seed", "task", "world"};
  EXPECT_THAT(NearestNames("sed", keys), ::testing::ElementsAre("seed"));
  EXPECT_THAT(NearestNames("duraton_s", keys), ::testing::ElementsAre("duration_s"));
  EXPECT_TRUE(NearestNames("velocity", keys).empty());
  // Three letters allow one edit: "lnk" is "link", "tsk" is "task", "abc" is nothing.
  EXPECT_THAT(NearestNames("lnk", keys), ::testing::ElementsAre("link"));
  EXPECT_TRUE(NearestNames("abc", keys).empty());
  // The name itself is not a suggestion.
  EXPECT_TRUE(NearestNames("seed", {"seed"}).empty());
}

TEST(DidYouMeanTest, NamesOneOrSeveralEquallyNearNames) {
  EXPECT_EQ(DidYouMean("sed", {"seed", "task"}), "; did you mean 'seed'?");
  EXPECT_EQ(DidYouMean("gait", {"gain", "bait", "wait"}), "; did you mean 'gain', 'bait' or 'wait'?");
  EXPECT_EQ(DidYouMean("velocity", {"seed"}), "");
}

}  // namespace
}  // namespace dlmsim
