#include "world/scene.h"

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace dlmsim::world {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

void YawQuat(double yaw_rad, mjtNum* q) {
  q[0] = std::cos(0.5 * yaw_rad);
  q[1] = 0.0;
  q[2] = 0.0;
  q[3] = std::sin(0.5 * yaw_rad);
}

void SceneSettings::Declare(Schema* k) {
  k->Enum("world.scene", &scene, {kSceneNames.begin(), kSceneNames.end()});
  k->Vec3("world.robot.pose", &robot_pose, -1e3, 1e3);
  k->Number("world.robot.hand_friction", &robot_hand_friction, 0.0, 2.0);
  k->Number("world.box.mass_kg", &box.mass_kg, 0.1, 100.0);
  k->Number("world.box.friction", &box.friction, 0.0, 2.0);
  k->Vec3("world.box.pose", &box.pose, -1e3, 1e3);
  k->Vec3("world.slot.pose", &slot_pose, -1e3, 1e3);
  k->Vec3("world.obstacle.pose", &obstacle_pose, -1e3, 1e3);
  k->Vec3("world.wall.pose", &wall_pose, -1e3, 1e3);
}

SceneIndex ResolveScene(const mjModel* m) {
  SceneIndex w;
  w.box_body = mj_name2id(m, mjOBJ_BODY, "box");
  w.box_geom = mj_name2id(m, mjOBJ_GEOM, "box_geom");
  if (w.box_body >= 0) {
    const int j = mj_name2id(m, mjOBJ_JOINT, "box_root");
    if (j >= 0) {
      w.box_qpos = m->jnt_qposadr[j];
      w.box_qvel = m->jnt_dofadr[j];
    }
  }
  w.slot_body = mj_name2id(m, mjOBJ_BODY, "slot");
  w.obstacle_body = mj_name2id(m, mjOBJ_BODY, "obstacle");
  w.wall_body = mj_name2id(m, mjOBJ_BODY, "wall");
  w.floor_geom = mj_name2id(m, mjOBJ_GEOM, "floor");
  w.bar_body = mj_name2id(m, mjOBJ_BODY, "bar");
  if (w.bar_body >= 0) {
    const int j = mj_name2id(m, mjOBJ_JOINT, "bar_root");
    if (j >= 0) {
      w.bar_qpos = m->jnt_qposadr[j];
      w.bar_qvel = m->jnt_dofadr[j];
    }
    w.bar_handle_site[0] = mj_name2id(m, mjOBJ_SITE, "bar_handle_left");
    w.bar_handle_site[1] = mj_name2id(m, mjOBJ_SITE, "bar_handle_right");
    w.bar_centre_site = mj_name2id(m, mjOBJ_SITE, "bar_centre");
    w.bar_grip_site = mj_name2id(m, mjOBJ_SITE, "bar_far_end");
    w.latch_eq[0] = mj_name2id(m, mjOBJ_EQUALITY, "latch_left");
    w.latch_eq[1] = mj_name2id(m, mjOBJ_EQUALITY, "latch_right");
  }
  w.collaborator_body = mj_name2id(m, mjOBJ_BODY, "collaborator_hand");
  if (w.collaborator_body >= 0) w.collaborator_mocap = m->body_mocapid[w.collaborator_body];
  return w;
}

bool Latched(const mjModel* m, const SceneIndex& w) {
  return w.latch_eq[0] >= 0 && w.latch_eq[1] >= 0 && m->eq_active[w.latch_eq[0]] && m->eq_active[w.latch_eq[1]];
}

SceneIndex SetUpScene(const SceneSettings& s, plant::Plant* plant, SceneEditor* task) {
  mjModel* m = plant->mutable_model();
  mjData* d = plant->mutable_data();
  const SceneIndex w = ResolveScene(m);
  const auto& ri = plant->index();
  // Model edits first: mj_setConst recomputes derived constants and uses d as scratch.
  if (w.box_body >= 0) {
    if (w.box_qpos < 0 || w.box_geom < 0)
      throw InputError("scene: body 'box' needs joint 'box_root' and geom 'box_geom'");
    // Mass: scale the inertia with it (same shape, uniform density).
    const double ratio = s.box.mass_kg / m->body_mass[w.box_body];
    m->body_mass[w.box_body] = s.box.mass_kg;
    for (int i = 0; i < 3; ++i) m->body_inertia[3 * w.box_body + i] *= ratio;
    m->geom_friction[3 * w.box_geom] = s.box.friction;
  }
  if (!std::isnan(s.robot_hand_friction)) {
    // Every geom of the hand bodies (their priority makes a hand contact take this value).
    for (int g = 0; g < m->ngeom; ++g) {
      for (const int hand : ri.hand_body) {
        if (m->geom_bodyid[g] == hand) m->geom_friction[3 * g] = s.robot_hand_friction;
      }
    }
  }
  auto place_static = [&](int body, const std::array<double, 3>& pose) {
    if (body < 0) return;
    m->body_pos[3 * body + 0] = pose[0];
    m->body_pos[3 * body + 1] = pose[1];
    YawQuat(pose[2] * kDeg, m->body_quat + 4 * body);
  };
  place_static(w.slot_body, s.slot_pose);
  place_static(w.obstacle_body, s.obstacle_pose);
  place_static(w.wall_body, s.wall_pose);
  if (task) task->EditModel(m, w);
  mj_setConst(m, d);
  mj_resetData(m, d);
  // Robot start pose: wheels on the floor, upright, heading yaw.
  mjtNum* root = d->qpos + ri.root_qpos;
  root[0] = s.robot_pose[0];
  root[1] = s.robot_pose[1];
  root[2] = m->body_pos[3 * ri.root_body + 2];  // the generated base height (wheel radius)
  YawQuat(s.robot_pose[2] * kDeg, root + 3);
  if (w.box_body >= 0) {
    mjtNum* bq = d->qpos + w.box_qpos;
    bq[0] = s.box.pose[0];
    bq[1] = s.box.pose[1];
    bq[2] = m->geom_size[3 * w.box_geom + 2];  // resting on the floor
    YawQuat(s.box.pose[2] * kDeg, bq + 3);
  }
  if (task) task->PlaceState(m, d, w);
  plant->Forward();
  return w;
}

}  // namespace dlmsim::world
