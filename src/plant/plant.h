// The simulated robot and its world: owns mjModel/mjData, steps physics at 1 ms, turns
// MuJoCo's sensors into a RobotSensors value and a Command into motor torques.
// Only the plant, the world setup and the grader see MuJoCo; controllers never do.
#ifndef DLMSIM_PLANT_PLANT_H_
#define DLMSIM_PLANT_PLANT_H_

#include <array>
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "core/types.h"

namespace dlmsim::plant {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Loads an MJCF file; throws InputError with MuJoCo's message and the file on failure.
ModelPtr LoadModel(const std::string& path);

// Indices into the model of everything the plant reads or writes, resolved once.
struct RobotIndex {
  int root_body = -1;
  int torso_body = -1;
  int root_qpos = -1;  // adr of the free joint in qpos (7) and qvel (6)
  int root_qvel = -1;
  std::array<int, 2> wheel_act{};
  std::array<std::array<int, kArmJoints>, kArms> arm_act{};
  std::array<std::array<int, kArmJoints>, kArms> arm_qpos{};  // qpos adr of each arm joint
  std::array<std::array<int, kArmJoints>, kArms> arm_qvel{};
  std::array<int, 2> wheel_qpos{};
  std::array<int, 2> wheel_qvel{};
  int imu_quat = -1;  // sensor adr
  int imu_gyro = -1;
  std::array<int, 2> wheel_pos{}, wheel_vel{}, wheel_torque{};
  std::array<std::array<int, kArmJoints>, kArms> arm_pos{}, arm_vel{}, arm_torque{};
  std::array<std::array<int, kTouchAxes>, kArms> touch{};
  std::array<double, 2> wheel_limit_nm{};
  // The wheel drivers' speed limits (rad/s; infinite when the model gives none).
  std::array<double, 2> wheel_max_speed_rad_s{};
  std::array<std::array<double, kArmJoints>, kArms> arm_limit_nm{};
  std::array<int, kArms> hand_body{};
  std::array<int, kArms> latch_eq{-1, -1};  // the hands' grip constraints, where a scene has them
};

// Names the plant requires in a model; a missing one is an InputError naming it.
inline constexpr std::array<const char*, 2> kWheelJoints = {"l_wheel_joint", "r_wheel_joint"};
inline constexpr std::array<std::array<const char*, kArmJoints>, kArms> kArmJointNames = {{
    {"l_shoulder_yaw", "l_shoulder_roll", "l_shoulder_pitch", "l_elbow"},
    {"r_shoulder_yaw", "r_shoulder_roll", "r_shoulder_pitch", "r_elbow"},
}};
inline constexpr std::array<const char*, kArms> kHandLinks = {"l_hand", "r_hand"};
// Optional: equality constraints that close a hand's grip (the carry scene's latches).
inline constexpr std::array<const char*, kArms> kLatchNames = {"latch_left", "latch_right"};

RobotIndex ResolveRobot(const mjModel* m, const std::string& source);

class Plant {
 public:
  // Takes ownership of a compiled model (each run its own copy: scenario edits mutate it).
  Plant(ModelPtr model, const std::string& source);

  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  // Writes the command, clamped to the motor limits, and advances physics by one step.
  void Step(const Command& command);
  // Sensor read-out after the last step (or Forward()). No allocation.
  void ReadSensors(RobotSensors* out) const;
  // Recompute derived quantities after a state edit (world setup, reset).
  void Forward();

  const mjModel* model() const { return model_.get(); }
  mjModel* mutable_model() { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  mjData* mutable_data() { return data_.get(); }
  const RobotIndex& index() const { return index_; }
  double time_s() const { return data_->time; }
  // The command after clamping, as applied in the last Step().
  const Command& applied() const { return applied_; }

 private:
  ModelPtr model_;
  DataPtr data_;
  RobotIndex index_;
  Command applied_;
};

}  // namespace dlmsim::plant

#endif  // DLMSIM_PLANT_PLANT_H_
