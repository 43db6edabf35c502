// Draws one state of a run on whatever OpenGL context is current: the world (robot, box,
// slot, bar, collaborator) from a chosen camera, the operator pendulum in an inset, and the
// overlay (time, π_s/π_y/π_A modes, haptic force and moment gauges, hand contact). The
// offscreen renderer (run_renderer.h, OSMesa) and the window viewer (src/viewer, GLFW) both
// draw through it, so the video and the window show the same picture. It needs no GL until
// Paint, which takes the caller's mjrContext.
#ifndef DLMSIM_RENDER_SCENE_PAINTER_H_
#define DLMSIM_RENDER_SCENE_PAINTER_H_

#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "plant/plant.h"

namespace dlmsim::render {

inline constexpr char kFollowCamera[] = "follow";

// The follow camera: a 3/4 view from behind the robot's right (the overview camera's heading),
// looking at its torso, so the box and slot ahead stay in view.
struct FollowCamera {
  double distance_m = 2.0;
  double azimuth_deg = 60.0;
  double elevation_deg = -26.0;  // keeps the horizon (no sky) out of frame
  double lookat_height_m = 0.35;
  double time_constant_s = 0.5;  // exponential smoothing of the look-at point
};

struct PaintSettings {
  std::string camera = kFollowCamera;  // "follow" or a camera of the model
  bool quality = true;                 // shadows, reflections, skybox
  bool inset = true;                   // the operator pendulum inset
  bool overlay = true;                 // text, gauges, contact markers
};

// InputError unless `camera` is "follow" (needs a body base_link) or a camera of `m`.
void CheckCamera(const mjModel* m, const std::string& camera, const std::string& source,
                 const std::string& option = "--camera");

// The mjFONTSCALE_* that suits a frame `height` pixels high.
int FontScale(int height);

// An mjvScene with RAII.
class Scene {
 public:
  Scene(const mjModel* m, int max_geom);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
  mjvScene* get() { return &scn_; }

 private:
  mjvScene scn_;
};

class ScenePainter {
 public:
  // `m` is the run's model (not owned; it must outlive the painter), `source` names it in
  // messages, `hmi_xml` is the operator model drawn in the inset. InputError on an unknown
  // camera or an operator model without its joints.
  ScenePainter(const mjModel* m, const std::string& source, const std::string& hmi_xml, const PaintSettings& settings);
  ~ScenePainter();

  // Draws `d` (mj_forward already run) with its overlay values (sim::OverlayIndex order)
  // into viewport `vp` of the current GL context. `dt_s` is the display time since the last
  // painted frame (the follow camera's smoothing step; 0 snaps it to the robot).
  void Paint(const mjData* d, const double* overlay, const mjrRect& vp, const mjrContext* con, double dt_s);

  // The camera, for a viewer's mouse: with following on, the look-at point tracks the robot
  // and the mouse changes distance, azimuth and elevation around it.
  mjvCamera* camera() { return &cam_; }
  mjvOption* option() { return &opt_; }
  mjvScene* scene();
  bool following() const { return follow_; }
  // Follow the robot (only with a body base_link), or leave the camera where it is (free).
  void SetFollowing(bool on);
  const mjModel* model() const { return m_; }

 private:
  void UpdateCamera(const mjData* d, double dt_s);
  void DrawInset(const double* overlay, const mjrRect& vp, const mjrContext* con);
  void DrawOverlay(const double* overlay, double time_s, const mjrRect& vp, const mjrContext* con);
  void AddContactMarkers(const mjData* d, const double* overlay);

  const mjModel* m_;
  PaintSettings settings_;
  FollowCamera follow_camera_;
  int base_body_ = -1;
  int hand_body_[2] = {-1, -1};
  plant::ModelPtr hmi_model_;
  plant::DataPtr hmi_data_;
  int hmi_pitch_qpos_ = -1, hmi_yaw_qpos_ = -1;
  mjvOption opt_;
  mjvOption hmi_opt_;
  mjvPerturb pert_;
  mjvCamera cam_;
  mjvCamera hmi_cam_;
  bool follow_ = false;
  bool follow_init_ = false;  // the look-at point has been snapped to the robot
  double follow_lookat_[3] = {0, 0, 0};
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<Scene> hmi_scene_;
};

}  // namespace dlmsim::render

#endif  // DLMSIM_RENDER_SCENE_PAINTER_H_
