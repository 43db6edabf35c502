// World setup: puts a scenario's world into the plant's own mjModel/mjData copy (box mass,
// friction and pose, slot and obstacle poses, the robot's start pose).
#ifndef DLMSIM_SCENARIO_WORLD_H_
#define DLMSIM_SCENARIO_WORLD_H_

#include "plant/plant.h"
#include "scenario/scenario.h"

namespace dlmsim::scenario {

// Ids of the world's objects in the compiled scene (-1 where a scene has none).
struct WorldIndex {
  int box_body = -1, box_geom = -1, box_qpos = -1, box_qvel = -1;
  int slot_body = -1, obstacle_body = -1, wall_body = -1;
  int floor_geom = -1;
  // Collaborative carry (scene "carry"): the bar, its sites, the collaborator's mocap hand
  // and the two latch constraints.
  int bar_body = -1, bar_qpos = -1, bar_qvel = -1;
  int bar_handle_site[2] = {-1, -1};  // left, right
  int bar_centre_site = -1, bar_grip_site = -1;
  int collaborator_body = -1, collaborator_mocap = -1;
  int latch_eq[2] = {-1, -1};  // left, right
};

WorldIndex ResolveWorld(const mjModel* m);

// Applies the scenario and calls mj_forward. Throws InputError for settings the scene lacks.
void SetUpWorld(const Scenario& s, plant::Plant* plant, WorldIndex* index);

}  // namespace dlmsim::scenario

#endif  // DLMSIM_SCENARIO_WORLD_H_
