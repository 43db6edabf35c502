#include "plant/plant.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace dlmsim::plant {
namespace {

constexpr double kSpeedTaper = 0.2;  // share of a driver's speed limit over which drive torque fades

int Require(const mjModel* m, mjtObj type, const std::string& name, const char* what, const std::string& source) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw InputError(source + ": model is missing required " + what + " '" + name + "'");
  return id;
}

int SensorAdr(const mjModel* m, const std::string& name, const std::string& source) {
  return m->sensor_adr[Require(m, mjOBJ_SENSOR, name, "sensor", source)];
}

}  // namespace

ModelPtr LoadModel(const std::string& path) {
  char error[1024] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (!m) throw InputError(path + ": MuJoCo rejected the model: " + error);
  return ModelPtr(m);
}

RobotIndex ResolveRobot(const mjModel* m, const std::string& source) {
  RobotIndex ix;
  ix.root_body = Require(m, mjOBJ_BODY, "base_link", "body", source);
  ix.torso_body = Require(m, mjOBJ_BODY, "torso", "body", source);
  const int root_joint = Require(m, mjOBJ_JOINT, "root", "joint", source);
  if (m->jnt_type[root_joint] != mjJNT_FREE) throw InputError(source + ": joint 'root' must be a free joint");
  ix.root_qpos = m->jnt_qposadr[root_joint];
  ix.root_qvel = m->jnt_dofadr[root_joint];
  for (int w = 0; w < 2; ++w) {
    const std::string j = kWheelJoints[w];
    const int jid = Require(m, mjOBJ_JOINT, j, "joint", source);
    ix.wheel_qpos[w] = m->jnt_qposadr[jid];
    ix.wheel_qvel[w] = m->jnt_dofadr[jid];
    ix.wheel_act[w] = Require(m, mjOBJ_ACTUATOR, j + "_motor", "actuator", source);
    ix.wheel_pos[w] = SensorAdr(m, j + "_pos", source);
    ix.wheel_vel[w] = SensorAdr(m, j + "_vel", source);
    ix.wheel_torque[w] = SensorAdr(m, j + "_torque", source);
    ix.wheel_limit_nm[w] = m->actuator_ctrlrange[2 * ix.wheel_act[w] + 1];
    const int speed = mj_name2id(m, mjOBJ_NUMERIC, (j + "_max_speed").c_str());
    ix.wheel_max_speed_rad_s[w] =
        speed >= 0 && m->numeric_size[speed] >= 1 && m->numeric_data[m->numeric_adr[speed]] > 0.0
            ? m->numeric_data[m->numeric_adr[speed]]
            : std::numeric_limits<double>::infinity();
  }
  for (int a = 0; a < kArms; ++a) {
    for (int k = 0; k < kArmJoints; ++k) {
      const std::string j = kArmJointNames[a][k];
      const int jid = Require(m, mjOBJ_JOINT, j, "joint", source);
      ix.arm_qpos[a][k] = m->jnt_qposadr[jid];
      ix.arm_qvel[a][k] = m->jnt_dofadr[jid];
      ix.arm_act[a][k] = Require(m, mjOBJ_ACTUATOR, j + "_motor", "actuator", source);
      ix.arm_pos[a][k] = SensorAdr(m, j + "_pos", source);
      ix.arm_vel[a][k] = SensorAdr(m, j + "_vel", source);
      ix.arm_torque[a][k] = SensorAdr(m, j + "_torque", source);
      ix.arm_limit_nm[a][k] = m->actuator_ctrlrange[2 * ix.arm_act[a][k] + 1];
    }
    const std::string hand = kHandLinks[a];
    ix.hand_body[a] = Require(m, mjOBJ_BODY, hand, "body", source);
    ix.latch_eq[a] = mj_name2id(m, mjOBJ_EQUALITY, kLatchNames[a]);
    const char* axes[kTouchAxes] = {"x", "y", "z"};
    for (int t = 0; t < kTouchAxes; ++t) ix.touch[a][t] = SensorAdr(m, hand + "_touch_" + axes[t], source);
  }
  ix.imu_quat = SensorAdr(m, "imu_quat", source);
  ix.imu_gyro = SensorAdr(m, "imu_gyro", source);
  return ix;
}

Plant::Plant(ModelPtr model, const std::string& source)
    : model_(std::move(model)), data_(mj_makeData(model_.get())), index_(ResolveRobot(model_.get(), source)) {
  if (!data_) throw RuntimeError(source + ": MuJoCo could not allocate mjData");
  mj_forward(model_.get(), data_.get());
}

void Plant::Forward() { mj_forward(model_.get(), data_.get()); }

void Plant::Step(const Command& command) {
  mjData* d = data_.get();
  for (int w = 0; w < 2; ++w) {
    const double lim = index_.wheel_limit_nm[w];
    const double tau = std::isfinite(command.wheel_torque_nm[w]) ? command.wheel_torque_nm[w] : 0.0;
    // The driver's speed limit: torque that drives the wheel faster tapers to zero over the
    // last kSpeedTaper of the limit (braking torque is never cut). A wheel off the ground
    // then runs at its limit, as a real one does, instead of winding up without bound.
    const double speed = d->qvel[index_.wheel_qvel[w]];
    const double max_speed = index_.wheel_max_speed_rad_s[w];
    const double drive =
        tau * speed > 0.0 ? std::clamp((max_speed - std::abs(speed)) / (kSpeedTaper * max_speed), 0.0, 1.0) : 1.0;
    applied_.wheel_torque_nm[w] = std::clamp(drive * tau, -lim, lim);
    d->ctrl[index_.wheel_act[w]] = applied_.wheel_torque_nm[w];
  }
  for (int a = 0; a < kArms; ++a) {
    for (int k = 0; k < kArmJoints; ++k) {
      const double lim = index_.arm_limit_nm[a][k];
      const double tau = std::isfinite(command.arm_torque_nm[a][k]) ? command.arm_torque_nm[a][k] : 0.0;
      applied_.arm_torque_nm[a][k] = std::clamp(tau, -lim, lim);
      d->ctrl[index_.arm_act[a][k]] = applied_.arm_torque_nm[a][k];
    }
  }
  mj_step(model_.get(), d);
}

void Plant::ReadSensors(RobotSensors* out) const {
  const mjData* d = data_.get();
  const mjtNum* s = d->sensordata;
  out->time_s = d->time;
  // Orientation from the IMU quaternion (w x y z): yaw of the body x axis, pitch of the body
  // z axis toward the heading, roll across it.
  const mjtNum* q = s + index_.imu_quat;
  mjtNum mat[9];
  mju_quat2Mat(mat, q);
  // Columns of mat are the body axes in world coordinates.
  const double xb_x = mat[0], xb_y = mat[3];
  const double zb_x = mat[2], zb_y = mat[5], zb_z = mat[8];
  const double yaw = std::atan2(xb_y, xb_x);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  const double z_fwd = cy * zb_x + sy * zb_y;    // body z toward the heading
  const double z_left = -sy * zb_x + cy * zb_y;  // body z to the left
  out->yaw_rad = yaw;
  out->pitch_rad = std::atan2(z_fwd, zb_z);
  out->roll_rad = std::atan2(-z_left, std::sqrt(z_fwd * z_fwd + zb_z * zb_z));
  // Gyro is in the sensor (body) frame; world-z rate is the third row of mat times it.
  const mjtNum* g = s + index_.imu_gyro;
  out->pitch_rate_rad_s = g[1];
  out->yaw_rate_rad_s = mat[6] * g[0] + mat[7] * g[1] + mat[8] * g[2];
  for (int w = 0; w < 2; ++w) {
    out->wheel_angle_rad[w] = s[index_.wheel_pos[w]];
    out->wheel_rate_rad_s[w] = s[index_.wheel_vel[w]];
    out->wheel_torque_nm[w] = s[index_.wheel_torque[w]];
  }
  for (int a = 0; a < kArms; ++a) {
    for (int k = 0; k < kArmJoints; ++k) {
      out->arm_q_rad[a][k] = s[index_.arm_pos[a][k]];
      out->arm_dq_rad_s[a][k] = s[index_.arm_vel[a][k]];
      out->arm_torque_nm[a][k] = s[index_.arm_torque[a][k]];
    }
    for (int t = 0; t < kTouchAxes; ++t) out->touch_n[a][t] = s[index_.touch[a][t]];
    out->grip_closed[a] = index_.latch_eq[a] >= 0 && model_->eq_active[index_.latch_eq[a]];
  }
}

}  // namespace dlmsim::plant
