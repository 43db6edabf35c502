// Draws one logged state of a run: the world (robot, box, slot, bar, collaborator) from a
// chosen camera, the operator pendulum in an inset, and the overlay (time, π_s/π_y/π_A
// modes, haptic force and moment gauges, hand contact). The run's compiled model
// (RUN_DIR/model.xml) is replayed through mj_forward; nothing here touches a live run.
#ifndef DLMSIM_RENDER_RUN_RENDERER_H_
#define DLMSIM_RENDER_RUN_RENDERER_H_

#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "plant/plant.h"
#include "render/ffmpeg_encoder.h"
#include "render/gl_context.h"
#include "sim/state_log.h"

namespace dlmsim::render {

inline constexpr char kFollowCamera[] = "follow";

struct RenderSettings {
  int width = 0;   // 0: the model's <visual><global offwidth>
  int height = 0;  // 0: the model's offheight
  Preset preset = Preset::kQuality;
  std::string camera = kFollowCamera;  // "follow" or a camera of the model
  bool inset = true;                   // the operator pendulum inset
  bool overlay = true;                 // text, gauges, contact markers
};

// InputError unless `camera` is "follow" (needs a body base_link) or a camera of `m`.
void CheckCamera(const mjModel* m, const std::string& camera, const std::string& source);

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

// One renderer per thread at a time: its OSMesa context is made current on the thread that
// constructs it, and every call must come from that thread.
class RunRenderer {
 public:
  // Loads both models, checks that the state file matches the run's model and that the
  // camera exists (InputError otherwise), and builds the GL context.
  RunRenderer(const std::string& model_xml, const std::string& hmi_xml, const sim::StateHeader& header,
              const RenderSettings& settings);
  // The same with the run's model already loaded (this copy is edited: offscreen size, samples).
  RunRenderer(plant::ModelPtr model, const std::string& model_xml, const std::string& hmi_xml,
              const sim::StateHeader& header, const RenderSettings& settings);

  int width() const { return width_; }
  int height() const { return height_; }

  // Replays frame `i` of `states` and draws it into the offscreen buffer. `dt_s` is the
  // video time since the previous drawn frame (the follow camera's smoothing step; 0 on
  // the first frame snaps the camera to the robot).
  void Draw(const sim::StateFile& states, std::size_t i, double dt_s);
  // Reads the drawn frame: width × height RGB, bottom row first.
  void ReadPixels(unsigned char* rgb);

  // The pieces, for the benchmark's plain mjv_updateScene/mjr_render/mjr_readPixels loop.
  const mjModel* model() const { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjrContext* context() const { return con_->get(); }
  mjvScene* scene() { return scene_->get(); }
  const mjvOption* option() const { return &opt_; }
  mjvCamera* camera() { return &cam_; }

 private:
  void UpdateCamera(double dt_s);
  void DrawInset(const double* overlay, const mjrRect& vp);
  void DrawOverlay(const double* overlay, double time_s, const mjrRect& vp);
  void AddContactMarkers(const double* overlay);

  RenderSettings settings_;
  sim::StateHeader header_;  // the layout Draw() accepts
  plant::ModelPtr model_;
  plant::DataPtr data_;
  plant::ModelPtr hmi_model_;
  plant::DataPtr hmi_data_;
  int width_ = 0, height_ = 0;
  int base_body_ = -1;
  int hand_body_[2] = {-1, -1};
  int hmi_pitch_qpos_ = -1, hmi_yaw_qpos_ = -1;
  mjvOption opt_;
  mjvOption hmi_opt_;
  mjvPerturb pert_;
  mjvCamera cam_;
  mjvCamera hmi_cam_;
  bool follow_ = false;
  double follow_lookat_[3] = {0, 0, 0};
  // Members are destroyed in reverse order: the mjrContext before the GL context it lives in.
  std::unique_ptr<OsMesaContext> gl_;
  std::unique_ptr<MjrContext> con_;
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<Scene> hmi_scene_;
};

}  // namespace dlmsim::render

#endif  // DLMSIM_RENDER_RUN_RENDERER_H_
