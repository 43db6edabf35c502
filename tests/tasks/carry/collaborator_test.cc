// The carry task's collaborator and latches on their own (the closed-loop carry is
// tests/sim/carry_test.cc): a latch closes only when both hands are within capture distance
// of their handles, and where the hands are, so the constraint starts satisfied.
#include "tasks/carry/collaborator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "plant/plant.h"
#include "scenario/scenario.h"
#include "tasks/carry/carry.h"
#include "test_paths.h"
#include "world/scene.h"

namespace dlmsim::tasks::carry {
namespace {

// The carry scene set up as the loop does it for this scenario's task.
world::SceneIndex SetUpCarryScene(const scenario::Scenario& s, plant::Plant* plant) {
  const auto task = s.task_settings->MakeTask(scenario::ContextOf(s));
  return world::SetUpScene(s.world, plant, task.get());
}

// A fresh carry scene for scenario `s`: the plant, its scene indices, its model and data.
struct CarryScene {
  explicit CarryScene(const scenario::Scenario& s)
      : plant(plant::LoadModel(dlmsim::testing::ModelDir() + "/scene_carry.xml"), "scene_carry.xml"),
        w(SetUpCarryScene(s, &plant)),
        m(plant.mutable_model()),
        d(plant.mutable_data()) {}
  plant::Plant plant;
  world::SceneIndex w;
  mjModel* m;
  mjData* d;
};

// Moves the handles (sites in the bar's frame) so that each sits `offset_m` beside its hand
// along world y, then recomputes the kinematics.
void PutHandlesBesideHands(mjModel* m, mjData* d, const world::SceneIndex& w, const plant::RobotIndex& r,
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

TEST(CollaboratorTest, LatchClosesOnlyWithinCaptureDistance) {
  const scenario::Scenario s =
      scenario::LoadScenario("", {"world.scene=carry", "task=hrc_follower", "world.bar.capture_m=0.04"});
  const FollowerSettings& f = *scenario::TaskValues<FollowerSettings>(s);
  for (const double offset : {0.03, 0.05}) {
    CarryScene scene(s);
    auto& [plant, w, m, d] = scene;
    Collaborator carry(m, f.world.bar, f.world.collaborator, w, plant.index());
    // Far away (the robot stands 0.5 m short of the handles): nothing closes.
    carry.Step(m, d, 0.001);
    EXPECT_FALSE(carry.latched());
    EXPECT_EQ(m->eq_active[w.latch_eq[0]] + m->eq_active[w.latch_eq[1]], 0);
    PutHandlesBesideHands(m, d, w, plant.index(), offset);
    EXPECT_EQ(Collaborator::WithinCapture(d, w, plant.index(), 0.04), offset < 0.04);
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
  CarryScene scene(s);
  auto& [plant, w, m, d] = scene;
  Collaborator carry(m, f.world.bar, f.world.collaborator, w, plant.index());
  PutHandlesBesideHands(m, d, w, plant.index(), 0.0);
  m->site_pos[3 * w.bar_handle_site[1] + 0] += 0.1;
  mj_forward(m, d);
  carry.Step(m, d, 0.001);
  EXPECT_FALSE(carry.latched());
}

// The lead trajectory's phases label what the hand does (the grader's windows for Fig. 6B):
// in kTranslate it moves without turning, in kRotate it turns, in kPause it holds still; kNone
// before the latch, while waiting and after the last turn, and always in mode "follow".
TEST(CollaboratorTest, LeadPhasesLabelWhatTheHandDoes) {
  const scenario::Scenario s = scenario::LoadScenario(
      "", {"world.scene=carry", "task=hrc_follower", "world.collaborator.move_s=2", "world.collaborator.pause_s=0.5",
           "world.collaborator.rotate_s=1", "world.collaborator.wait_s=0.5"});
  const FollowerSettings& f = *scenario::TaskValues<FollowerSettings>(s);
  CarryScene scene(s);
  auto& [plant, w, m, d] = scene;
  Collaborator carry(m, f.world.bar, f.world.collaborator, w, plant.index());
  EXPECT_EQ(carry.Phase(0.0), LeadPhase::kNone) << "not latched";
  PutHandlesBesideHands(m, d, w, plant.index(), 0.0);
  carry.Step(m, d, 0.001);
  ASSERT_TRUE(carry.latched());
  // Timetable: forward 0.5–2.5 s, pause, back 3–5, pause, +30° 5.5–6.5, pause, −30° 7–9, pause,
  // back to 0 9.5–10.5 (from the latch at t = 0).
  const double dt = 0.001;
  int moved[4] = {0, 0, 0, 0}, turned[4] = {0, 0, 0, 0}, samples[4] = {0, 0, 0, 0};
  const mjtNum* h = d->mocap_pos + 3 * w.collaborator_mocap;
  const mjtNum* q = d->mocap_quat + 4 * w.collaborator_mocap;
  double last[3] = {h[0], h[1], q[3]};
  for (double t = dt; t < 11.5; t += dt) {
    d->time = t;
    carry.Step(m, d, dt);
    ASSERT_TRUE(carry.latched());
    const auto p = static_cast<int>(carry.Phase(t - 0.5 * dt));  // what the hand did over (t - dt, t]
    ++samples[p];
    if (std::hypot(h[0] - last[0], h[1] - last[1]) > 1e-12) ++moved[p];
    if (std::abs(q[3] - last[2]) > 1e-12) ++turned[p];
    last[0] = h[0];
    last[1] = h[1];
    last[2] = q[3];
  }
  const auto kT = static_cast<int>(LeadPhase::kTranslate), kR = static_cast<int>(LeadPhase::kRotate),
             kP = static_cast<int>(LeadPhase::kPause), kN = static_cast<int>(LeadPhase::kNone);
  EXPECT_NEAR(samples[kT], 4000, 2);  // two moves of 2 s
  EXPECT_NEAR(samples[kR], 4000, 2);  // 1 + 2 + 1 s of turning
  EXPECT_NEAR(samples[kP], 2000, 2);  // four pauses of 0.5 s
  EXPECT_GT(moved[kT], samples[kT] * 9 / 10) << "the hand moves while translating";
  EXPECT_EQ(turned[kT], 0) << "and does not turn";
  EXPECT_GT(turned[kR], samples[kR] * 9 / 10) << "the hand turns while rotating";
  EXPECT_EQ(moved[kP] + turned[kP], 0) << "pauses hold still";
  EXPECT_EQ(moved[kN] + turned[kN], 0) << "waiting and after the end, nothing moves";

  const scenario::Scenario follow = scenario::LoadScenario(
      "", {"world.scene=carry", "task=hrc_follower", "world.collaborator.mode=follow", "world.collaborator.wait_s=0"});
  const FollowerSettings& ff = *scenario::TaskValues<FollowerSettings>(follow);
  Collaborator follower(m, ff.world.bar, ff.world.collaborator, w, plant.index());
  follower.Step(m, d, dt);
  ASSERT_TRUE(follower.latched());
  EXPECT_EQ(follower.Phase(d->time + 1.0), LeadPhase::kNone) << "a collaborator that follows has no script";
}

// A collaborator who resists does so in its window after the latch (grown by after_s for the
// grader), only in mode "follow"; its arm lets go in five time constants of its admittance.
TEST(CollaboratorTest, ResistanceFollowsItsWindowAfterTheLatch) {
  const scenario::Scenario s =
      scenario::LoadScenario("", {"world.scene=carry", "task=hrc_leader", "world.collaborator.mode=follow",
                                  "world.collaborator.resist_at_s=2", "world.collaborator.resist_s=3"});
  const LeaderSettings& f = *scenario::TaskValues<LeaderSettings>(s);
  CarryScene scene(s);
  auto& [plant, w, m, d] = scene;
  Collaborator carry(m, f.world.bar, f.world.collaborator, w, plant.index());
  EXPECT_FALSE(carry.Resisting(3.0)) << "not latched yet";
  PutHandlesBesideHands(m, d, w, plant.index(), 0.0);
  carry.Step(m, d, 0.001);
  ASSERT_TRUE(carry.latched());
  const double t0 = carry.latch_time_s();
  EXPECT_FALSE(carry.Resisting(t0 + 1.99));
  EXPECT_TRUE(carry.Resisting(t0 + 2.0));
  EXPECT_TRUE(carry.Resisting(t0 + 4.99));
  EXPECT_FALSE(carry.Resisting(t0 + 5.0));
  EXPECT_TRUE(carry.Resisting(t0 + 5.5, 1.0));
  // K 300 N/m, D 30 N·s/m, B 25 N·s/m: τ = 0.183 s.
  EXPECT_NEAR(carry.RelaxTime(), 5.0 * (25.0 + 30.0) / 300.0, 1e-12);

  const scenario::Scenario lead = scenario::LoadScenario(
      "", {"world.scene=carry", "task=hrc_leader", "world.collaborator.mode=lead", "world.collaborator.resist_at_s=2"});
  const LeaderSettings& l = *scenario::TaskValues<LeaderSettings>(lead);
  Collaborator leading(m, l.world.bar, l.world.collaborator, w, plant.index());
  leading.Step(m, d, 0.001);
  ASSERT_TRUE(leading.latched());
  EXPECT_FALSE(leading.Resisting(leading.latch_time_s() + 3.0)) << "a collaborator who leads never resists";
}

}  // namespace
}  // namespace dlmsim::tasks::carry
