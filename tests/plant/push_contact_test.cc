// The hand–box contact at the pushing posture (docs/contact_physics.md): what it takes to slide
// the 10.5 kg box (box–floor friction 0.35) with both hands on its back face, in π_s(D) with
// the lean ramped slowly until the box gives, with and without the pilot's arm lift
// (pilot::ArmLift). Without it the leaning robot carries its hands down the face and they
// press the box into the floor; with it they press up through their friction, at most
// μ_h times the push, and both the push force (the true horizontal force of the hands on the
// box when it gives) and the robot's lean then are lower. With the old hand friction (0.3)
// the same lift is capped lower: the hands slip up the face.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pilot/box_behaviours.h"
#include "pilot/box_plan.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"
#include "test_paths.h"
#include "world/view.h"

namespace dlmsim {
namespace {

constexpr double kBoxWeightN = 10.5 * 9.81;
constexpr double kBoxFriction = 0.35;
// The lift the slotting pilot uses (pilots/box_slot.yaml, lift_m).
constexpr double kLiftM = 0.12;
// The rubber-padded hand's friction on cardboard (docs/contact_physics.md; the model's own
// hand_friction is still the bare hand's 0.3, src/plant/urdf_to_mjcf.h).
constexpr double kRubberHandFriction = 0.7;

// An operator that creeps up to the box in π_s(P) with the hands at the pushing posture,
// then switches to π_s(D) and leans in at a fixed rate (holding the lean against the haptic
// force), lifting with its arms when lift_m > 0.
class LeanRampPilot final : public pilot::Pilot {
 public:
  explicit LeanRampPilot(double lift_m) {
    lift_.lift_m = lift_m;
    lean_.lean_ff_rad = 0.0;
    lean_.k_lean = 0.0;
    lean_.ki_lean = 0.0;
    lean_.ramp_rad_s = 0.01;
    lean_.max_lean_rad = 0.3;
    lean_.min_lean_rad = 0.0;
  }
  void Act(const pilot::Observation& o, pilot::Intent* in) override {
    const double dt = o.time_s - last_t_;
    last_t_ = o.time_s;
    // The hand (a 2.5 cm sphere) touches the face when its centre is 2.5 cm from it.
    if (!pushing_ && pilot::HandGap(o) < 0.03) {
      pushing_ = true;
      lean_.Start(o.time_s);
      lift_.Start();
    }
    in->yaw_rad = 0.0;
    if (pushing_) {
      in->u_s = Mode::kD;
      lean_.Act(o, 0.0, dt, in);
    } else {
      in->lean_rad = 0.04 / 3.0;  // 4 cm/s in π_s(P)
    }
    posture_.Apply(0.0, 0.0, 1.0, in, {}, 0.0, pushing_ ? lift_.Raise(o) : std::array<double, kArms>{});
  }
  double reaction_delay_s() const override { return 0.15; }
  pilot::BalanceParams balance() const override {
    pilot::BalanceParams b;
    b.pitch_omega_n = 6.0;
    return b;
  }
  bool pushing() const { return pushing_; }

 private:
  pilot::PushPosture posture_{0.30, 0.55, -0.09};
  pilot::PushLean lean_;
  pilot::ArmLift lift_;
  bool pushing_ = false;
  double last_t_ = 0.0;
};

struct Breakaway {
  bool slid = false;
  double push_n = 0.0;     // horizontal force of the hands on the box along the push (+x) when it gave
  double lift_n = 0.0;     // their upward force on it then
  double pitch_rad = 0.0;  // the robot's true lean then
};

// The true force of the robot on the box (world frame, N), from MuJoCo's contacts.
void RobotForceOnBox(const mjModel* m, const mjData* d, int box_body, int robot_root, double f[3]) {
  f[0] = f[1] = f[2] = 0.0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
    const bool robot1 = m->body_rootid[b1] == robot_root, robot2 = m->body_rootid[b2] == robot_root;
    if (!((b1 == box_body && robot2) || (b2 == box_body && robot1))) continue;
    mjtNum local[6];
    mj_contactForce(m, d, i, local);
    // The force acts on geom2 along +normal: on the box it is +f when the box is geom2.
    const double sign = b2 == box_body ? 1.0 : -1.0;
    for (int k = 0; k < 3; ++k) {
      f[k] += sign * (c.frame[k] * local[0] + c.frame[3 + k] * local[1] + c.frame[6 + k] * local[2]);
    }
  }
}

// hand_friction < 0: the model's own (models/satyrr.urdf through src/plant/urdf_to_mjcf.h);
// otherwise set with the scenario key world.robot.hand_friction.
Breakaway PushUntilItGives(double lift_m, double hand_friction = -1.0) {
  std::vector<std::string> overrides = {"world.box.friction=" + std::to_string(kBoxFriction), "duration_s=40"};
  if (hand_friction > 0.0) overrides.push_back("world.robot.hand_friction=" + std::to_string(hand_friction));
  const scenario::Scenario s =
      scenario::LoadScenario(testing::SourceDir() + "/scenarios/box_slot_d1_10.5kg.yaml", overrides);
  LeanRampPilot pilot(lift_m);
  sim::SimOptions opt;
  opt.pilot = &pilot;
  sim::Simulation sim(s, sim::DefaultPaths(), opt);
  const plant::RobotIndex& robot = sim.plant().index();
  const mjModel* m = sim.plant().model();
  const mjData* d = sim.plant().data();
  const int box_body = mj_name2id(m, mjOBJ_BODY, "box");
  const int box_dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "box_root")];
  // The force the box is held back by when it gives: the mean over the last 0.2 s before it
  // slides (the contact chatters at the physics rate). Sliding, not creeping: MuJoCo's soft
  // friction lets a held box creep at < 1 mm/s.
  constexpr int kWindow = 200;
  double fx[kWindow] = {}, fz[kWindow] = {};
  long n = 0;
  double sliding_s = 0.0;
  Breakaway b;
  while (sim.time_s() < s.duration_s && !b.slid) {
    sim.Step();
    if (!pilot.pushing()) continue;
    double f[3];
    RobotForceOnBox(m, d, box_body, robot.root_body, f);
    fx[n % kWindow] = f[0];
    fz[n % kWindow] = f[2];
    ++n;
    const double* v = d->qvel + box_dof;
    sliding_s = std::hypot(v[0], v[1]) > 0.01 ? sliding_s + m->opt.timestep : 0.0;
    if (sliding_s < 0.05) continue;
    b.slid = true;
    const long k = std::min<long>(n, kWindow);
    for (long i = 0; i < k; ++i) {
      b.push_n += fx[i] / static_cast<double>(k);
      b.lift_n += fz[i] / static_cast<double>(k);
    }
    b.pitch_rad = world::RobotTruePose(d, robot).pitch_rad;
  }
  return b;
}

std::string Describe(const char* what, const Breakaway& b) {
  return std::string(what) + ": push " + std::to_string(b.push_n) + " N, lift " + std::to_string(b.lift_n) +
         " N, lean " + std::to_string(b.pitch_rad) + " rad";
}

// The hands' friction of every geom on the hand bodies (they have one collision geom each).
std::vector<double> HandFrictions(const std::vector<std::string>& overrides) {
  const scenario::Scenario s =
      scenario::LoadScenario(testing::SourceDir() + "/scenarios/box_slot_d1_10.5kg.yaml", overrides);
  sim::Simulation sim(s, sim::DefaultPaths());
  const mjModel* m = sim.plant().model();
  std::vector<double> mu;
  for (int g = 0; g < m->ngeom; ++g) {
    for (const int hand : sim.plant().index().hand_body) {
      if (m->geom_bodyid[g] == hand && m->geom_contype[g] != 0) mu.push_back(m->geom_friction[3 * g]);
    }
  }
  return mu;
}

TEST(PushContactTest, TheHandFrictionKeySetsBothHandsAndUnsetKeepsTheModels) {
  const std::vector<double> own = HandFrictions({});
  const std::vector<double> rubber =
      HandFrictions({"world.robot.hand_friction=" + std::to_string(kRubberHandFriction)});
  ASSERT_EQ(own.size(), 2u);
  ASSERT_EQ(rubber.size(), 2u);
  for (const double mu : own) EXPECT_DOUBLE_EQ(mu, 0.3);  // src/plant/urdf_to_mjcf.h hand_friction
  for (const double mu : rubber) EXPECT_DOUBLE_EQ(mu, kRubberHandFriction);
}

TEST(PushContactTest, TheArmLiftLowersThePushForceAndTheLeanToSlideTheBox) {
  const Breakaway flat = PushUntilItGives(0.0, kRubberHandFriction);
  const Breakaway lift = PushUntilItGives(kLiftM, kRubberHandFriction);
  ASSERT_TRUE(flat.slid);
  ASSERT_TRUE(lift.slid);
  const std::string both = Describe("without the lift", flat) + "; " + Describe("with it", lift);
  // Without the lift the hands press the box down, so the push needs more than its floor
  // friction μ_b·m·g = 36 N (Coulomb: μ_b·(m·g + press)).
  EXPECT_LT(flat.lift_n, -2.0) << both;
  EXPECT_NEAR(flat.push_n, kBoxFriction * (kBoxWeightN - flat.lift_n), 2.0) << both;
  // With it the hands lift the box through their friction: never more than μ_h (0.7) times
  // the push, nor than the bound μ_h·μ_b·m·g / (1 + μ_h·μ_b) = 20 N.
  EXPECT_GT(lift.lift_n, 8.0) << both;
  EXPECT_LE(lift.lift_n, 0.7 * lift.push_n + 0.5) << both;
  EXPECT_LE(lift.lift_n, 0.7 * kBoxFriction * kBoxWeightN / (1.0 + 0.7 * kBoxFriction) + 0.5) << both;
  EXPECT_NEAR(lift.push_n, kBoxFriction * (kBoxWeightN - lift.lift_n), 2.0) << both;
  // The claim: both at least 15 % lower with the lift.
  EXPECT_LE(lift.push_n, 0.85 * flat.push_n) << both;
  EXPECT_LE(lift.pitch_rad, 0.85 * flat.pitch_rad) << both;
}

TEST(PushContactTest, WithTheOldHandFrictionTheLiftIsCappedLower) {
  // μ_h 0.3 holds at most 0.3 × the push up: the same lift's arm force exceeds it and the
  // hands slip up the face, lifting ≈ 10 N where the rubber hand lifts ≈ 15 N.
  const Breakaway rubber = PushUntilItGives(kLiftM, kRubberHandFriction);
  const Breakaway old = PushUntilItGives(kLiftM, 0.3);
  ASSERT_TRUE(rubber.slid);
  ASSERT_TRUE(old.slid);
  const std::string both = Describe("hand friction 0.7", rubber) + "; " + Describe("0.3", old);
  EXPECT_LE(old.lift_n, 0.3 * old.push_n + 0.5) << both;
  EXPECT_GT(rubber.lift_n, old.lift_n + 3.0) << both;
  EXPECT_LT(rubber.push_n, old.push_n - 1.0) << both;
}

}  // namespace
}  // namespace dlmsim
