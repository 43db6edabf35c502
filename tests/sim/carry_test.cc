// Collaborative carry in closed loop (paper §V-B, Fig. 6): the robot latches onto the bar and
// follows the collaborator compliantly in D/D, pushes and pulls on them when held in P/P,
// and leads them along an arc in P/P. Plus the latch rule on its own: it closes only when
// both hands are within capture distance of their handles.
#include <gtest/gtest.h>

#include <cmath>

#include "plant/plant.h"
#include "scenario/carry.h"
#include "scenario/world.h"
#include "sim/run_helpers.h"

namespace dlmsim::sim {
namespace {

using run_helpers::Crit;
using run_helpers::Metric;

TEST(CarryTest, FollowerInDDFollowsTheCollaboratorWithLittleForce) {
  const RunResult r = run_helpers::RunScenario("hrc_follower");
  ASSERT_FALSE(r.error) << r.error_reason;
  EXPECT_EQ(r.verdict.verdict, "pass") << r.verdict.reason;
  EXPECT_TRUE(Crit(r, "bar_held").pass);
  EXPECT_GE(Crit(r, "base_follows").value, 0.9);  // displacement correlation
  EXPECT_GE(Metric(r, "base_travel_m"), 0.6);     // the base really went the 0.8 m
  EXPECT_LE(Metric(r, "interaction_force_peak_n"), 15.0);
  EXPECT_LE(Metric(r, "interaction_force_rms_n"), 6.0);
  EXPECT_GT(Metric(r, "mode_share_s_D"), 0.5);  // after the latch, π_s(D) and π_A(D)
  EXPECT_GT(Metric(r, "mode_share_a_D"), 0.5);
}

TEST(CarryTest, StiffFollowerPushesAndPullsAtLeastTwiceAsHard) {
  const RunResult dd = run_helpers::RunScenario("hrc_follower");
  const RunResult pp = run_helpers::RunScenario("hrc_follower_stiff");
  ASSERT_FALSE(dd.error) << dd.error_reason;
  ASSERT_FALSE(pp.error) << pp.error_reason;
  EXPECT_TRUE(pp.verdict.expectation_met) << pp.verdict.reason;
  EXPECT_EQ(pp.verdict.verdict, "pass");
  EXPECT_FALSE(Crit(pp, "interaction_force_peak").pass);
  EXPECT_EQ(Metric(pp, "mode_share_s_D"), 0.0);  // P/P throughout
  EXPECT_EQ(Metric(pp, "mode_share_a_D"), 0.0);
  const double peak_dd = Metric(dd, "interaction_force_peak_n"), peak_pp = Metric(pp, "interaction_force_peak_n");
  EXPECT_LE(peak_dd, 0.5 * peak_pp) << "D/D " << peak_dd << " N vs P/P " << peak_pp << " N";
  EXPECT_LE(Metric(dd, "interaction_force_rms_n"), 0.5 * Metric(pp, "interaction_force_rms_n"));
}

TEST(CarryTest, LeaderTakesTheBarAlongTheArc) {
  const RunResult r = run_helpers::RunScenario("hrc_leader");
  ASSERT_FALSE(r.error) << r.error_reason;
  EXPECT_EQ(r.verdict.verdict, "pass") << r.verdict.reason;
  EXPECT_LE(Crit(r, "bar_path_error_rms").value, 0.15);
  EXPECT_GE(Metric(r, "arc_swept_deg"), 60.0);
  EXPECT_LE(Metric(r, "bar_path_error_max_m"), 0.3);
  EXPECT_EQ(Metric(r, "mode_share_s_D"), 0.0);  // led in P/P
  EXPECT_LE(Metric(r, "interaction_force_peak_n"), 15.0);
}

// Moves the handles (sites in the bar's frame) so that each sits `offset_m` beside its hand
// along world y, then recomputes the kinematics.
void PutHandlesBesideHands(mjModel* m, mjData* d, const scenario::WorldIndex& w, const plant::RobotIndex& r,
                           double offset_m) {
  mj_forward(m, d);
  const mjtNum* p = d->xpos + 3 * w.bar_body;
  const mjtNum* rot = d->xmat + 9 * w.bar_body;
  for (int a = 0; a < 2; ++a) {
    const mjtNum* h = d->xpos + 3 * r.hand_body[a];
    const double target[3] = {h[0] - p[0], h[1] + offset_m - p[1], h[2] - p[2]};
    for (int i = 0; i < 3; ++i) {
      m->site_pos[3 * w.bar_handle_site[a] + i] = rot[i] * target[0] + rot[3 + i] * target[1] + rot[6 + i] * target[2];
    }
  }
  mj_forward(m, d);
}

TEST(CarryTest, LatchClosesOnlyWithinCaptureDistance) {
  const scenario::Scenario s =
      scenario::LoadScenario("", {"world.scene=carry", "task=hrc_follower", "world.bar.capture_m=0.04"});
  for (const double offset : {0.03, 0.05}) {
    const Paths paths = DefaultPaths();
    plant::Plant plant(plant::LoadModel(paths.model_dir + "/scene_carry.xml"), "scene_carry.xml");
    scenario::WorldIndex w;
    scenario::SetUpWorld(s, &plant, &w);
    mjModel* m = plant.mutable_model();
    mjData* d = plant.mutable_data();
    scenario::CarryWorld carry(m, s.bar, s.collaborator, w, plant.index());
    // Far away (the robot stands 0.5 m short of the handles): nothing closes.
    carry.Step(m, d, 0.001);
    EXPECT_FALSE(carry.latched());
    EXPECT_EQ(m->eq_active[w.latch_eq[0]] + m->eq_active[w.latch_eq[1]], 0);
    PutHandlesBesideHands(m, d, w, plant.index(), offset);
    EXPECT_EQ(scenario::CarryWorld::WithinCapture(d, w, plant.index(), 0.04), offset < 0.04);
    carry.Step(m, d, 0.001);
    EXPECT_EQ(carry.latched(), offset < 0.04) << "handles " << offset << " m from the hands";
    EXPECT_EQ(m->eq_active[w.latch_eq[0]] == 1 && m->eq_active[w.latch_eq[1]] == 1, offset < 0.04);
    if (carry.latched()) {
      // The grip closes where the hand is: the constraint starts satisfied (no snap).
      mj_forward(m, d);
      double worst = 0.0;
      for (int i = 0; i < d->nefc; ++i) {
        if (d->efc_type[i] == mjCNSTR_EQUALITY) worst = std::max(worst, std::abs(d->efc_pos[i]));
      }
      EXPECT_LT(worst, 1e-9);
    }
  }
  // One hand in reach, the other not: still open.
  const Paths paths = DefaultPaths();
  plant::Plant plant(plant::LoadModel(paths.model_dir + "/scene_carry.xml"), "scene_carry.xml");
  scenario::WorldIndex w;
  scenario::SetUpWorld(s, &plant, &w);
  mjModel* m = plant.mutable_model();
  mjData* d = plant.mutable_data();
  scenario::CarryWorld carry(m, s.bar, s.collaborator, w, plant.index());
  PutHandlesBesideHands(m, d, w, plant.index(), 0.0);
  m->site_pos[3 * w.bar_handle_site[1] + 0] += 0.1;
  mj_forward(m, d);
  carry.Step(m, d, 0.001);
  EXPECT_FALSE(carry.latched());
}

}  // namespace
}  // namespace dlmsim::sim
