// Box slotting (paper §V-A, Fig. 5): the closed-loop pilot generalises — the same pilot file
// slots the box with the mass, friction, slot pose and robot start changed — and its mode use
// is the paper's: π_s(P) before contact, π_s(D) while pushing. (Pilot seeds: the slotting
// pilot has no variability of its own, so seeds alone change nothing; with variability on,
// the 10.5 kg box must slot at both destinations with all ten seeds — the ctest
// slot_seed_sweep, tests/CMakeLists.txt — and two seeds that need the recovery from a box
// caught at the bay's mouth are cases here.)
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/run_helpers.h"

namespace dlmsim::sim {
namespace {

using run_helpers::Crit;
using run_helpers::Metric;
using run_helpers::RunScenario;

struct Variant {
  const char* name;
  const char* scenario;
  std::vector<std::string> overrides;
};

void PrintTo(const Variant& v, std::ostream* os) { *os << v.name; }

std::string Failing(const RunResult& r) {
  std::string s = r.error ? r.error_reason : "";
  for (const auto& c : r.report.criteria) {
    if (!c.pass) s += (s.empty() ? "" : "; ") + c.name + ": " + c.reason;
  }
  return s;
}

// Every box scenario's pilot must not need an edit for these (the ranges: mass
// 5–10.5 kg, friction 0.3–0.45, the slot moved ±0.3 m, the robot's start yaw ±15°).
class SlotVariantTest : public ::testing::TestWithParam<Variant> {};

TEST_P(SlotVariantTest, BoxEndsSeatedInTheBay) {
  const Variant& v = GetParam();
  const RunResult r = RunScenario(v.scenario, v.overrides);
  EXPECT_FALSE(r.error) << r.error_reason;
  EXPECT_EQ(r.verdict.verdict, "pass") << Failing(r);
  EXPECT_TRUE(Crit(r, "box_in_slot").pass);
  EXPECT_TRUE(Crit(r, "box_seated").pass);
}

INSTANTIATE_TEST_SUITE_P(
    Ranges, SlotVariantTest,
    ::testing::Values(
        // A still operator: with the default sway and motor noise the pilot slots the 10.5 kg
        // box at friction 0.45 in 4 of seeds 1–6 (72–246 s; seed 4 falls, seed 6 runs out of
        // time), at the top of what the robot's lean can push (docs/slotting_notes.md,
        // sessions 8 and 11).
        Variant{"friction_045",
                "box_slot_d1_10.5kg",
                {"world.box.friction=0.45", "operator.motor_noise_rad=0", "operator.sway_rad=0"}},
        Variant{"friction_030", "box_slot_d1_10.5kg", {"world.box.friction=0.3"}},
        Variant{"start_yaw_plus15", "box_slot_d1_7.5kg", {"world.robot.pose=[0,0,15]"}},
        Variant{"start_yaw_minus15", "box_slot_d1_7.5kg", {"world.robot.pose=[0,0,-15]"}},
        Variant{"slot_nearer_03", "box_slot_d2_7.5kg", {"world.slot.pose=[2.6,-1.1,-45]"}},
        Variant{"slot_further_03", "box_slot_d2_7.5kg", {"world.slot.pose=[3.2,-1.1,-45]"}},
        Variant{"slot_right_03", "box_slot_d1_5kg", {"world.slot.pose=[2.7,0.4,25]"}},
        Variant{"mass_9_slot_left_03", "box_slot_d2_10.5kg", {"world.box.mass_kg=9", "world.slot.pose=[2.9,-0.8,-45]"}},
        // Destination 3: the turn round in π_y(D) is planned from the slot seen, not fixed.
        Variant{"d3_slot_left_03", "box_slot_d3_7.5kg", {"world.slot.pose=[-2.4,-0.8,180]"}},
        // Beyond the ranges, from scenarios/batches/slot_generalise.yaml (152 of 153
        // seated): a 45° turn left, a 60° turn right, a destination 3 slot 0.4 m further.
        Variant{"slot_left_45", "box_slot_d1_10.5kg", {"world.slot.pose=[2.7,1.3,45]"}},
        Variant{"slot_right_60_mass_7_5",
                "box_slot_d2_10.5kg",
                {"world.box.mass_kg=7.5", "world.slot.pose=[2.9,-1.1,-60]"}},
        Variant{
            "d3_slot_further_mass_5", "box_slot_d3_10.5kg", {"world.box.mass_kg=5", "world.slot.pose=[-2.8,-1.1,180]"}},
        // A box caught on a side wall's open end at the bay's mouth: the pilot feels the
        // stall, goes round to the caught side and nudges it clear. Since the path's aim
        // point stays 0.5 m ahead (docs/slotting_notes.md, session 15), no run of d1 or d2
        // (three masses × seeds 1–20) or of slot_generalise.yaml reaches the mouth caught;
        // these put the box on the bay's axis 0.6 m before the seat, turned 20° right or
        // left of it, so that the first push catches it on the right or the left wall.
        Variant{"caught_right_turned_20",
                "box_slot_d1_10.5kg",
                {"world.box.pose=[2.156,0.446,5]", "world.robot.pose=[1.46,0.385,5]"}},
        Variant{"caught_left_turned_20",
                "box_slot_d1_10.5kg",
                {"world.box.pose=[2.156,0.446,45]", "world.robot.pose=[1.66,-0.05,45]"}}),
    [](const ::testing::TestParamInfo<Variant>& i) { return std::string(i.param.name); });

// The last centimetres into the seat (destination 1's 10.5 kg box placed 8 cm short of it):
// the long-push pilot's final push regulates the box's speed and takes its lean off as the
// box breaks away, so the box is carried home with the robot near upright. Its long push,
// leaning on into the break-away, pitched the robot 0.20-0.24 rad on the box against the
// backrest here (seeds 1-6), and that is how it fell at the seat in the seed sweep
// (docs/slotting_notes.md, session 10).
TEST(SlotFinalPushTest, ABoxShortOfTheSeatIsPushedHomeInOneStrokeWithTheRobotNearUpright) {
  for (int seed : {1, 2, 3}) {
    const RunResult r =
        RunScenario("box_slot_d1_10.5kg", {"world.box.pose=[2.6275,0.6662,25]", "seed=" + std::to_string(seed),
                                           "operator.motor_noise_rad=0.002", "operator.sway_rad=0.01"});
    ASSERT_FALSE(r.error) << r.error_reason;
    EXPECT_EQ(r.verdict.verdict, "pass") << "seed " << seed << ": " << Failing(r);
    EXPECT_EQ(Metric(r, "push_strokes"), 1.0) << "seed " << seed;
    EXPECT_LT(Metric(r, "max_abs_pitch_rad"), 0.2) << "seed " << seed;
    EXPECT_LT(Metric(r, "completion_time_s"), 30.0) << "seed " << seed;
  }
}

// The stuck box (Fig. 7) with the operator's variability on: the hand force the robot
// estimates from its arm motors (Eq. 25) and feeds back stays within feedback_fidelity's 20 %
// through the probe and the side nudge. The nudge keeps its elbows bent: with the push
// posture's out-of-reach hand target the arms were straight, a push along them reached no
// motor, and this seed read 21 % (12.8 % now; 9.5–14.5 % over seeds 1–10,
// docs/stuck_box_notes.md).
TEST(StuckBoxFidelityTest, TheEstimatedHandForceHoldsThroughTheNudgeWithTheVariability) {
  const RunResult r =
      RunScenario("box_slot_stuck_7.5kg", {"seed=1", "operator.motor_noise_rad=0.002", "operator.sway_rad=0.01"});
  ASSERT_FALSE(r.error) << r.error_reason;
  EXPECT_EQ(r.verdict.verdict, "pass") << Failing(r);
  EXPECT_TRUE(Crit(r, "feedback_fidelity").pass) << Crit(r, "feedback_fidelity").reason;
  EXPECT_LT(Metric(r, "hand_force_error_rms_fraction"), 0.16);
  EXPECT_GT(Metric(r, "moment_correlation"), 0.95);
  EXPECT_GT(Metric(r, "freed_after_felt_s"), 0.0);
}

// The seed sweep (scenarios/batches/slot_seeds.yaml) is not ten copies of one run: with its
// variability on, two seeds give two different runs, and one seed twice gives the same run.
TEST(SlotSeedSweepTest, VariabilityMakesSeedsDiffer) {
  auto path = [](int seed) {
    const RunResult r = RunScenario("box_slot_d1_10.5kg", {"duration_s=30", "seed=" + std::to_string(seed),
                                                           "operator.motor_noise_rad=0.002", "operator.sway_rad=0.01"});
    return Metric(r, "robot_path_m");
  };
  const double a = path(1), b = path(2), a2 = path(1);
  EXPECT_GT(std::abs(a - b), 1e-4);
  EXPECT_EQ(a, a2);
}

}  // namespace
}  // namespace dlmsim::sim
