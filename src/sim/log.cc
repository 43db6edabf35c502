#include "sim/log.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "control/contact_state.h"

namespace dlmsim::sim {
namespace {

using S = LogSources;

double BoxQ(const S& s, int i) { return s.scene->box_qpos >= 0 ? s.d->qpos[s.scene->box_qpos + i] : 0.0; }
bool HasBar(const S& s) { return s.scene->bar_body >= 0; }
double BarSite(const S& s, int i) { return HasBar(s) ? s.d->site_xpos[3 * s.scene->bar_centre_site + i] : 0.0; }
double Collaborator(const S& s, int i) {
  return HasBar(s) && s.scene->collaborator_mocap >= 0 ? s.d->mocap_pos[3 * s.scene->collaborator_mocap + i] : 0.0;
}
double BarWrench(const S& s, int i) { return HasBar(s) ? s.d->xfrc_applied[6 * s.scene->bar_body + i] : 0.0; }
double Hand(const S& s, int arm, int axis) { return s.c->hand_pos_m[arm][axis]; }
double Mode01(Mode m) { return static_cast<double>(m); }

// The one list of columns: each name beside what fills it.
const LogColumn kColumns[] = {
    {"t", [](const S& s) { return s.d->time; }},
    // The robot base, world truth.
    {"robot_x_m", [](const S& s) { return s.pose.x_m; }},
    {"robot_y_m", [](const S& s) { return s.pose.y_m; }},
    {"robot_yaw_rad", [](const S& s) { return s.pose.yaw_rad; }},
    {"robot_pitch_rad", [](const S& s) { return s.pose.pitch_rad; }},
    // The controller's estimates and references (π_s, π_y).
    {"odom_x_m", [](const S& s) { return s.c->base.x_m; }},
    {"x_des_m", [](const S& s) { return s.c->x_des_m; }},
    {"dx_m_s", [](const S& s) { return s.c->base.dx_m_s; }},
    {"dx_des_m_s", [](const S& s) { return s.c->dx_des_m_s; }},
    {"yaw_rad", [](const S& s) { return s.c->base.yaw_rad; }},
    {"yaw_des_rad", [](const S& s) { return s.c->yaw_des_rad; }},
    {"theta_des_rad", [](const S& s) { return s.c->theta_des_rad; }},
    {"xi_r", [](const S& s) { return s.c->xi_r; }},
    {"xi_h", [](const S& s) { return s.c->xi_h; }},
    {"u_s", [](const S& s) { return Mode01(s.c->u_s); }},
    {"u_y", [](const S& s) { return Mode01(s.c->u_y); }},
    {"u_a", [](const S& s) { return Mode01(s.c->u_a); }},
    // The operator as the HMI measured them, and what they felt.
    {"theta_h_rad", [](const S& s) { return s.op->theta_h_rad; }},
    {"dtheta_h_rad_s", [](const S& s) { return s.op->dtheta_h_rad_s; }},
    {"phi_h_rad", [](const S& s) { return s.op->phi_h_rad; }},
    {"mz_h_nm", [](const S& s) { return s.op->mz_h_nm; }},
    {"haptic_force_n", [](const S& s) { return s.haptic_force_n; }},
    {"haptic_moment_nm", [](const S& s) { return s.haptic_moment_nm; }},
    {"wheel_torque_l_nm", [](const S& s) { return s.applied->wheel_torque_nm[0]; }},
    {"wheel_torque_r_nm", [](const S& s) { return s.applied->wheel_torque_nm[1]; }},
    // The box (0 in a scene without one), world truth.
    {"box_x_m", [](const S& s) { return BoxQ(s, 0); }},
    {"box_y_m", [](const S& s) { return BoxQ(s, 1); }},
    {"box_yaw_rad",
     [](const S& s) { return s.scene->box_qpos >= 0 ? world::QuatYaw(s.d->qpos + s.scene->box_qpos + 3) : 0.0; }},
    {"fallen", [](const S& s) { return s.c->fallen ? 1.0 : 0.0; }},
    {"watchdog", [](const S& s) { return s.c->watchdog_hold ? 1.0 : 0.0; }},
    // π_A: the hands (torso frame, from the encoders), the contact state and the Eq. 25
    // estimate (force on the hand, heading frame).
    {"hand_l_x_m", [](const S& s) { return Hand(s, 0, 0); }},
    {"hand_l_y_m", [](const S& s) { return Hand(s, 0, 1); }},
    {"hand_l_z_m", [](const S& s) { return Hand(s, 0, 2); }},
    {"hand_r_x_m", [](const S& s) { return Hand(s, 1, 0); }},
    {"hand_r_y_m", [](const S& s) { return Hand(s, 1, 1); }},
    {"hand_r_z_m", [](const S& s) { return Hand(s, 1, 2); }},
    {"contact_l", [](const S& s) { return control::ModeHasHand(s.c->contact, 0) ? 1.0 : 0.0; }},
    {"contact_r", [](const S& s) { return control::ModeHasHand(s.c->contact, 1) ? 1.0 : 0.0; }},
    {"force_l_x_n", [](const S& s) { return s.c->hand_force_n[0].x(); }},
    {"force_l_z_n", [](const S& s) { return s.c->hand_force_n[0].z(); }},
    {"force_r_x_n", [](const S& s) { return s.c->hand_force_n[1].x(); }},
    {"force_r_z_n", [](const S& s) { return s.c->hand_force_n[1].z(); }},
    {"moment_ext_nm", [](const S& s) { return s.c->moment_ext_z_nm; }},
    {"moment_fb_nm", [](const S& s) { return s.c->moment_fb_nm; }},
    // Collaborative carry (0 without a bar): the bar's centre, the collaborator's hand, its
    // horizontal force on the bar, the latches.
    {"bar_x_m", [](const S& s) { return BarSite(s, 0); }},
    {"bar_y_m", [](const S& s) { return BarSite(s, 1); }},
    {"bar_yaw_rad",
     [](const S& s) {
       if (!HasBar(s)) return 0.0;
       const mjtNum* br = s.d->xmat + 9 * s.scene->bar_body;
       return std::atan2(br[3], br[0]);
     }},
    {"collaborator_x_m", [](const S& s) { return Collaborator(s, 0); }},
    {"collaborator_y_m", [](const S& s) { return Collaborator(s, 1); }},
    {"interaction_fx_n", [](const S& s) { return BarWrench(s, 0); }},
    {"interaction_fy_n", [](const S& s) { return BarWrench(s, 1); }},
    {"latched", [](const S& s) { return HasBar(s) && world::Latched(s.m, *s.scene) ? 1.0 : 0.0; }},
    // The operator's moment-feedback button as the controller received it (1 on).
    {"u_fb", [](const S& s) { return s.c->fb_button ? 1.0 : 0.0; }},
    // The scripted pilot's phase: an index into summary.json's pilot_phases (−1: none).
    {"pilot_phase", [](const S& s) { return static_cast<double>(s.pilot_phase); }},
};

}  // namespace

std::span<const LogColumn> LogColumns() { return kColumns; }

namespace {

constexpr std::size_t kColumnCount = std::size(kColumns);
// "%.9g" is at most 16 characters ("-1.23456789e-100"); a comma or newline after each.
constexpr std::size_t kMaxRowBytes = kColumnCount * 17 + 8;

std::string Header() {
  std::string out;
  for (std::size_t c = 0; c < kColumnCount; ++c) {
    if (c) out += ",";
    out += kColumns[c].name;
  }
  out += "\n";
  return out;
}

// One row's text into `out` (room for kMaxRowBytes); returns its end.
char* FormatRow(const double* values, char* out) {
  for (std::size_t c = 0; c < kColumnCount; ++c) {
    if (c) *out++ = ',';
    out = FormatLogValue(values[c], out);
  }
  *out++ = '\n';
  return out;
}

}  // namespace

char* FormatLogValue(double v, char* out) {
  // std::to_chars with a precision is specified as printf's %.*g in the C locale, and is
  // several times faster than snprintf (this runs 200 × 57 times per simulated second).
  return std::to_chars(out, out + 24, v, std::chars_format::general, 9).ptr;
}

void Log::Reserve(std::size_t rows) {
  // Written once, not only reserved: the kernel maps a reserved page at its first write, and
  // those page faults would land in the step loop (≈ 1 % of a step's time in tools/bench).
  data_.resize(rows * kColumnCount);
  data_.clear();
}

void Log::Stream(const std::string& path, std::size_t buffer_bytes) {
  file_.Open(path, std::max(buffer_bytes, 2 * kMaxRowBytes));
  const std::string header = Header();
  file_.Write(header.data(), header.size());
}

void Log::Append(const LogSources& s) {
  ++rows_;
  if (file_.is_open()) {
    double values[kColumnCount];
    for (std::size_t c = 0; c < kColumnCount; ++c) values[c] = kColumns[c].value(s);
    char line[kMaxRowBytes];
    file_.Write(line, static_cast<std::size_t>(FormatRow(values, line) - line));
    return;
  }
  for (const auto& c : kColumns) data_.push_back(c.value(s));
}

std::string Log::ToCsv() const {
  std::string out = Header();
  out.reserve(out.size() + rows_ * kColumnCount * 12);
  char line[kMaxRowBytes];
  for (std::size_t r = 0; r * kColumnCount < data_.size(); ++r) {
    out.append(line, FormatRow(&data_[r * kColumnCount], line));
  }
  return out;
}

}  // namespace dlmsim::sim
