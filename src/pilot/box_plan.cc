#include "pilot/box_plan.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pilot/behaviours.h"

namespace dlmsim::pilot {

double BoxPushHeading(const Observation& o) {
  // The slot opens toward its −x: the box travels along +x of the slot frame.
  const double toward_slot = o.slot.yaw_rad;
  double h = o.box.yaw_rad;
  if (std::cos(WrapAngle(h - toward_slot)) < 0.0) h = WrapAngle(h + std::numbers::pi);
  return h;
}

SlotView BoxInSlotFrame(const Observation& o) {
  const double c = std::cos(o.slot.yaw_rad), s = std::sin(o.slot.yaw_rad);
  const double dx = o.box.x_m - o.slot.x_m, dy = o.box.y_m - o.slot.y_m;
  return {c * dx + s * dy, -s * dx + c * dy, WrapAngle(BoxPushHeading(o) - o.slot.yaw_rad)};
}

double PathHeading(const Observation& o, double lookahead_m, double pre_slot_m, double min_ahead_m) {
  const SlotView v = BoxInSlotFrame(o);
  // Aim at a point on the axis ahead of the box, but not beyond the seat: near the end the
  // aim point closes in, so the box comes in straight.
  const double ahead = std::max(min_ahead_m, std::min(lookahead_m, -v.along_m - pre_slot_m));
  return WrapAngle(o.slot.yaw_rad + std::atan2(-v.lateral_m, ahead));
}

namespace {

// How far beyond the pushed face's edge a hand past its plane may be and still press on it.
constexpr double kLateralMarginM = 0.1;

// The pushed face: the box's back face along its push heading.
void PushedFace(const Observation& o, double* cx, double* cy, double* nx, double* ny) {
  const double h = BoxPushHeading(o);
  *nx = std::cos(h);
  *ny = std::sin(h);
  *cx = o.box.x_m - o.box_half_x_m * *nx;
  *cy = o.box.y_m - o.box_half_x_m * *ny;
}

// Distance from a point given in the box's frame to its footprint (0 inside), m.
double FootprintDistance(const Observation& o, double bx, double by) {
  return std::hypot(std::max(0.0, std::abs(bx) - o.box_half_x_m), std::max(0.0, std::abs(by) - o.box_half_y_m));
}

// A point's offset along the pushed face from its centre (left of the push positive), m.
double AlongFace(double x, double y, double cx, double cy, double nx, double ny) {
  return -ny * (x - cx) + nx * (y - cy);
}

}  // namespace

double HandGap(const Observation& o) {
  double cx, cy, nx, ny;
  PushedFace(o, &cx, &cy, &nx, &ny);
  const double c = std::cos(o.box.yaw_rad), s = std::sin(o.box.yaw_rad);
  double gap = 1e9;
  for (const auto& hand : o.hand_m) {
    double g = (cx - hand[0]) * nx + (cy - hand[1]) * ny;
    // The plane's distance is the hand's only in front of the face (a hand slid round a
    // corner included, kLateralMarginM) and short of the box's far side; a hand elsewhere —
    // the robot beside or beyond the box, facing the push before it has gone round — is as
    // far from the box as its footprint says.
    if (std::abs(AlongFace(hand[0], hand[1], cx, cy, nx, ny)) > o.box_half_y_m + kLateralMarginM ||
        g < -2.0 * o.box_half_x_m) {
      const double dx = hand[0] - o.box.x_m, dy = hand[1] - o.box.y_m;
      g = FootprintDistance(o, c * dx + s * dy, -s * dx + c * dy);
    }
    gap = std::min(gap, g);
  }
  return gap;
}

double HandClearance(const Observation& o) {
  const double c = std::cos(o.box.yaw_rad), s = std::sin(o.box.yaw_rad);
  double clear = 1e9;
  for (const auto& hand : o.hand_m) {
    const double dx = hand[0] - o.box.x_m, dy = hand[1] - o.box.y_m;
    const double bx = c * dx + s * dy, by = -s * dx + c * dy;  // box frame
    clear = std::min(clear, FootprintDistance(o, bx, by));
  }
  return clear;
}

BoxFace BoxFaceNamed(const std::string& name) {
  return name == "right" ? BoxFace::kRight : (name == "left" ? BoxFace::kLeft : BoxFace::kBack);
}

double FaceHeading(const Observation& o, BoxFace face) {
  const double h = BoxPushHeading(o);
  if (face == BoxFace::kRight) return WrapAngle(h + 0.5 * std::numbers::pi);
  if (face == BoxFace::kLeft) return WrapAngle(h - 0.5 * std::numbers::pi);
  return h;
}

double FaceDepth(const Observation& o, BoxFace face) {
  return face == BoxFace::kBack ? o.box_half_x_m : o.box_half_y_m;
}

double FaceGap(const Observation& o, BoxFace face) {
  const double h = FaceHeading(o, face), d = FaceDepth(o, face);
  const double nx = std::cos(h), ny = std::sin(h);
  const double cx = o.box.x_m - d * nx, cy = o.box.y_m - d * ny;
  double gap = 1e9;
  for (const auto& hand : o.hand_m) gap = std::min(gap, (cx - hand[0]) * nx + (cy - hand[1]) * ny);
  return gap;
}

double HandOffset(const Observation& o) {
  double cx, cy, nx, ny;
  PushedFace(o, &cx, &cy, &nx, &ny);
  const double mx = 0.5 * (o.hand_m[0][0] + o.hand_m[1][0]), my = 0.5 * (o.hand_m[0][1] + o.hand_m[1][1]);
  return AlongFace(mx, my, cx, cy, nx, ny);
}

double OuterHandLateral(const Observation& o) {
  double cx, cy, nx, ny;
  PushedFace(o, &cx, &cy, &nx, &ny);
  double outer = 0.0;
  for (const auto& hand : o.hand_m) outer = std::max(outer, std::abs(AlongFace(hand[0], hand[1], cx, cy, nx, ny)));
  return outer;
}

double CaughtAtMouth(const Observation& o, const BayView& bay, int side, double within_m) {
  const SlotView v = BoxInSlotFrame(o);
  // A box more than half into the bay is past the mouth: the walls guide it, and a jam there
  // is its heading, not a wall's end.
  if (v.along_m > -bay.mouth_m) return -1.0;
  const double c = std::cos(v.yaw_err_rad), s = std::sin(v.yaw_err_rad);
  // The side wall's open end: a face across the wall at the mouth, from the bay's inner
  // width outward. Its distance to the box's footprint (box frame, zero inside).
  double dist = 1e9;
  for (int k = 0; k <= 2; ++k) {
    const double px = -bay.mouth_m - v.along_m, py = side * (bay.half_width_m + 0.5 * k * bay.wall_m) - v.lateral_m;
    const double bx = c * px + s * py, by = -s * px + c * py;
    dist = std::min(dist, FootprintDistance(o, bx, by));
  }
  return within_m - dist;
}

bool SeenSeated(const Observation& o, double tol_m, double yaw_tol_rad, double lateral_tol_m) {
  const SlotView v = BoxInSlotFrame(o);
  const bool placed = lateral_tol_m < 0.0 ? std::hypot(v.along_m, v.lateral_m) < tol_m
                                          : std::abs(v.along_m) < tol_m && std::abs(v.lateral_m) < lateral_tol_m;
  return placed && std::abs(v.yaw_err_rad) < yaw_tol_rad;
}

}  // namespace dlmsim::pilot
