#include "render/scene_painter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "hmi/operator_pendulum.h"
#include "sim/state_log.h"

namespace dlmsim::render {
namespace {

// Mode colours: P (precision) blue, D (dynamic) orange.
constexpr float kColorP[3] = {0.20f, 0.45f, 0.85f};
constexpr float kColorD[3] = {0.90f, 0.50f, 0.10f};

int RequireJointQpos(const mjModel* m, const char* name, const std::string& source) {
  const int j = mj_name2id(m, mjOBJ_JOINT, name);
  if (j < 0) throw InputError(source + ": the operator model has no joint '" + name + "'");
  return m->jnt_qposadr[j];
}

std::string CameraNames(const mjModel* m) {
  std::string names = kFollowCamera;
  for (int i = 0; i < m->ncam; ++i) {
    const char* n = mj_id2name(m, mjOBJ_CAMERA, i);
    if (n && *n) names += std::string(", ") + n;
  }
  return names;
}

// Gauge: a label chip, then a bar filled from its centre by value / full_scale (clipped to ±1).
void DrawGauge(int x, int y, int label_w, int bar_w, int h, double value, double full_scale, const char* label,
               const mjrContext* con) {
  mjr_label(mjrRect{x, y, label_w, h}, mjFONT_NORMAL, label, 0.1f, 0.1f, 0.1f, 0.7f, 1, 1, 1, con);
  const mjrRect bar = {x + label_w, y, bar_w, h};
  mjr_rectangle(bar, 0.1f, 0.1f, 0.1f, 0.5f);
  const double frac = std::clamp(value / full_scale, -1.0, 1.0);
  const int half = bar.width / 2;
  const int fill = static_cast<int>(std::lround(std::abs(frac) * half));
  if (fill > 0) {
    mjr_rectangle(mjrRect{frac >= 0 ? bar.left + half : bar.left + half - fill, bar.bottom + h / 4, fill, h - h / 2},
                  0.85f, 0.25f, 0.2f, 0.9f);
  }
  mjr_rectangle(mjrRect{bar.left + half, bar.bottom, 1, h}, 1.0f, 1.0f, 1.0f, 1.0f);
}

// Width in pixels of `txt` in the normal font: mjr_label draws no text that does not fit its
// rectangle, so every chip is sized from what it holds.
int TextWidth(const char* txt, const mjrContext* con) {
  int w = 0;
  for (const char* c = txt; *c; ++c) {
    const int i = static_cast<unsigned char>(*c);
    if (i < 127) w += con->charWidth[i];
  }
  return w;
}

}  // namespace

int FontScale(int height) {
  if (height <= 540) return mjFONTSCALE_100;
  if (height <= 900) return mjFONTSCALE_150;
  return mjFONTSCALE_200;
}

void CheckCamera(const mjModel* m, const std::string& camera, const std::string& source, const std::string& option) {
  if (camera == kFollowCamera) {
    if (mj_name2id(m, mjOBJ_BODY, "base_link") < 0) {
      throw InputError(source + ": the follow camera needs a body 'base_link'");
    }
  } else if (mj_name2id(m, mjOBJ_CAMERA, camera.c_str()) < 0) {
    throw InputError(option + ": unknown camera " + Quoted(camera) + " (expected one of: " + CameraNames(m) + ")");
  }
}

Scene::Scene(const mjModel* m, int max_geom) {
  mjv_defaultScene(&scn_);
  mjv_makeScene(m, &scn_, max_geom);
}

Scene::~Scene() { mjv_freeScene(&scn_); }

ScenePainter::ScenePainter(const mjModel* m, const std::string& source, const std::string& hmi_xml,
                           const PaintSettings& settings)
    : m_(m), settings_(settings) {
  mjv_defaultOption(&opt_);
  mjv_defaultPerturb(&pert_);
  mjv_defaultCamera(&cam_);
  CheckCamera(m, settings.camera, source);
  base_body_ = mj_name2id(m, mjOBJ_BODY, "base_link");
  if (settings.camera == kFollowCamera) {
    SetFollowing(true);
    cam_.distance = follow_camera_.distance_m;
    cam_.azimuth = follow_camera_.azimuth_deg;
    cam_.elevation = follow_camera_.elevation_deg;
  } else {
    cam_.type = mjCAMERA_FIXED;
    cam_.fixedcamid = mj_name2id(m, mjOBJ_CAMERA, settings.camera.c_str());
  }
  for (int h = 0; h < 2; ++h) hand_body_[h] = mj_name2id(m, mjOBJ_BODY, plant::kHandLinks[h]);

  hmi_model_ = plant::LoadModel(hmi_xml);
  hmi_data_.reset(mj_makeData(hmi_model_.get()));
  hmi_pitch_qpos_ = RequireJointQpos(hmi_model_.get(), "hmi_pitch", hmi_xml);
  hmi_yaw_qpos_ = RequireJointQpos(hmi_model_.get(), "hmi_yaw", hmi_xml);
  mjv_defaultOption(&hmi_opt_);
  mjv_defaultCamera(&hmi_cam_);
  hmi_cam_.type = mjCAMERA_FREE;
  hmi_cam_.lookat[2] = 0.8;
  hmi_cam_.distance = 3.2;
  hmi_cam_.azimuth = 115.0;  // from the operator's right: pitch reads as a lean
  hmi_cam_.elevation = -12.0;

  scene_ = std::make_unique<Scene>(m, m->ngeom + 200);
  hmi_scene_ = std::make_unique<Scene>(hmi_model_.get(), hmi_model_->ngeom + 50);
  mjvScene* scn = scene_->get();
  scn->flags[mjRND_SHADOW] = settings.quality;
  scn->flags[mjRND_REFLECTION] = settings.quality;
  scn->flags[mjRND_SKYBOX] = settings.quality;
  mjvScene* hscn = hmi_scene_->get();
  hscn->flags[mjRND_SHADOW] = 0;
  hscn->flags[mjRND_REFLECTION] = 0;
  hscn->flags[mjRND_SKYBOX] = 0;  // the inset draws with the world's context: no foreign textures
}

ScenePainter::~ScenePainter() = default;

mjvScene* ScenePainter::scene() { return scene_->get(); }

void ScenePainter::SetFollowing(bool on) {
  if (on && base_body_ < 0) return;
  if (on && !follow_) {
    cam_.type = mjCAMERA_FREE;
    follow_init_ = false;
  }
  follow_ = on;
}

void ScenePainter::UpdateCamera(const mjData* d, double dt_s) {
  if (!follow_) return;
  const double* p = d->xpos + 3 * base_body_;
  const double target[3] = {p[0], p[1], p[2] + follow_camera_.lookat_height_m};
  // Exponential smoothing in display time, so the camera does not shake with the balance loop.
  const double a = dt_s > 0.0 && follow_init_ ? 1.0 - std::exp(-dt_s / follow_camera_.time_constant_s) : 1.0;
  follow_init_ = true;
  for (int k = 0; k < 3; ++k) {
    follow_lookat_[k] += a * (target[k] - follow_lookat_[k]);
    cam_.lookat[k] = follow_lookat_[k];
  }
}

void ScenePainter::AddContactMarkers(const mjData* d, const double* overlay) {
  mjvScene* scn = scene_->get();
  const double contact[2] = {overlay[sim::kOverlayContactLeft], overlay[sim::kOverlayContactRight]};
  for (int h = 0; h < 2; ++h) {
    if (hand_body_[h] < 0 || contact[h] < 0.5 || scn->ngeom >= scn->maxgeom) continue;
    mjvGeom* g = scn->geoms + scn->ngeom++;
    const mjtNum size[3] = {0.045, 0.045, 0.045};
    const float rgba[4] = {0.1f, 0.95f, 0.3f, 0.45f};
    mjv_initGeom(g, mjGEOM_SPHERE, size, d->xpos + 3 * hand_body_[h], nullptr, rgba);
    g->category = mjCAT_DECOR;
  }
}

void ScenePainter::Paint(const mjData* d, const double* overlay, const mjrRect& vp, const mjrContext* con,
                         double dt_s) {
  UpdateCamera(d, dt_s);
  mjvScene* scn = scene_->get();
  // mjv_updateScene only reads mjData; MuJoCo 2.2.2 declares it non-const.
  mjv_updateScene(m_, const_cast<mjData*>(d), &opt_, &pert_, &cam_, mjCAT_ALL, scn);
  if (settings_.overlay) AddContactMarkers(d, overlay);
  mjr_render(vp, scn, con);
  if (settings_.inset) DrawInset(overlay, vp, con);
  if (settings_.overlay) DrawOverlay(overlay, d->time, vp, con);
}

void ScenePainter::DrawInset(const double* overlay, const mjrRect& vp, const mjrContext* con) {
  mjData* hd = hmi_data_.get();
  hd->qpos[hmi_pitch_qpos_] = overlay[sim::kOverlayThetaH];
  hd->qpos[hmi_yaw_qpos_] = overlay[sim::kOverlayPhiH];
  mj_forward(hmi_model_.get(), hd);
  // Bottom-right corner, a third of the frame high, with a thin frame around it.
  const int side = vp.height / 3;
  const int margin = std::max(4, vp.height / 60);
  const mjrRect frame = {vp.left + vp.width - side - margin, vp.bottom + margin, side, side};
  mjr_rectangle(frame, 0.9f, 0.9f, 0.9f, 1.0f);
  const mjrRect inner = {frame.left + 2, frame.bottom + 2, frame.width - 4, frame.height - 4};
  // The HMI model has no textures or meshes, so the world's mjrContext can draw it.
  mjv_updateScene(hmi_model_.get(), hd, &hmi_opt_, &pert_, &hmi_cam_, mjCAT_ALL, hmi_scene_->get());
  mjr_render(inner, hmi_scene_->get(), con);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, inner, "operator", nullptr, con);
}

void ScenePainter::DrawOverlay(const double* overlay, double time_s, const mjrRect& vp, const mjrContext* con) {
  // Few glyphs: llvmpipe draws text glyph by glyph, and the HUD is on every frame.
  char values[96];
  std::snprintf(values, sizeof(values), "%.2f s\n%+.1f N\n%+.2f N m", time_s, overlay[sim::kOverlayForceN],
                overlay[sim::kOverlayMomentNm]);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, vp, "time\nF_xH\nM_zH", values, con);

  // Mode chips, top right: the three mappings, P blue and D orange as in the paper.
  // Chips scale with the frame but never below their text plus a little padding (at 640x360
  // the frame's share is smaller than the font's glyphs, and the labels vanished).
  const int margin = std::max(2, vp.height / 60);
  const int pad = std::max(4, con->charHeight / 3);
  const int text_w = std::max({TextWidth("pi_s D", con), TextWidth("L hand", con), TextWidth("F_xH", con)});
  const int chip_w = std::max(text_w + 2 * pad, std::min(std::max(60, vp.width / 12), (vp.width - 4 * margin) / 5));
  const int chip_h = std::max(con->charHeight + pad, vp.height / 24);
  const char* names[3] = {"pi_s", "pi_y", "pi_A"};
  const double modes[3] = {overlay[sim::kOverlayUs], overlay[sim::kOverlayUy], overlay[sim::kOverlayUa]};
  for (int k = 0; k < 3; ++k) {
    const bool dynamic = modes[k] > 0.5;
    const float* c = dynamic ? kColorD : kColorP;
    char txt[16];
    std::snprintf(txt, sizeof(txt), "%s %s", names[k], dynamic ? "D" : "P");
    const mjrRect r = {vp.left + vp.width - (3 - k) * (chip_w + margin), vp.bottom + vp.height - chip_h - margin,
                       chip_w, chip_h};
    mjr_label(r, mjFONT_NORMAL, txt, c[0], c[1], c[2], 0.9f, 1, 1, 1, con);
  }

  // Haptic gauges (full scale: the HMI's saturation limits) over the hand contact chips, bottom left.
  const hmi::HmiLimits limits;
  const int bar_w = vp.width / 5;
  const int row = chip_h + margin;
  DrawGauge(vp.left + margin, vp.bottom + margin + 2 * row, chip_w, bar_w, chip_h, overlay[sim::kOverlayForceN],
            limits.force_n, "F_xH", con);
  DrawGauge(vp.left + margin, vp.bottom + margin + row, chip_w, bar_w, chip_h, overlay[sim::kOverlayMomentNm],
            limits.moment_nm, "M_zH", con);
  const double contact[2] = {overlay[sim::kOverlayContactLeft], overlay[sim::kOverlayContactRight]};
  for (int h = 0; h < 2; ++h) {
    const bool on = contact[h] > 0.5;
    const mjrRect r = {vp.left + margin + h * (chip_w + margin), vp.bottom + margin, chip_w, chip_h};
    // Green with contact, grey without.
    mjr_label(r, mjFONT_NORMAL, h == 0 ? "L hand" : "R hand", on ? 0.1f : 0.3f, on ? 0.7f : 0.3f, on ? 0.3f : 0.3f,
              0.9f, 1, 1, 1, con);
  }
}

}  // namespace dlmsim::render
