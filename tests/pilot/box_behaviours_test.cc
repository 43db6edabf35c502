// The slotting pilot's building blocks: the operator's own arm IK, the geometry it reads off
// the view (box in the slot frame, path heading, hand gap and offset) and the box
// behaviours' closed-loop responses on synthetic observations.
#include <cmath>
#include <numbers>
#include <random>
#include <tuple>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "control/arm_ik.h"
#include "control/robot_model.h"
#include "core/error.h"
#include "pilot/arm_pose.h"
#include "pilot/behaviours.h"
#include "pilot/box_behaviours.h"
#include "pilot/box_plan.h"

namespace dlmsim::pilot {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(ArmPoseTest, AnglesPutTheHandOnTargetWithinReach) {
  const HumanArm arm;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> fwd(0.05, 0.35), out(-0.1, 0.1), down(0.25, 0.5);
  for (int i = 0; i < 200; ++i) {
    const HandTarget t{fwd(rng), out(rng), down(rng)};
    if (std::hypot(t.forward_m, t.outward_m, t.down_m) > 0.57) continue;
    if (std::abs(std::atan2(t.outward_m, t.forward_m)) > 0.6) continue;  // beyond the yaw range
    for (int side = 0; side < kArms; ++side) {
      const HandTarget got = HandFor(arm, side, ArmAnglesFor(arm, side, t));
      EXPECT_NEAR(got.forward_m, t.forward_m, 1e-9);
      EXPECT_NEAR(got.outward_m, t.outward_m, 1e-9);
      EXPECT_NEAR(got.down_m, t.down_m, 1e-9);
    }
  }
}

TEST(ArmPoseTest, OutOfReachStraightensTowardTheTarget) {
  const HumanArm arm;
  const HandTarget far{1.0, 0.0, 1.0};
  const HandTarget got = HandFor(arm, 0, ArmAnglesFor(arm, 0, far));
  EXPECT_NEAR(std::hypot(got.forward_m, got.down_m), arm.upper_arm_m + arm.forearm_m, 1e-6);
  EXPECT_NEAR(std::atan2(got.forward_m, got.down_m), kPi / 4.0, 1e-6);
}

TEST(ArmPoseTest, MirrorTargetsGiveMirrorRobotHands) {
  // Through the controller's IK_H→R: the same (forward, outward, down) on both arms puts the
  // robot's hands at mirror-image points of its torso frame.
  const auto model = control::RobotModel::FromUrdfFile(DLMSIM_URDF_PATH);
  const HumanArm human;
  for (const double spread : {-0.06, 0.0, 0.04}) {
    Eigen::Vector3d hand[kArms];
    for (int side = 0; side < kArms; ++side) {
      const auto q = ArmAnglesFor(HumanArm{}, side, HandTarget{0.28, spread, 0.45});
      control::ArmIkResult r;
      control::HumanToRobotArmIk(model, human, side, control::ArmVector{q[0], q[1], q[2], q[3]}, &r);
      EXPECT_FALSE(r.joint_clamped) << "spread " << spread;
      hand[side] = model.HandPosition(side, r.q_rad);
    }
    EXPECT_NEAR(hand[0].x(), hand[1].x(), 1e-9);
    EXPECT_NEAR(hand[0].y(), -hand[1].y(), 1e-9);
    EXPECT_NEAR(hand[0].z(), hand[1].z(), 1e-9);
  }
}

// A box 0.40 × 0.30 at (bx, by, yaw), the slot at (2.5, 0.7, 25°), hands at the given points.
Observation View(double bx, double by, double byaw, double hand_x = 0.0, double hand_y = 0.0) {
  Observation o;
  o.box = {bx, by, byaw};
  o.box_half_x_m = 0.2;
  o.box_half_y_m = 0.15;
  o.slot = {2.5, 0.7, 25.0 * kPi / 180.0};
  o.hand_m[0] = {hand_x, hand_y + 0.1, 0.25};
  o.hand_m[1] = {hand_x, hand_y - 0.1, 0.25};
  return o;
}

TEST(BoxPlanTest, BoxInSlotFrame) {
  const Observation seated = View(2.5, 0.7, 25.0 * kPi / 180.0);
  const SlotView s = BoxInSlotFrame(seated);
  EXPECT_NEAR(s.along_m, 0.0, 1e-12);
  EXPECT_NEAR(s.lateral_m, 0.0, 1e-12);
  EXPECT_NEAR(s.yaw_err_rad, 0.0, 1e-12);
  EXPECT_TRUE(SeenSeated(seated, 0.03, 0.15));
  // One metre back along the slot axis, 0.2 m to its left, heading turned half round (the
  // box is symmetric, so that is the same push heading).
  const double a = 25.0 * kPi / 180.0;
  const Observation back = View(2.5 - std::cos(a) - 0.2 * std::sin(a), 0.7 - std::sin(a) + 0.2 * std::cos(a), a + kPi);
  const SlotView b = BoxInSlotFrame(back);
  EXPECT_NEAR(b.along_m, -1.0, 1e-9);
  EXPECT_NEAR(b.lateral_m, 0.2, 1e-9);
  EXPECT_NEAR(b.yaw_err_rad, 0.0, 1e-9);
  EXPECT_FALSE(SeenSeated(back, 0.03, 0.15));
  // Pure pursuit: left of the axis, head right of the slot's heading by atan(0.2 / 0.8).
  EXPECT_NEAR(PathHeading(back, 0.8), a - std::atan2(0.2, 0.8), 1e-9);
}

TEST(BoxPlanTest, HandGapAndOffsetOnThePushedFace) {
  // Box at the origin facing +x toward a slot far ahead: the pushed face is x = −0.2.
  Observation o = View(0.0, 0.0, 0.0, -0.3, 0.05);
  o.slot = {3.0, 0.0, 0.0};
  EXPECT_NEAR(HandGap(o), 0.1, 1e-12);
  EXPECT_NEAR(HandOffset(o), 0.05, 1e-12);
  o.hand_m[1][0] = -0.18;  // one hand pressing into the face
  EXPECT_NEAR(HandGap(o), -0.02, 1e-12);
}

TEST(BoxPlanTest, AHandBesideTheBoxIsAsFarAsItsFootprintNotThePlane) {
  // Destination 3: the box beside the robot, pushed toward −x into a slot behind it, so its
  // pushed face's plane (x = 0) passes through the robot. Hands beside the box are its
  // footprint's distance off (0.815 m to the nearer corner), not touching the plane.
  Observation o = View(-0.2, -1.1, 0.0);
  o.slot = {-2.4, -1.1, kPi};
  o.hand_m[0] = {0.0, 0.135, 0.25};
  o.hand_m[1] = {0.0, -0.135, 0.25};
  EXPECT_NEAR(HandGap(o), 1.1 - 0.15 - 0.135, 1e-12);
  // A hand slid round a corner (5 cm past the face's edge) and 2 cm past the plane still
  // presses on it, as a hand square on the face does.
  o.hand_m[0] = {-0.02, -1.1 + 0.2, 0.25};
  EXPECT_NEAR(HandGap(o), -0.02, 1e-12);
  o.hand_m[0] = {0.03, -1.1, 0.25};
  EXPECT_NEAR(HandGap(o), 0.03, 1e-12);
  // Beyond the box's far side it is in front of the box, not pressing: 5 cm from its face.
  o.hand_m[0] = {-0.45, -1.1, 0.25};
  EXPECT_NEAR(HandGap(o), 0.05, 1e-12);
}

TEST(BoxPlanTest, SideFacesForANudge) {
  // Box at the origin facing +x: pushing its right side (y = −0.15) drives it left (+y),
  // its left side right; the nearer hand's gap is measured to that face's plane.
  Observation o = View(0.0, 0.0, 0.0, 0.0, -0.35);
  o.slot = {3.0, 0.0, 0.0};
  EXPECT_NEAR(FaceHeading(o, BoxFace::kBack), 0.0, 1e-12);
  EXPECT_NEAR(FaceHeading(o, BoxFace::kRight), 0.5 * kPi, 1e-12);
  EXPECT_NEAR(FaceHeading(o, BoxFace::kLeft), -0.5 * kPi, 1e-12);
  EXPECT_DOUBLE_EQ(FaceDepth(o, BoxFace::kRight), 0.15);
  EXPECT_DOUBLE_EQ(FaceDepth(o, BoxFace::kBack), 0.2);
  // Hands at y = −0.25 and −0.45: the nearer is 0.10 m off the right face.
  EXPECT_NEAR(FaceGap(o, BoxFace::kRight), 0.10, 1e-12);
  EXPECT_EQ(BoxFaceNamed("left"), BoxFace::kLeft);
  EXPECT_EQ(BoxFaceNamed("back"), BoxFace::kBack);
}

TEST(BoxPlanTest, ClearanceFromWhicheverFaceIsNearest) {
  // Box at the origin facing +x, hands beside its right face (y = −0.15) after a nudge: the
  // pushed face's plane (x = −0.2) is behind the hands, so HandGap stays negative however
  // far the robot backs away sideways; the clearance is the distance to the right face.
  Observation o = View(0.0, 0.0, 0.0, 0.0, -0.35);
  o.slot = {3.0, 0.0, 0.0};
  o.hand_m[0] = {0.05, -0.25, 0.3};
  o.hand_m[1] = {-0.05, -0.45, 0.3};
  EXPECT_LT(HandGap(o), 0.0);
  EXPECT_NEAR(HandClearance(o), 0.10, 1e-12);
  // Off a corner: the distance to the corner. Turned 90°, the same hands face its back.
  o.hand_m[0] = {-0.23, -0.19, 0.3};
  EXPECT_NEAR(HandClearance(o), 0.05, 1e-12);
  o.box.yaw_rad = 0.5 * kPi;
  o.hand_m[0] = {0.05, -0.25, 0.3};
  EXPECT_NEAR(HandClearance(o), 0.05, 1e-9);
  o.hand_m[0] = {0.0, 0.1, 0.3};  // over the footprint
  EXPECT_DOUBLE_EQ(HandClearance(o), 0.0);
}

TEST(BoxPlanTest, CaughtAtTheBaysMouth) {
  // Slot at the origin facing +x: the bay is 0.38 m wide, its mouth 0.22 m before the seat.
  // A box centred on the axis with its front face at the mouth touches neither wall's end
  // (4 cm each side); shifted 0.2 m right, its front face presses on the right wall's end.
  Observation o = View(-0.42, 0.0, 0.0);
  o.slot = {0.0, 0.0, 0.0};
  const BayView bay;
  EXPECT_NEAR(CaughtAtMouth(o, bay, 1, 0.0), -0.04, 1e-12);
  EXPECT_NEAR(CaughtAtMouth(o, bay, -1, 0.0), -0.04, 1e-12);
  o.box.y_m = -0.2;
  EXPECT_NEAR(CaughtAtMouth(o, bay, -1, 0.0), 0.0, 1e-12);
  EXPECT_LT(CaughtAtMouth(o, bay, 1, 0.0), -0.2);
  // Turned 28° left on the axis, its front-left corner runs into the left wall's end.
  o.box = {-0.35, 0.0, 28.0 * kPi / 180.0};
  EXPECT_GT(CaughtAtMouth(o, bay, 1, 0.01), 0.0);
  EXPECT_LT(CaughtAtMouth(o, bay, -1, 0.01), 0.0);
  // Seated, or half in and turned with a rear corner at a wall's end: past the mouth.
  o.box = {-0.065, 0.013, -9.0 * kPi / 180.0};
  EXPECT_LT(CaughtAtMouth(o, bay, 1, 0.015), 0.0);
  o.box = {0.0, 0.0, 0.0};
  EXPECT_LT(CaughtAtMouth(o, bay, 1, 0.015), 0.0);
  EXPECT_LT(CaughtAtMouth(o, bay, -1, 0.015), 0.0);
}

std::unique_ptr<Behaviour> Make(const std::string& name, const std::string& params = "{}") {
  return MakeBehaviour(name, YAML::Load(params), "test.yaml", "test.yaml:1", PilotSettings{});
}

TEST(BoxBehaviourTest, ApproachLeansForwardWithArmsOutUntilTheFace) {
  auto b = Make("approach_box", "{arms_s: 0}");
  Observation o = View(0.7, 0.0, 0.0, 0.0, 0.0);
  o.slot = {3.0, 0.0, 0.0};
  b->Start(o);
  Intent in;
  b->Act(o, 0.5, &in);
  EXPECT_GT(in.lean_rad, 0.0);                // drives toward the box (π_s(P): lean = speed)
  for (int side = 0; side < kArms; ++side) {  // arms out: hands well forward of the shoulders
    EXPECT_GT(HandFor(HumanArm{}, side, in.arm_q_rad[side]).forward_m, 0.25);
  }
}

TEST(BoxBehaviourTest, PushLeansHarderWhenTheBoxIsSlowAndShiftsHandsToTurnIt) {
  auto b = Make("push_box");
  // The box heading 0 but the path wants it turned left (slot to the front-left): the
  // hands move right of centre (negative offset) to turn it counter-clockwise.
  Observation o = View(0.7, 0.0, 0.0, 0.48, 0.0);
  o.slot = {2.5, 0.7, 25.0 * kPi / 180.0};
  b->Start(o);
  Intent slow, fast;
  for (int i = 0; i < 500; ++i) {
    o.time_s = 0.001 * i;
    o.box_speed_m_s = 0.0;
    b->Act(o, o.time_s, &slow);
  }
  auto c = Make("push_box");
  c->Start(o);
  for (int i = 0; i < 500; ++i) {
    o.time_s = 0.001 * i;
    o.box_speed_m_s = 0.5;
    c->Act(o, o.time_s, &fast);
  }
  EXPECT_GT(slow.lean_rad, fast.lean_rad + 0.05);
  // Left arm's shoulder yaw more inward (more negative), right arm's more outward than the
  // centred posture: both hands have moved toward −y.
  Intent centred;
  PushPosture{}.Apply(0.0, 0.0, 1.0, &centred);
  EXPECT_LT(slow.arm_q_rad[0][0], centred.arm_q_rad[0][0] - 0.01);
  EXPECT_LT(slow.arm_q_rad[1][0], centred.arm_q_rad[1][0] - 0.01);
}

TEST(BoxBehaviourTest, LiftRaisesTheHandsThenLowersThem) {
  auto b = Make("lift_box", "{lift_m: 0.1, ramp_s: 0.2, hold_s: 0.5}");
  Observation o = View(0.7, 0.0, 0.0);
  b->Start(o);
  Intent before, top, after;
  b->Act(o, 0.0, &before);
  b->Act(o, 0.4, &top);
  b->Act(o, 1.0, &after);
  const HandTarget h0 = HandFor(HumanArm{}, 0, before.arm_q_rad[0]);
  const HandTarget h1 = HandFor(HumanArm{}, 0, top.arm_q_rad[0]);
  const HandTarget h2 = HandFor(HumanArm{}, 0, after.arm_q_rad[0]);
  EXPECT_NEAR(h0.down_m - h1.down_m, 0.1, 1e-6);
  EXPECT_NEAR(h2.down_m, h0.down_m, 1e-6);
}

// Starts behaviour `b` on `o` and acts every 1 ms for `seconds` (the world held still).
Intent ActFor(Behaviour* b, Observation* o, double seconds) {
  b->Start(*o);
  Intent in;
  for (int i = 0; i <= static_cast<int>(std::lround(seconds * 1000.0)); ++i) {
    o->time_s = 0.001 * i;
    b->Act(*o, o->time_s, &in);
  }
  return in;
}

// One more 1 ms step of a started behaviour, on what it sees now.
void ActNext(Behaviour* b, Observation* o, Intent* in) {
  o->time_s += 0.001;
  b->Act(*o, o->time_s, in);
}

TEST(BoxBehaviourTest, ProbeReachesOneHandFurtherIntoTheFace) {
  // The probe's right hand goes further forward than its left; the lean is held (the target
  // adapts upward while the body, here never moving, lags it).
  auto b = Make("probe_push", "{hand: right, reach_m: 0.12, ramp_s: 0.5, lean_rad: 0.06}");
  Observation o = View(0.7, 0.0, 0.0);
  const Intent in = ActFor(b.get(), &o, 1.0);
  const HumanArm arm;
  const HandTarget l = HandFor(arm, 0, in.arm_q_rad[0]), r = HandFor(arm, 1, in.arm_q_rad[1]);
  EXPECT_GT(r.forward_m - l.forward_m, 0.05);
  EXPECT_GE(in.lean_rad, 0.06 - 1e-9);
}

TEST(BoxBehaviourTest, ProbeStartsFromTheArmsTheLastPhaseLeftAndReachesItsOwnPostureOverItsRamp) {
  // The last phase (a lifted push) left the arms elsewhere: at the probe's first step they
  // are still there — dropped at once, the hands slide down the face and a robot leaning on
  // the box falls onto it — and after ramp_s they are the probe's own posture.
  auto b = Make("probe_push", "{hand: right, reach_m: 0.12, ramp_s: 0.5, lean_rad: 0.06}");
  Observation o = View(0.7, 0.0, 0.0);
  const Intent own = ActFor(b.get(), &o, 1.0);
  auto lifted = Make("probe_push", "{hand: right, reach_m: 0.12, ramp_s: 0.5, lean_rad: 0.06}");
  Intent in;
  for (int a = 0; a < kArms; ++a) in.arm_q_rad[a] = {0.1, 0.2, -0.9, 0.4};
  const auto before = in.arm_q_rad;
  o.time_s = 0.0;
  lifted->Start(o);
  lifted->Act(o, 0.0, &in);
  for (int a = 0; a < kArms; ++a) {
    for (int j = 0; j < kArmJoints; ++j) EXPECT_NEAR(in.arm_q_rad[a][j], before[a][j], 1e-12) << a << j;
  }
  for (int i = 1; i <= 1000; ++i) {
    o.time_s = 0.001 * i;
    lifted->Act(o, o.time_s, &in);
  }
  for (int a = 0; a < kArms; ++a) {
    for (int j = 0; j < kArmJoints; ++j) EXPECT_EQ(in.arm_q_rad[a][j], own.arm_q_rad[a][j]) << a << j;
  }
}

TEST(BoxBehaviourTest, NudgeTurnsTowardTheSideFacesNormalAndEndsOnceTheBoxMoved) {
  // Nudging the right side of a box facing +x: the torso turns left (toward +90°), and the
  // phase ends when the box has moved moved_m.
  auto b = Make("nudge", "{face: right, moved_m: 0.1}");
  Observation o = View(0.7, 0.0, 0.0);
  Intent in = ActFor(b.get(), &o, 0.5);
  EXPECT_GT(in.yaw_rad, 0.0);
  EXPECT_FALSE(b->Done());
  o.box.y_m = 0.11;
  ActNext(b.get(), &o, &in);
  EXPECT_TRUE(b->Done());
}

TEST(BoxBehaviourTest, NudgeAtTheMouthGoesOnUntilTheWallsEndIsClear) {
  // A box caught on the right wall's end at the mouth (slot at the origin facing +x), nudged
  // on its right side: not done after moved_m while the wall's end still touches it, done
  // once it is bay_clear_m clear.
  auto b = Make("nudge", "{face: right, moved_m: 0.05, bay_clear_m: 0.02, max_moved_m: 0.35}");
  Observation o = View(-0.42, -0.2, 0.0);
  o.slot = {0.0, 0.0, 0.0};
  Intent in = ActFor(b.get(), &o, 0.1);
  o.box.y_m = -0.03;  // moved 17 cm: the box's right side 1 cm inside the wall's end
  ActNext(b.get(), &o, &in);
  EXPECT_FALSE(b->Done());
  o.box.y_m = -0.01;  // 3 cm inside: clear
  ActNext(b.get(), &o, &in);
  EXPECT_TRUE(b->Done());
}

TEST(BoxBehaviourTest, NudgeBesideTheMouthGoesOnUntilTheBoxIsOnTheAxis) {
  // A box 0.4 m left of the slot's axis (slot at the origin facing +x), nudged on its left
  // side: not done while 0.1 m off the axis, done within axis_tol_m of it.
  auto b = Make("nudge", "{face: left, moved_m: 0.05, axis_tol_m: 0.05, max_moved_m: 0.6}");
  Observation o = View(-0.6, 0.4, 0.0);
  o.slot = {0.0, 0.0, 0.0};
  Intent in = ActFor(b.get(), &o, 0.1);
  o.box.y_m = 0.1;
  ActNext(b.get(), &o, &in);
  EXPECT_FALSE(b->Done());
  o.box.y_m = 0.04;
  ActNext(b.get(), &o, &in);
  EXPECT_TRUE(b->Done());
}

TEST(BoxBehaviourTest, PushStrokeStallsWhenTheRobotPitchesOnAStillBox) {
  // The box does not move while the robot pitches 0.25 rad: with stall_pitch_rad 0.2 the
  // stroke ends jammed after stall_s; pitched 0.15 it pushes on.
  for (const double pitch : {0.15, 0.25}) {
    auto b = Make("push_stroke", "{stall_pitch_rad: 0.2, stall_s: 1.0, stuck_s: 0}");
    Observation o = View(0.7, 0.0, 0.0, 0.48, 0.0);
    o.slot = {3.0, 0.0, 0.0};
    o.robot_pitch_rad = pitch;
    ActFor(b.get(), &o, 0.9);
    EXPECT_FALSE(b->Done()) << pitch;
    Intent in;
    for (int i = 0; i < 200; ++i) {
      ActNext(b.get(), &o, &in);
    }
    EXPECT_EQ(b->Done(), pitch > 0.2) << pitch;
    EXPECT_EQ(b->Jammed(), pitch > 0.2) << pitch;
  }
}

TEST(BoxBehaviourTest, PushStrokeHaltsAtTheSeatOnlyABoxThatMovedAndStopped) {
  // The box at the seat with the hands on it. At rest from the start (askew, say), it has
  // not stopped dead: a second of pushing does not halt the stroke. Slid for 0.3 s and then
  // still, it has hit the backrest: the stroke ends jammed after halt_s (0.15 s).
  for (const bool slid : {false, true}) {
    auto b = Make("push_stroke", "{halt_s: 0.15, halt_within_m: 0.8, stuck_s: 0}");
    Observation o = View(0.7, 0.0, 0.0, 0.48, 0.0);
    o.slot = {0.7, 0.0, 0.0};
    o.box_speed_m_s = slid ? 0.1 : 0.0;
    ActFor(b.get(), &o, 0.3);
    EXPECT_FALSE(b->Done()) << slid;
    o.box_speed_m_s = 0.0;
    Intent in;
    for (int i = 0; i < 100; ++i) ActNext(b.get(), &o, &in);
    EXPECT_FALSE(b->Done()) << slid;  // 0.1 s still: not yet
    for (int i = 0; i < 900; ++i) ActNext(b.get(), &o, &in);
    EXPECT_EQ(b->Done(), slid) << slid;
    EXPECT_EQ(b->Jammed(), slid) << slid;
  }
}

TEST(BoxBehaviourTest, PushStrokeHaltsALightBoxOnlyIfItStoppedUnderTheLeanThatSlidIt) {
  // halt_lean_ratio 0.5, halt_light_rad 0.14, the box square to the slot on its axis: a box
  // slid under 0.1 rad of lean that comes to rest with the pilot leaning 0.03 (it eased off)
  // has hit nothing, and the stroke goes on; one that stops while the pilot still leans 0.1
  // has hit something. A box that slid under 0.2 rad (heavy) halts whatever the lean it
  // stopped under, and so does a light one still turned 0.3 rad from the path.
  struct Case {
    double slide_lean, stop_lean, yaw;
    bool halts;
  };
  for (const Case c : {Case{0.1, 0.03, 0.0, false}, Case{0.1, 0.1, 0.0, true}, Case{0.2, 0.03, 0.0, true},
                       Case{0.1, 0.03, 0.3, true}}) {
    auto b = Make("push_stroke",
                  "{halt_s: 0.15, halt_within_m: 0.8, stuck_s: 0, halt_lean_ratio: 0.5, halt_light_rad: 0.14}");
    Observation o = View(0.7, 0.0, c.yaw, 0.48, 0.0);
    o.slot = {1.2, 0.0, 0.0};
    o.robot.yaw_rad = c.yaw;  // square to the face
    o.self.theta_h_rad = c.slide_lean;
    o.box_speed_m_s = 0.1;
    ActFor(b.get(), &o, 0.3);
    o.box.x_m += 0.15;  // slid 15 cm in this stroke
    o.hand_m[0][0] = o.hand_m[1][0] = 0.63;
    Intent in;
    o.self.theta_h_rad = c.stop_lean;
    ActNext(b.get(), &o, &in);  // the last moving sample, under the stop lean
    o.box_speed_m_s = 0.0;
    for (int i = 0; i < 500; ++i) ActNext(b.get(), &o, &in);
    EXPECT_EQ(b->Jammed(), c.halts) << c.slide_lean << " " << c.stop_lean << " " << c.yaw;
    EXPECT_EQ(b->Done(), c.halts) << c.slide_lean << " " << c.stop_lean << " " << c.yaw;
  }
}

TEST(BoxBehaviourTest, PushStrokeEasesOffASurgeNoFurtherThanUpright) {
  // The box 0.4 m from the seat (speed wanted 0.06 + 0.14 · 0.4 / 0.8 = 0.13 m/s), the hands
  // on it and the robot going 0.5 m/s: with overspeed_ratio 2.5 the pilot takes its lean off
  // at 0.3 rad/s, down to upright (only the proportional term, 0.06 · (0.13 − 0.5), is left);
  // without it the slow PI (0.05 rad/s per m/s) still leans in after a second.
  const std::string common =
      "own_speed: true, speed_m_s: 0.2, final_speed_m_s: 0.06, slow_within_m: 0.8, lean_ff_rad: 0.1, "
      "k_lean: 0.06, ki_lean: 0.05, max_lean_rad: 0.25, min_lean_rad: -0.1, adapt_per_s: 0, stuck_s: 0";
  const double p_term = 0.06 * (0.13 - 0.5);
  for (const bool ease : {false, true}) {
    auto b = Make("push_stroke", "{" + common + (ease ? ", overspeed_ratio: 2.5, overspeed_ease_rad_s: 0.3}" : "}"));
    Observation o = View(0.7, 0.0, 0.0, 0.48, 0.0);
    o.slot = {1.1, 0.0, 0.0};
    o.robot_speed_m_s = 0.5;
    o.box_speed_m_s = 0.5;
    Intent in = ActFor(b.get(), &o, 1.0);
    if (ease) {
      EXPECT_NEAR(in.lean_rad, p_term, 1e-3);
    } else {
      EXPECT_NEAR(in.lean_rad, 0.1 - 0.05 * 0.37 + p_term, 2e-3);
    }
    for (int i = 0; i < 3000; ++i) ActNext(b.get(), &o, &in);
    // Three more seconds: the eased lean stays upright (not pulled back to min_lean_rad);
    // the PI alone still leans in (0.1 − 0.05 · 0.37 · 4 = 0.026 rad of integral).
    if (ease) {
      EXPECT_NEAR(in.lean_rad, p_term, 1e-3);
    } else {
      EXPECT_NEAR(in.lean_rad, 0.1 - 0.05 * 0.37 * 4.0 + p_term, 2e-3);
    }
  }
}

TEST(BoxBehaviourTest, PushStrokeCoastsTheLastCentimetresOfALongPush) {
  // coast_within_m 0.05: a stroke begun 0.5 m out takes its lean off once the box is 4 cm
  // from the seat (only the posture target's adaptation is left, held at 0 here); a stroke
  // begun 4 cm out (the final push) leans as it would without the coast.
  const std::string p =
      "{own_speed: true, lean_ff_rad: 0.1, k_lean: 0.06, ki_lean: 0.05, max_lean_rad: 0.25, min_lean_rad: -0.1, "
      "adapt_per_s: 0, stuck_s: 0, coast_within_m: 0.05}";
  auto b = Make("push_stroke", p);
  Observation o = View(0.7, 0.0, 0.0, 0.48, 0.0);
  o.slot = {1.2, 0.0, 0.0};  // the box's centre 0.5 m short of the seat
  o.robot_speed_m_s = o.box_speed_m_s = 0.1;
  Intent in = ActFor(b.get(), &o, 0.5);
  EXPECT_GT(in.lean_rad, 0.05);
  o.box.x_m = 1.16;  // 4 cm to go
  o.hand_m[0][0] = o.hand_m[1][0] = 0.94;
  ActNext(b.get(), &o, &in);
  EXPECT_LE(in.lean_rad, 0.0);
  auto last = Make("push_stroke", p);
  Intent near = ActFor(last.get(), &o, 0.5);
  EXPECT_GT(near.lean_rad, 0.05);
}

TEST(BoxBehaviourTest, PushStrokeDrawsTheHandsInToKeepTheOuterOneOffTheEdge) {
  // Hands 0.2 m apart, their midpoint 4 cm left of the face's centre: the left hand is
  // 0.14 m out on a 0.15 m half-face, inside edge_margin_m (3.5 cm) of the edge. The stroke
  // draws both hands in (their outward targets sum smaller) and leaves the midpoint, the
  // lever that turns the box, where it was; centred (outer hand 0.10 m out) it does not.
  const auto spread_sum = [](const Intent& in) {
    const HumanArm arm;
    return HandFor(arm, 0, in.arm_q_rad[0]).outward_m + HandFor(arm, 1, in.arm_q_rad[1]).outward_m;
  };
  for (const double hand_y : {0.04, 0.0}) {
    auto edge = Make("push_stroke", "{edge_margin_m: 0.035, max_narrow_m: 0.05, stuck_s: 0}");
    auto plain = Make("push_stroke", "{stuck_s: 0}");
    Observation a = View(0.7, 0.0, 0.0, 0.48, hand_y), b = a;
    a.slot = b.slot = {3.0, 0.0, 0.0};
    const Intent narrowed = ActFor(edge.get(), &a, 0.5);
    const Intent wide = ActFor(plain.get(), &b, 0.5);
    if (hand_y > 0.0) {
      // 2/s × 2.5 cm over the limit for 0.5 s: drawn in 2.5 cm each side.
      EXPECT_NEAR(spread_sum(wide) - spread_sum(narrowed), 0.05, 0.005);
    } else {
      EXPECT_NEAR(spread_sum(wide), spread_sum(narrowed), 1e-9);
    }
    const HumanArm arm;
    const double mid_narrowed =
        HandFor(arm, 0, narrowed.arm_q_rad[0]).outward_m - HandFor(arm, 1, narrowed.arm_q_rad[1]).outward_m;
    const double mid_wide = HandFor(arm, 0, wide.arm_q_rad[0]).outward_m - HandFor(arm, 1, wide.arm_q_rad[1]).outward_m;
    EXPECT_NEAR(mid_narrowed, mid_wide, 1e-9) << hand_y;
  }
}

TEST(BoxBehaviourTest, LineUpTurnsTowardTheStanceNoFasterThanItsRate) {
  // The stance lies 73° to the robot's left: asked at once, the torso swings 0.4 rad in the
  // first step (the robot would spin at ~3 rad/s); with max_turn_rate_rad_s 1 the heading
  // asked for has turned only 0.1 rad after 0.1 s.
  auto fast = Make("line_up");
  auto slow = Make("line_up", "{max_turn_rate_rad_s: 1.0}");
  Observation a = View(0.7, 0.5, 0.0), b = a;
  a.slot = b.slot = {3.0, 0.5, 0.0};
  const Intent quick = ActFor(fast.get(), &a, 0.1);
  const Intent limited = ActFor(slow.get(), &b, 0.1);
  EXPECT_GT(quick.yaw_rad, 0.3);
  EXPECT_GT(limited.yaw_rad, 0.0);
  EXPECT_LT(limited.yaw_rad, 0.06);
}

TEST(BoxBehaviourTest, ASideNudgeStanceMovesAlongTheFaceToTurnTheBoxTowardTheSlot) {
  // The box turned 0.2 rad counter-clockwise of the slot's heading, nudged on its right face
  // (pushed toward its left). A contact behind the face's centre turns it clockwise, back
  // toward the slot: with side_turn_gain 0.3 m/rad the stance is 6 cm toward the box's back
  // face, so a robot standing square there is already on its stance line (done_at: stance
  // holds at once); through the centre (gain 0) it is not, and at 0.5 m/rad the offset is
  // capped at max_side_offset_m (0.08 m).
  const double yaw = 0.2, h = yaw + kPi / 2.0;  // the right face's push heading
  for (const auto& [gain, offset_m, done] : {std::tuple{0.3, 0.06, true}, std::tuple{0.0, 0.06, false},
                                             std::tuple{0.5, 0.08, true}, std::tuple{0.5, 0.10, false}}) {
    auto b = Make("line_up", "{face: right, standoff_m: 0.35, done_at: stance, side_turn_gain_m_per_rad: " +
                                 std::to_string(gain) + "}");
    Observation o = View(0.7, 0.0, yaw);
    o.slot = {3.0, 0.0, 0.0};
    // Behind the face by its depth and the standoff, offset_m to the left of the push, which
    // is toward the box's back (its heading + π).
    const double back = 0.15 + 0.35;
    o.robot = {0.7 - back * std::cos(h) - offset_m * std::sin(h), -back * std::sin(h) + offset_m * std::cos(h), h};
    EXPECT_LT(std::cos(yaw) * (o.robot.x_m - 0.7) + std::sin(yaw) * o.robot.y_m, 0.0);  // behind the box's centre
    b->Start(o);
    EXPECT_EQ(b->Done(), done) << "gain " << gain << ", offset " << offset_m;
  }
}

TEST(BoxBehaviourTest, ATurnToTheBoxFaceSpinsInDToThePushHeadingAndSaysWhenToStop) {
  // The robot faces 0.3 rad; the box's push heading is π (its slot behind it): the turn is
  // π − 0.3 counter-clockwise, beyond π_y(P)'s 90°. On a yaw plant that accelerates with the
  // torso's yaw (π_y(D), Eq. 8: φ̈ = 4 φ_H here), the turn speeds up, brakes, and is done
  // within done_tol_deg of the target and slower than done_rate_rad_s — the moment for D→P.
  auto b = Make("turn", "{to: box_face, rate_rad_s: 0.6, brake_rad_s2: 0.5, done_tol_deg: 8, done_rate_rad_s: 1.0}");
  Observation o = View(-0.2, -1.1, 0.0);
  o.slot = {-2.4, -1.1, kPi};
  o.robot = {0.0, 0.0, 0.3};
  b->Start(o);
  Intent in;
  double yaw = 0.3, rate = 0.0, peak_rate = 0.0, done_at_yaw = 0.0;
  for (int i = 0; i < 20000 && !b->Done(); ++i) {
    o.time_s = 0.001 * i;
    o.robot.yaw_rad = WrapAngle(yaw);
    o.robot_yaw_rate_rad_s = rate;
    b->Act(o, o.time_s, &in);
    rate += 4.0 * in.yaw_rad * 0.001;
    yaw += rate * 0.001;
    peak_rate = std::max(peak_rate, rate);
    done_at_yaw = yaw;
  }
  ASSERT_TRUE(b->Done());
  EXPECT_NEAR(done_at_yaw, kPi, 8.0 * kPi / 180.0);
  EXPECT_GT(peak_rate, 0.4);   // it cruised, counter-clockwise
  EXPECT_LT(peak_rate, 0.75);  // near the 0.6 rad/s asked
  // A fixed-angle turn is as before, and never says it is done before its angle.
  auto fixed = Make("turn", "{angle_deg: 90}");
  o.robot = {0.0, 0.0, 0.0};
  o.robot_yaw_rate_rad_s = 0.0;
  fixed->Start(o);
  fixed->Act(o, 0.0, &in);
  EXPECT_FALSE(fixed->Done());
  EXPECT_GT(in.yaw_rad, 0.0);
  EXPECT_THROW(Make("turn", "{to: slot}"), InputError);
}

TEST(BoxBehaviourTest, ParametersAreChecked) {
  EXPECT_THROW(Make("push_box", "{max_shift_m: 0.5}"), InputError);
  EXPECT_THROW(Make("approach_box", "{speed: 1}"), InputError);
}

}  // namespace
}  // namespace dlmsim::pilot
