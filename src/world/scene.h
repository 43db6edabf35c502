// The scene a run takes place in (models/scene_<name>.xml): the floor, the robot and the
// props the scene holds — a box, a slot bay, a wall and an obstacle (scene "box"); a bar, its
// latches and the collaborator's hand (scene "carry"). This room knows where each prop is in
// the compiled model, puts the scene's settings into the plant's own model copy, and tells
// what the world looks like (to the pilot's eyes and to the log). What a task adds to the
// scene (the collaborator's actions, the bar's set-up) lives with the task (src/tasks/).
#ifndef DLMSIM_WORLD_SCENE_H_
#define DLMSIM_WORLD_SCENE_H_

#include <array>
#include <limits>
#include <string>

#include <mujoco/mujoco.h>

#include "core/schema.h"
#include "plant/plant.h"

namespace dlmsim::world {

struct BoxSettings {
  double mass_kg = 10.5;
  double friction = 0.35;
  std::array<double, 3> pose{0.7, 0.0, 0.0};  // x, y, yaw_deg
};

// The world.* keys every scenario has.
struct SceneSettings {
  std::string scene = "box";                        // models/scene_<scene>.xml
  std::array<double, 3> robot_pose{0.0, 0.0, 0.0};  // x, y, yaw_deg
  // The hands' friction on what they touch (world.robot.hand_friction), to measure another
  // hand surface without regenerating the robot model; unset (NaN): the model's own
  // (src/plant/urdf_to_mjcf.h, docs/contact_physics.md).
  double robot_hand_friction = std::numeric_limits<double>::quiet_NaN();
  BoxSettings box;
  std::array<double, 3> slot_pose{2.5, 0.7, 25.0};
  std::array<double, 3> obstacle_pose{0.0, -20.0, 0.0};
  std::array<double, 3> wall_pose{0.0, 20.0, 0.0};  // a fixed wall (parked out of the way)

  void Declare(Schema* k);
};

inline constexpr std::array<const char*, 2> kSceneNames = {"box", "carry"};

// Ids of the scene's props in the compiled model (−1 where a scene has none).
struct SceneIndex {
  int box_body = -1, box_geom = -1, box_qpos = -1, box_qvel = -1;
  int slot_body = -1, obstacle_body = -1, wall_body = -1;
  int floor_geom = -1;
  // Collaborative carry (scene "carry"): the bar, its sites, the collaborator's mocap hand
  // and the two latch constraints.
  int bar_body = -1, bar_qpos = -1, bar_qvel = -1;
  std::array<int, 2> bar_handle_site{-1, -1};  // left, right
  int bar_centre_site = -1, bar_grip_site = -1;
  int collaborator_body = -1, collaborator_mocap = -1;
  std::array<int, 2> latch_eq{-1, -1};  // left, right
};

SceneIndex ResolveScene(const mjModel* m);

// What a task does to the scene while it is set up (src/tasks/task.h implements it).
class SceneEditor {
 public:
  virtual ~SceneEditor() = default;
  // Model edits, before mj_setConst (masses, which constraints start on). Throws InputError.
  virtual void EditModel(mjModel* /*m*/, const SceneIndex& /*scene*/) {}
  // State edits after mj_resetData (where the task's props start).
  virtual void PlaceState(const mjModel* /*m*/, mjData* /*d*/, const SceneIndex& /*scene*/) {}
};

// Puts the settings (and the task's edits) into the plant's model and state, then calls
// mj_forward. Throws InputError for a scene whose props lack what the settings need.
SceneIndex SetUpScene(const SceneSettings& s, plant::Plant* plant, SceneEditor* task);

// The yaw (rad) of a free body's quaternion (w, x, y, z) about world z, for an upright body.
inline double QuatYaw(const mjtNum* q) { return 2.0 * std::atan2(q[3], q[0]); }
// The quaternion of a rotation by yaw_rad about world z.
void YawQuat(double yaw_rad, mjtNum* q);

// Both latches closed (world truth: the constraints are on). False in a scene without them.
bool Latched(const mjModel* m, const SceneIndex& w);

}  // namespace dlmsim::world

#endif  // DLMSIM_WORLD_SCENE_H_
