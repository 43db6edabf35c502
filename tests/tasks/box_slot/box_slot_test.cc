// The box_slot task's grader on kinematically placed boxes: the scene_box world with the slot
// at a non-trivial pose, the box put where a case needs it by qpos (and qvel), and the grader
// fed a stretch of steps with the state held (physics is not stepped: the grader reads state
// only). Expected values come from the slot's geometry: bay x ∈ [−0.22, 0.20] m (0.42 m
// long for a 0.40 m box), |y| ≤ 0.19 m (0.30 m box).
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include "control/robot_controller.h"
#include "control/robot_model.h"
#include "core/error.h"
#include "plant/plant.h"
#include "report_lookup.h"
#include "scenario/scenario.h"
#include "scratch_dir.h"
#include "tasks/box_slot/box_slot.h"
#include "test_paths.h"
#include "world/scene.h"

namespace dlmsim::tasks::box_slot {
namespace {

using grading::GradeReport;
using grading::StepView;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kHx = 0.20, kHy = 0.15;  // box half-sizes (m)

using dlmsim::testing::Crit;
using dlmsim::testing::Metric;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class SlotGraderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    context_.duration_s = 3.0;
    context_.scene.slot_pose = {2.6, 0.7, 25.0};
    context_.scene.box.pose = {0.7, 0.0, 0.0};
    Load(dlmsim::testing::ModelDir() + "/scene_box.xml");
  }

  // The scene set up as the loop does, with the task's own checks (a usable bay).
  void Load(const std::string& path) {
    plant_ = std::make_unique<plant::Plant>(plant::LoadModel(path), path);
    BoxSlot task(settings_, context_);
    world_ = world::SetUpScene(context_.scene, plant_.get(), &task);
  }

  // The task as the loop builds it, reset for this model.
  std::unique_ptr<BoxSlot> MakeTask() {
    auto task = std::make_unique<BoxSlot>(settings_, context_);
    task->Reset(plant_->model(), grading::RunIndices{&plant_->index(), &world_});
    return task;
  }

  // A copy of scene_box.xml with `from` replaced by `to`, beside a copy of the robot it includes.
  std::string ModifiedScene(const std::string& from, const std::string& to) {
    std::string xml = ReadFile(dlmsim::testing::ModelDir() + "/scene_box.xml");
    const auto at = xml.find(from);
    EXPECT_NE(at, std::string::npos) << "scene_box.xml has no " << from;
    if (at != std::string::npos) xml.replace(at, from.size(), to);
    std::filesystem::copy_file(dlmsim::testing::ModelDir() + "/satyrr.xml", scratch_ / "satyrr.xml",
                               std::filesystem::copy_options::overwrite_existing);
    return scratch_.Write("scene_box.xml", xml);
  }

  // The box at (x, y, yaw) in the slot frame, resting on the floor, moving at `speed_m_s`
  // along the slot's x axis.
  void PlaceBox(double x_m, double y_m, double yaw_deg, double speed_m_s = 0.0) {
    const double sy = context_.scene.slot_pose[2] * kDeg;
    const double c = std::cos(sy), s = std::sin(sy);
    mjData* d = plant_->mutable_data();
    mjtNum* q = d->qpos + world_.box_qpos;
    q[0] = context_.scene.slot_pose[0] + c * x_m - s * y_m;
    q[1] = context_.scene.slot_pose[1] + s * x_m + c * y_m;
    q[2] = 0.15;
    const double yaw = sy + yaw_deg * kDeg;
    q[3] = std::cos(0.5 * yaw);
    q[4] = q[5] = 0.0;
    q[6] = std::sin(0.5 * yaw);
    mjtNum* v = d->qvel + world_.box_qvel;
    for (int k = 0; k < 6; ++k) v[k] = 0.0;
    v[0] = c * speed_m_s;
    v[1] = s * speed_m_s;
    plant_->Forward();
  }

  // The left arm raised forward (shoulder pitch −0.7 rad) so the hand is well ahead of the
  // wheels, and the box's −x face pressed 5 mm into it: the contact carries more than the 5 N
  // that counts as a push.
  void PressHandIntoBox() {
    mjData* d = plant_->mutable_data();
    const int hand = plant_->index().hand_body[0];
    d->qpos[plant_->index().arm_qpos[0][2]] = -0.7;
    plant_->Forward();
    mjtNum* q = d->qpos + world_.box_qpos;
    q[0] = d->xpos[3 * hand] + 0.025 + kHx - 0.005;
    q[1] = d->xpos[3 * hand + 1];
    q[2] = 0.15;
    plant_->Forward();
  }

  // `seconds` of steps with the state held; the clock advances one physics step per view.
  double haptic_moment_nm_ = 0.0;  // what the operator feels, for the steps Observe makes

  void Observe(Task* g, double seconds) {
    mjData* d = plant_->mutable_data();
    const long n = std::lround(seconds / plant_->model()->opt.timestep);
    for (long i = 0; i < n; ++i) {
      d->time += plant_->model()->opt.timestep;
      StepView v{plant_->model(), d,   &plant_->index(),  &world_,
                 &status_,        0.0, haptic_moment_nm_, world::RobotTruePose(d, plant_->index())};
      g->Observe(v);
    }
  }

  GradeReport Finish(Task* g) {
    const control::RobotModel model = control::RobotModel::FromUrdfFile(dlmsim::testing::UrdfPath());
    const control::RobotController ctrl(model, control::DefaultControllerConfig(model));
    GradeReport r;
    g->Finish(ctrl, &r);
    return r;
  }

  // Places the box, observes `seconds` of it, grades.
  GradeReport GradeAt(double x_m, double y_m, double yaw_deg, double speed_m_s = 0.0, double seconds = 1.0) {
    const auto g = MakeTask();
    PlaceBox(x_m, y_m, yaw_deg, speed_m_s);
    Observe(g.get(), seconds);
    return Finish(g.get());
  }

  Settings settings_;
  TaskContext context_;
  std::unique_ptr<plant::Plant> plant_;
  world::SceneIndex world_;
  control::ControllerStatus status_;
  dlmsim::testing::ScratchDir scratch_{"slot_grader_test"};
};

TEST_F(SlotGraderTest, BayIsReadFromTheSlotGeoms) {
  const SlotBay bay = ReadSlotBay(plant_->model(), world_);
  ASSERT_TRUE(bay.valid) << bay.error;
  EXPECT_NEAR(bay.x_min_m, -0.22, 1e-9);  // the side walls' open ends
  EXPECT_NEAR(bay.x_max_m, 0.20, 1e-9);   // the backrest's inner face
  EXPECT_NEAR(bay.y_min_m, -0.19, 1e-9);  // the walls' inner faces
  EXPECT_NEAR(bay.y_max_m, 0.19, 1e-9);
}

TEST_F(SlotGraderTest, SeatedBoxPassesEveryCriterion) {
  const GradeReport r = GradeAt(0.0, 0.0, 0.0);
  for (const char* name : {"robot_upright", "box_in_slot", "box_seated", "box_at_rest", "time_limit"}) {
    EXPECT_TRUE(Crit(r, name).pass) << name << ": " << Crit(r, name).reason;
  }
  EXPECT_NEAR(Crit(r, "box_in_slot").value, 0.0, 1e-9);
  EXPECT_NEAR(Crit(r, "box_seated").value, 0.0, 1e-9);
  EXPECT_NEAR(Crit(r, "box_at_rest").value, 0.0, 1e-12);
  // In place from the first step, and it stayed so.
  EXPECT_NEAR(Crit(r, "time_limit").value, 0.001, 1e-9);
  EXPECT_DOUBLE_EQ(Crit(r, "time_limit").limit, 3.0);  // duration_s when grading.time_limit_s is unset
  EXPECT_NEAR(Metric(r, "completion_time_s"), 0.001, 1e-9);
  EXPECT_NEAR(Metric(r, "box_final_x_m"), 0.0, 1e-9);
  EXPECT_NEAR(Metric(r, "box_final_y_m"), 0.0, 1e-9);
  EXPECT_NEAR(Metric(r, "box_final_yaw_err_deg"), 0.0, 1e-9);
  EXPECT_NEAR(Metric(r, "box_path_m"), 0.0, 1e-12);
  EXPECT_NEAR(Metric(r, "stuck_time_s"), 0.0, 1e-12);
  EXPECT_NEAR(Metric(r, "contact_time_s"), 0.0, 1e-12);
  // Fidelity is graded only when asked for.
  for (const auto& c : r.criteria) EXPECT_NE(c.name, "feedback_fidelity");
}

TEST_F(SlotGraderTest, FinalPoseIsReportedInTheSlotFrame) {
  const GradeReport r = GradeAt(-0.012, 0.03, 183.0);  // turned half round: the same footprint
  EXPECT_NEAR(Metric(r, "box_final_x_m"), -0.012, 1e-9);
  EXPECT_NEAR(Metric(r, "box_final_y_m"), 0.03, 1e-9);
  EXPECT_NEAR(Metric(r, "box_final_yaw_err_deg"), 3.0, 1e-6);
}

TEST_F(SlotGraderTest, FiveCentimetresShortIsNeitherSeatedNorInTheBay) {
  // The bay is only 2 cm longer than the box: 5 cm short of the backrest puts the box's
  // front 3 cm out past the walls' ends.
  const GradeReport r = GradeAt(-0.05, 0.0, 0.0);
  EXPECT_FALSE(Crit(r, "box_seated").pass);
  EXPECT_NEAR(Crit(r, "box_seated").value, 0.05, 1e-9);
  EXPECT_NE(Crit(r, "box_seated").reason.find("0.050 m short of"), std::string::npos) << Crit(r, "box_seated").reason;
  EXPECT_FALSE(Crit(r, "box_in_slot").pass);
  EXPECT_NEAR(Crit(r, "box_in_slot").value, 0.03, 1e-9);
  EXPECT_FALSE(Crit(r, "time_limit").pass);
  EXPECT_NEAR(Crit(r, "time_limit").value, 1.0, 1e-9);  // never in place: the run's end
  EXPECT_NE(Crit(r, "time_limit").reason.find("not in the bay"), std::string::npos);
  EXPECT_DOUBLE_EQ(Metric(r, "completion_time_s"), -1.0);
  EXPECT_TRUE(Crit(r, "box_at_rest").pass);
}

TEST_F(SlotGraderTest, ShortOfTheBackrestWithinTheTolerances) {
  // 1.5 cm short: inside the bay and seated within seat_tol_m = 0.03.
  GradeReport r = GradeAt(-0.015, 0.0, 0.0);
  EXPECT_TRUE(Crit(r, "box_in_slot").pass) << Crit(r, "box_in_slot").reason;
  EXPECT_TRUE(Crit(r, "box_seated").pass) << Crit(r, "box_seated").reason;
  EXPECT_NEAR(Crit(r, "box_seated").value, 0.015, 1e-9);
  // 2.5 cm short: still seated, but the front is 5 mm out of the bay (beyond slot_tol_m).
  r = GradeAt(-0.025, 0.0, 0.0);
  EXPECT_TRUE(Crit(r, "box_seated").pass);
  EXPECT_FALSE(Crit(r, "box_in_slot").pass);
  EXPECT_NEAR(Crit(r, "box_in_slot").value, 0.005, 1e-9);
}

TEST_F(SlotGraderTest, BoxTurnedTenDegreesDoesNotFitTheBay) {
  // Turned 10° with its back corner on the backrest: its extent along the slot axis is
  // 2·(hx·cos + hy·sin) = 0.446 m > 0.42 m, so the front corner is 2.6 cm past the mouth.
  const double c = std::cos(10 * kDeg), s = std::sin(10 * kDeg);
  const double half_extent = kHx * c + kHy * s;
  const GradeReport r = GradeAt(0.20 - half_extent, 0.0, 10.0);
  EXPECT_FALSE(Crit(r, "box_in_slot").pass);
  EXPECT_NEAR(Crit(r, "box_in_slot").value, 2 * half_extent - 0.42, 1e-9);
  EXPECT_GT(Crit(r, "box_in_slot").value, 0.025);
  // The back face's centre is hy·sin 10° = 2.6 cm from the backrest: seated within 3 cm.
  EXPECT_NEAR(Crit(r, "box_seated").value, kHy * s, 1e-9);
  EXPECT_TRUE(Crit(r, "box_seated").pass);
  EXPECT_NEAR(Metric(r, "box_final_yaw_err_deg"), 10.0, 1e-6);
}

TEST_F(SlotGraderTest, CornerAcrossASideWallFails) {
  // 5 cm toward the left wall: the corners reach y = 0.20, 1 cm into the wall.
  GradeReport r = GradeAt(0.0, 0.05, 0.0);
  EXPECT_FALSE(Crit(r, "box_in_slot").pass);
  EXPECT_NEAR(Crit(r, "box_in_slot").value, 0.01, 1e-9);
  EXPECT_TRUE(Crit(r, "box_seated").pass);
  // Turned 15°, 1 cm back from seated: the corner (hx, hy) reaches y = hx·sin + hy·cos =
  // 0.197 m, across the left wall; the corners (±hx, ∓hy) reach hx·cos + hy·sin = 0.232 m
  // along the axis each way, past backrest and mouth by 2.2 cm, and those decide.
  const double c = std::cos(15 * kDeg), s = std::sin(15 * kDeg);
  r = GradeAt(-0.01, 0.0, 15.0);
  const double lateral = kHx * s + kHy * c - 0.19;
  const double axial = kHx * c + kHy * s - 0.21;
  EXPECT_GT(lateral, 0.005);
  EXPECT_NEAR(Crit(r, "box_in_slot").value, std::max(lateral, axial), 1e-9);
  EXPECT_FALSE(Crit(r, "box_in_slot").pass);
}

TEST_F(SlotGraderTest, BoxOutsideTheBayEntirely) {
  // A metre in front of the slot and half a metre to the left (slot frame).
  const GradeReport r = GradeAt(-1.0, 0.5, 0.0);
  EXPECT_FALSE(Crit(r, "box_in_slot").pass);
  // Worst corner (−1.2, 0.65): 0.98 m before the mouth, 0.46 m beside the left wall.
  EXPECT_NEAR(Crit(r, "box_in_slot").value, std::hypot(0.98, 0.46), 1e-9);
  EXPECT_FALSE(Crit(r, "box_seated").pass);
  EXPECT_NEAR(Crit(r, "box_seated").value, 1.0, 1e-9);
  EXPECT_FALSE(Crit(r, "time_limit").pass);
  EXPECT_NE(Crit(r, "box_in_slot").reason.find("1.083 m outside"), std::string::npos) << Crit(r, "box_in_slot").reason;
}

TEST_F(SlotGraderTest, MovingBoxIsNotAtRest) {
  const GradeReport r = GradeAt(0.0, 0.0, 0.0, -0.05);
  EXPECT_FALSE(Crit(r, "box_at_rest").pass);
  EXPECT_NEAR(Crit(r, "box_at_rest").value, 0.05, 1e-9);
  EXPECT_NE(Crit(r, "box_at_rest").reason.find("0.050 m/s"), std::string::npos) << Crit(r, "box_at_rest").reason;
  EXPECT_TRUE(Crit(r, "box_in_slot").pass);
  EXPECT_TRUE(Crit(r, "box_seated").pass);
}

TEST_F(SlotGraderTest, RestIsJudgedOnTheLastHalfSecond) {
  // Moving for a second, then still for 0.5 s: at rest.
  const auto g = MakeTask();
  PlaceBox(0.0, 0.0, 0.0, 0.2);
  Observe(g.get(), 1.0);
  PlaceBox(0.0, 0.0, 0.0);
  Observe(g.get(), 0.5);
  EXPECT_TRUE(Crit(Finish(g.get()), "box_at_rest").pass);
  // Still, with a single step's jolt of 0.5 m/s at the end: mean 0.5 / 500 = 0.001 m/s.
  const auto h = MakeTask();
  PlaceBox(0.0, 0.0, 0.0);
  Observe(h.get(), 1.0);
  PlaceBox(0.0, 0.0, 0.0, 0.5);
  Observe(h.get(), 0.001);
  const GradeReport r = Finish(h.get());
  EXPECT_TRUE(Crit(r, "box_at_rest").pass);
  EXPECT_NEAR(Crit(r, "box_at_rest").value, 0.001, 1e-9);
}

TEST_F(SlotGraderTest, CompletionTimeIsWhenTheBoxWasPlacedForGood) {
  settings_.time_limit_s = 1.0;
  const auto g = MakeTask();
  PlaceBox(-0.3, 0.0, 0.0);
  Observe(g.get(), 0.5);
  PlaceBox(0.0, 0.0, 0.0);  // in place at 0.501 s, out again, back at 1.201 s for good
  Observe(g.get(), 0.2);
  PlaceBox(-0.3, 0.0, 0.0);
  Observe(g.get(), 0.5);
  PlaceBox(0.0, 0.0, 0.0);
  Observe(g.get(), 0.5);
  const GradeReport r = Finish(g.get());
  EXPECT_NEAR(Metric(r, "completion_time_s"), 1.201, 1e-9);
  EXPECT_FALSE(Crit(r, "time_limit").pass);
  EXPECT_NEAR(Crit(r, "time_limit").value, 1.201, 1e-9);
  EXPECT_DOUBLE_EQ(Crit(r, "time_limit").limit, 1.0);
  EXPECT_NE(Crit(r, "time_limit").reason.find("after the 1.00 s limit"), std::string::npos);
  // The box path: 0.3 m in, out and in again.
  EXPECT_NEAR(Metric(r, "box_path_m"), 0.9, 1e-9);
}

TEST_F(SlotGraderTest, StuckTimeCountsPushingWhileTheBoxStandsStill) {
  settings_.fidelity = true;
  PressHandIntoBox();
  const auto g = MakeTask();
  Observe(g.get(), 0.3);  // the controller has not sensed the hand yet (its contact state: none)
  mjtNum* v = plant_->mutable_data()->qvel + world_.box_qvel;
  v[0] = 0.05;  // the same push with the box moving is not stuck
  plant_->Forward();
  status_.contact = control::ContactMode::kLeft;  // now it has: these steps are scored
  Observe(g.get(), 0.2);
  const GradeReport r = Finish(g.get());
  EXPECT_NEAR(Metric(r, "contact_time_s"), 0.5, 1e-9);
  EXPECT_NEAR(Metric(r, "stuck_time_s"), 0.3, 1e-9);
  EXPECT_GT(Metric(r, "peak_hand_force_n"), 5.0);
  // grading.fidelity adds the criterion and its metrics.
  EXPECT_EQ(Crit(r, "feedback_fidelity").name, "feedback_fidelity");
  Metric(r, "moment_correlation");
  Metric(r, "hand_force_error_rms_fraction");
  EXPECT_GT(Metric(r, "peak_contact_moment_nm"), 0.0);
  // The estimate is scored only where the controller's contact state matches the truth.
  EXPECT_NEAR(Metric(r, "contact_state_agreement"), 0.2 / 0.5, 1e-6);
  EXPECT_FALSE(Crit(r, "box_in_slot").pass);  // the box is at the robot, not in the slot
}

// The stuck box's clock (Fig. 7): from the operator's first felt moment past
// grading.felt_moment_nm to the box moving grading.freed_m from where it was then. A felt
// moment under the threshold, or a box that moves less, starts and stops nothing.
TEST_F(SlotGraderTest, FreedAfterFeltTimesTheBoxFromTheFirstFeltMoment) {
  const auto g = MakeTask();
  PlaceBox(-1.0, 0.0, 0.0);
  haptic_moment_nm_ = 0.9;  // under the 1 N·m threshold
  Observe(g.get(), 0.5);
  haptic_moment_nm_ = -1.5;  // felt at 0.501 s
  Observe(g.get(), 0.5);
  haptic_moment_nm_ = 0.0;
  PlaceBox(-0.96, 0.0, 0.0);  // 4 cm: not yet freed
  Observe(g.get(), 0.5);
  PlaceBox(-0.94, 0.0, 0.0);  // 6 cm: freed at 1.501 s
  Observe(g.get(), 0.5);
  const GradeReport r = Finish(g.get());
  EXPECT_NEAR(Metric(r, "felt_moment_at_s"), 0.501, 1e-9);
  EXPECT_NEAR(Metric(r, "freed_after_felt_s"), 1.0, 1e-9);

  const auto never = MakeTask();  // nothing felt: neither clock starts
  PlaceBox(-1.0, 0.0, 0.0);
  haptic_moment_nm_ = 0.5;
  Observe(never.get(), 0.2);
  PlaceBox(-0.5, 0.0, 0.0);
  Observe(never.get(), 0.2);
  const GradeReport n = Finish(never.get());
  EXPECT_EQ(Metric(n, "felt_moment_at_s"), -1.0);
  EXPECT_EQ(Metric(n, "freed_after_felt_s"), -1.0);
}

// The same clock from the box's first stall, felt or not: pushed (≥ 5 N) and still for
// grading.stall_s on end, then moved grading.freed_m from there. A shorter stall starts nothing.
TEST_F(SlotGraderTest, FreedAfterStallTimesTheBoxFromItsFirstStall) {
  settings_.stall_s = 1.0;
  PressHandIntoBox();
  const auto g = MakeTask();
  mjtNum* v = plant_->mutable_data()->qvel + world_.box_qvel;
  Observe(g.get(), 0.8);  // pushed and still for 0.8 s: not a stall
  v[0] = 0.05;
  plant_->Forward();
  Observe(g.get(), 0.1);  // it moved
  v[0] = 0.0;
  plant_->Forward();
  Observe(g.get(), 1.5);  // still again from 0.901 s: stalled at 0.901 s
  plant_->mutable_data()->qpos[world_.box_qpos] += 0.06;
  plant_->Forward();
  Observe(g.get(), 0.1);  // moved 6 cm: freed at 2.401 s
  const GradeReport r = Finish(g.get());
  EXPECT_NEAR(Metric(r, "stalled_at_s"), 0.901, 1e-9);
  EXPECT_NEAR(Metric(r, "freed_after_stall_s"), 1.5, 1e-9);
}

// The push metrics (push_metrics.h) count a step as pushed only in π_s(D) with a hand on the
// box, and a stroke per π_s(D) interval with a push in it. The hand pressed into the box's −x
// face as above: its force on the box points along +x, mostly horizontal.
TEST_F(SlotGraderTest, PushMetricsCountStrokesInDWithAHandOnTheBox) {
  PressHandIntoBox();
  const auto g = MakeTask();
  status_.u_s = Mode::kP;
  Observe(g.get(), 0.2);  // touching in π_s(P): not a push
  status_.u_s = Mode::kD;
  Observe(g.get(), 0.3);  // stroke 1, the box still: stuck
  status_.u_s = Mode::kP;
  Observe(g.get(), 0.1);
  status_.u_s = Mode::kD;
  Observe(g.get(), 0.1);  // stroke 2
  const GradeReport r = Finish(g.get());
  EXPECT_EQ(Metric(r, "push_strokes"), 2.0);
  EXPECT_NEAR(Metric(r, "push_time_s"), 0.4, 1e-9);
  EXPECT_NEAR(Metric(r, "push_stuck_time_s"), 0.4, 1e-9);
  EXPECT_EQ(Metric(r, "push_speed_mean_m_s"), 0.0);
  EXPECT_GT(Metric(r, "push_force_mean_n"), 5.0);
  // Coulomb: the hand's vertical force on the face is at most its friction (0.3) times the push.
  EXPECT_LE(std::abs(Metric(r, "lift_force_mean_n")), 0.31 * Metric(r, "push_force_mean_n"));
  // A box that does not turn gives no correlation to measure.
  EXPECT_EQ(Metric(r, "r_adjust_corr"), 0.0);
}

TEST_F(SlotGraderTest, MovedWallsMoveTheBay) {
  // Left wall 5 cm further out, right wall shortened to begin at x = −0.12, backrest 5 cm back.
  std::string path =
      ModifiedScene(R"(size="0.22 0.02 0.1" pos="0 0.21 0.1")", R"(size="0.22 0.02 0.1" pos="0 0.26 0.1")");
  std::string xml = ReadFile(path);
  auto swap = [&](const std::string& from, const std::string& to) {
    const auto at = xml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    xml.replace(at, from.size(), to);
  };
  swap(R"(size="0.22 0.02 0.1" pos="0 -0.21 0.1")", R"(size="0.17 0.02 0.1" pos="0.05 -0.21 0.1")");
  swap(R"(size="0.02 0.25 0.15" pos="0.22 0 0.15")", R"(size="0.02 0.3 0.15" pos="0.27 0 0.15")");
  std::ofstream(path, std::ios::binary) << xml;
  Load(path);
  const SlotBay bay = ReadSlotBay(plant_->model(), world_);
  ASSERT_TRUE(bay.valid) << bay.error;
  EXPECT_NEAR(bay.x_min_m, -0.12, 1e-9);
  EXPECT_NEAR(bay.x_max_m, 0.25, 1e-9);
  EXPECT_NEAR(bay.y_min_m, -0.19, 1e-9);
  EXPECT_NEAR(bay.y_max_m, 0.24, 1e-9);
  // Against the moved backrest and 4 cm left: seated and inside the wider bay, except the
  // box's front sticks 3 cm out past the shortened right wall's end.
  const GradeReport r = GradeAt(0.05, 0.04, 0.0);
  EXPECT_NEAR(Crit(r, "box_seated").value, 0.0, 1e-9);
  EXPECT_NEAR(Crit(r, "box_in_slot").value, 0.03, 1e-9);
}

TEST_F(SlotGraderTest, SlotWithoutItsWallsIsAnInputError) {
  context_.scenario_file = "slot.yaml";
  const std::string path = ModifiedScene(R"(name="slot_wall_left")", R"(name="slot_wall_l")");
  try {
    Load(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("slot_wall_left"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("slot.yaml: task: box_slot: ", 0), 0u) << e.what();
  }
}

TEST_F(SlotGraderTest, SettlesOnceTheBoxHasBeenHomeAndStillForTwoSeconds) {
  auto g = MakeTask();
  PlaceBox(-0.3, 0.0, 0.0);  // short of the bay: never settles
  Observe(g.get(), 2.5);
  EXPECT_EQ(g->Settled(), nullptr);
  PlaceBox(0.0, 0.0, 0.0);
  Observe(g.get(), 2.9);
  EXPECT_EQ(g->Settled(), nullptr) << "home for only 2.9 s";
  Observe(g.get(), 0.2);
  ASSERT_NE(g->Settled(), nullptr);
  EXPECT_NE(std::string(g->Settled()).find("seated and still"), std::string::npos);
  // Home but sliding, or with the robot driving: not settled.
  g = MakeTask();
  PlaceBox(0.0, 0.0, 0.0, 0.02);
  Observe(g.get(), 4.0);
  EXPECT_EQ(g->Settled(), nullptr) << "the box still moves";
  g = MakeTask();
  PlaceBox(0.0, 0.0, 0.0);
  for (int i = 0; i < 8; ++i) {  // creeping 2.5 cm per 0.5 s: 10 cm in 2 s
    Observe(g.get(), 0.5);
    plant_->mutable_data()->qpos[plant_->index().root_qpos] += 0.025;
    plant_->Forward();
  }
  EXPECT_EQ(g->Settled(), nullptr) << "the robot still creeps";
  // Everything still but the operator leaning (about to drive on): not settled.
  g = MakeTask();
  PlaceBox(0.0, 0.0, 0.0);
  status_.theta_h_rad = 0.05;
  Observe(g.get(), 4.0);
  EXPECT_EQ(g->Settled(), nullptr) << "the operator leans";
  status_.theta_h_rad = 0.0;
  Observe(g.get(), 3.1);
  EXPECT_NE(g->Settled(), nullptr) << "upright again for 3 s";
}

TEST_F(SlotGraderTest, ATurnBeyondTheTorsosReachCountsOnlyInYawD) {
  // Destination 3's grading (grading.turn_beyond_deg): the robot's heading turned 120° in
  // one π_y(D) stretch passes; as much in π_y(P), or 60° in D, does not. Until the turn is
  // made the run does not settle: it could still come.
  settings_.turn_beyond_deg = 90.0;
  auto turn_robot = [&](auto* g, double to_deg, Mode mode) {
    mjData* d = plant_->mutable_data();
    const int q = plant_->index().root_qpos;
    d->qpos[q + 3] = 1.0;  // facing +x
    d->qpos[q + 4] = d->qpos[q + 5] = d->qpos[q + 6] = 0.0;
    plant_->Forward();
    status_.u_y = mode;
    Observe(g, 0.1);  // the switch, then the turn
    for (int i = 1; i <= 12; ++i) {
      const double yaw = to_deg * kDeg * i / 12.0;
      d->qpos[q + 3] = std::cos(0.5 * yaw);
      d->qpos[q + 4] = d->qpos[q + 5] = 0.0;
      d->qpos[q + 6] = std::sin(0.5 * yaw);
      plant_->Forward();
      Observe(g, 0.1);
    }
    status_.u_y = Mode::kP;
  };
  for (const auto& [to_deg, mode, passes] :
       {std::tuple{120.0, Mode::kD, true}, std::tuple{120.0, Mode::kP, false}, std::tuple{60.0, Mode::kD, false}}) {
    auto g = MakeTask();
    PlaceBox(0.0, 0.0, 0.0);
    turn_robot(g.get(), to_deg, mode);
    Observe(g.get(), 3.5);
    EXPECT_EQ(g->Settled() != nullptr, passes) << to_deg << " deg";
    const GradeReport r = Finish(g.get());
    EXPECT_EQ(Crit(r, "turned_beyond_reach").pass, passes) << to_deg << " deg";
    EXPECT_NEAR(Metric(r, "yaw_d_turn_max_deg"), mode == Mode::kD ? to_deg : 0.0, 0.01);
    EXPECT_DOUBLE_EQ(Crit(r, "turned_beyond_reach").limit, 90.0);
    // The grader's controller here never switched: the stop cannot be judged, so it fails.
    EXPECT_FALSE(Crit(r, "heading_kept_at_stop").pass);
    EXPECT_EQ(Crit(r, "heading_kept_at_stop").reason, "no pi_y D->P switch happened");
  }
  // Without the key neither criterion is graded; the metrics are there.
  settings_.turn_beyond_deg = -1.0;
  const GradeReport r = GradeAt(0.0, 0.0, 0.0);
  for (const auto& c : r.criteria) {
    EXPECT_NE(c.name, "turned_beyond_reach");
    EXPECT_NE(c.name, "heading_kept_at_stop");
  }
  EXPECT_NEAR(Metric(r, "yaw_stop_jump_max_deg"), 0.0, 1e-12);
}

TEST(SlotScenarioTest, GradingKeysAreTheTasksWithTheirDefaults) {
  const scenario::Scenario s = scenario::LoadScenario(
      "", {"task=box_slot", "grading.fidelity=true", "grading.seat_tol_m=0.02", "grading.time_limit_s=45",
           "grading.rest_speed_m_s=0.02", "grading.slot_tol_m=0.001", "grading.fidelity_r=0.7"});
  EXPECT_EQ(s.task, "box_slot");
  const Settings* g = scenario::TaskValues<Settings>(s);
  ASSERT_NE(g, nullptr);
  EXPECT_TRUE(g->fidelity);
  EXPECT_DOUBLE_EQ(g->seat_tol_m, 0.02);
  EXPECT_DOUBLE_EQ(g->time_limit_s, 45.0);
  EXPECT_DOUBLE_EQ(g->rest_speed_m_s, 0.02);
  EXPECT_DOUBLE_EQ(g->slot_tol_m, 0.001);
  EXPECT_DOUBLE_EQ(g->fidelity_limits.r, 0.7);
  const scenario::Scenario defaults = scenario::LoadScenario("", {"task=box_slot"});  // owns its settings
  const Settings* d = scenario::TaskValues<Settings>(defaults);
  ASSERT_NE(d, nullptr);
  EXPECT_FALSE(d->fidelity);
  EXPECT_DOUBLE_EQ(d->seat_tol_m, 0.03);
  EXPECT_DOUBLE_EQ(d->rest_speed_m_s, 0.01);
  EXPECT_LT(d->time_limit_s, 0.0);
  EXPECT_THROW(scenario::LoadScenario("", {"task=box_slot", "grading.seat_tol_m=-0.1"}), InputError);
  EXPECT_THROW(scenario::LoadScenario("", {"task=box_slot", "grading.fidelity=3"}), InputError);
}

}  // namespace
}  // namespace dlmsim::tasks::box_slot
