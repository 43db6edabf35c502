// Plant: sensor read-out matches the simulated state, commands are clamped to motor limits,
// and the tactile hands report contact on the face that touches.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "plant/plant.h"
#include "scratch_dir.h"
#include "test_paths.h"

namespace dlmsim::plant {
namespace {

Plant MakePlant() {
  const std::string path = dlmsim::testing::ModelDir() + "/scene_box.xml";
  return Plant(LoadModel(path), path);
}

TEST(PlantTest, ImuReportsPitchAndYawOfTheBase) {
  Plant p = MakePlant();
  mjData* d = p.mutable_data();
  const auto& ri = p.index();
  // Yaw 0.7 then pitch 0.2 (about the body's own y axis).
  const double yaw = 0.7, pitch = 0.2;
  mjtNum qy[4] = {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
  mjtNum qp[4] = {std::cos(pitch / 2), 0, std::sin(pitch / 2), 0};
  mju_mulQuat(d->qpos + ri.root_qpos + 3, qy, qp);
  d->qvel[ri.root_qvel + 4] = 0.3;  // body-frame pitch rate
  p.Forward();
  RobotSensors s;
  p.ReadSensors(&s);
  EXPECT_NEAR(s.yaw_rad, yaw, 1e-9);
  EXPECT_NEAR(s.pitch_rad, pitch, 1e-9);
  EXPECT_NEAR(s.roll_rad, 0.0, 1e-9);
  EXPECT_NEAR(s.pitch_rate_rad_s, 0.3, 1e-9);
}

TEST(PlantTest, CommandsAreClampedToTheMotorLimits) {
  Plant p = MakePlant();
  Command c;
  c.wheel_torque_nm = {100.0, -100.0};
  c.arm_torque_nm[0] = {50.0, -50.0, 50.0, 50.0};
  c.arm_torque_nm[1][3] = std::nan("");
  p.Step(c);
  EXPECT_DOUBLE_EQ(p.applied().wheel_torque_nm[0], 7.0);
  EXPECT_DOUBLE_EQ(p.applied().wheel_torque_nm[1], -7.0);
  EXPECT_DOUBLE_EQ(p.applied().arm_torque_nm[0][0], 20.0);
  EXPECT_DOUBLE_EQ(p.applied().arm_torque_nm[0][1], -20.0);
  EXPECT_DOUBLE_EQ(p.applied().arm_torque_nm[0][3], 10.0);
  EXPECT_DOUBLE_EQ(p.applied().arm_torque_nm[1][3], 0.0);  // a NaN never reaches the motor
}

TEST(PlantTest, AWheelOffTheGroundRunsAtItsDriversSpeedLimit) {
  // The robot dropped from 2 m: its wheels spin free for 0.3 s at full drive torque. An ideal
  // torque source would wind them past 2000 rad/s (the runaway bound); the driver holds them
  // at the URDF's <limit velocity> of 60 rad/s, and braking torque is never cut.
  Plant p = MakePlant();
  const auto& ri = p.index();
  ASSERT_DOUBLE_EQ(ri.wheel_max_speed_rad_s[0], 60.0);
  p.mutable_data()->qpos[ri.root_qpos + 2] += 2.0;
  p.Forward();
  Command c;
  c.wheel_torque_nm = {7.0, -7.0};
  for (int i = 0; i < 300; ++i) p.Step(c);
  for (int w = 0; w < 2; ++w) {
    const double speed = std::abs(p.data()->qvel[ri.wheel_qvel[w]]);
    EXPECT_GT(speed, 0.8 * 60.0) << "wheel " << w;
    EXPECT_LE(speed, 60.0 * 1.001) << "wheel " << w;
  }
  c.wheel_torque_nm = {-7.0, 7.0};
  p.Step(c);
  EXPECT_DOUBLE_EQ(p.applied().wheel_torque_nm[0], -7.0);
  EXPECT_DOUBLE_EQ(p.applied().wheel_torque_nm[1], 7.0);
}

TEST(PlantTest, MeasuredMotorTorqueIsTheAppliedTorque) {
  Plant p = MakePlant();
  Command c;
  c.wheel_torque_nm = {0.5, -0.25};
  c.arm_torque_nm[1][2] = 1.5;
  p.Step(c);
  p.Step(c);
  RobotSensors s;
  p.ReadSensors(&s);
  EXPECT_NEAR(s.wheel_torque_nm[0], 0.5, 1e-12);
  EXPECT_NEAR(s.wheel_torque_nm[1], -0.25, 1e-12);
  EXPECT_NEAR(s.arm_torque_nm[1][2], 1.5, 1e-12);
}

TEST(PlantTest, TouchSensorsSeeTheFacePressedIntoTheBox) {
  Plant p = MakePlant();
  mjModel* m = p.mutable_model();
  mjData* d = p.mutable_data();
  p.Forward();
  const int box = mj_name2id(m, mjOBJ_JOINT, "box_root");
  const int hand = p.index().hand_body[0];
  // The box on the floor with its -x face pressed 1 mm into the left hand's +x side.
  double* bq = d->qpos + m->jnt_qposadr[box];
  bq[0] = d->xpos[3 * hand] + 0.025 + 0.2 - 0.001;
  bq[1] = d->xpos[3 * hand + 1];
  bq[2] = 0.15;
  p.Forward();
  RobotSensors s;
  p.ReadSensors(&s);
  EXPECT_GT(s.touch_n[0][0], 0.0);
  EXPECT_EQ(s.touch_n[0][1], 0.0);
  EXPECT_EQ(s.touch_n[0][2], 0.0);
  EXPECT_EQ(s.touch_n[1][0], 0.0);  // the right hand touches nothing
}

TEST(PlantTest, TouchSensorsCoverTheHandsEdges) {
  // A box corner edge pressed into the left hand at 45° between +x and −z (a hand pushing
  // down and forward onto an edge) is felt: the tactile arrays leave no gap on the sphere.
  Plant p = MakePlant();
  mjModel* m = p.mutable_model();
  mjData* d = p.mutable_data();
  p.Forward();
  const int box = mj_name2id(m, mjOBJ_JOINT, "box_root");
  const int hand = p.index().hand_body[0];
  const double* h = d->xpos + 3 * hand;
  const double* r = d->xmat + 9 * hand;  // hand axes (columns) in the world
  // Contact direction n = (x − z)/√2 in the hand frame, 1 mm deep; the box's top back edge
  // (x = −0.2, z = +0.15 in the box frame) goes there, the box turned so the edge is square.
  const double c = std::sqrt(0.5);
  double n_world[3];
  for (int k = 0; k < 3; ++k) n_world[k] = r[3 * k + 0] * c - r[3 * k + 2] * c;
  const double depth = 0.025 - 0.001;
  double* bq = d->qpos + m->jnt_qposadr[box];
  bq[0] = h[0] + depth * n_world[0] + 0.2;
  bq[1] = h[1] + depth * n_world[1];
  bq[2] = h[2] + depth * n_world[2] - 0.15;
  p.Forward();
  RobotSensors s;
  p.ReadSensors(&s);
  EXPECT_GT(s.touch_n[0][0] + s.touch_n[0][2], 0.0);
}

TEST(PlantTest, MissingModelPartsAreNamed) {
  const std::string xml = dlmsim::testing::ModelDir() + "/hmi.xml";
  try {
    Plant p(LoadModel(xml), xml);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("base_link"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadModel("/nonexistent/model.xml"), InputError);
}

TEST(PlantTest, AModelMuJoCoRejectsIsAnInputErrorWithItsMessageAndTheFile) {
  const dlmsim::testing::ScratchDir scratch("plant_test");
  const std::string path =
      scratch.Write("bad.xml", "<mujoco><worldbody><geom type=\"sphere\" size=\"-1\"/></worldbody>\n");  // unclosed
  try {
    LoadModel(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("MuJoCo rejected the model"), std::string::npos) << what;
    EXPECT_GT(what.size(), path.size() + 30) << "MuJoCo's own message is missing: " << what;
  }
}

}  // namespace
}  // namespace dlmsim::plant
