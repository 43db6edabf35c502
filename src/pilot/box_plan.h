// What a pilot reads off the first-person view when it pushes the box into the slot: the
// box in the slot's frame, the heading that brings it onto the slot's axis, and how far the
// robot's hands are from the face it pushes. Pure geometry on the Observation: the pilot
// plans from the box and slot it sees, so moving either needs no pilot edit.
#ifndef DLMSIM_PILOT_BOX_PLAN_H_
#define DLMSIM_PILOT_BOX_PLAN_H_

#include <string>

#include "pilot/pilot.h"

namespace dlmsim::pilot {

// The box's pushing heading: its long axis (x), taken in the direction that points from the
// box toward the slot entrance (the box is symmetric under a half turn).
double BoxPushHeading(const Observation& o);

// Box centre in the slot frame (x into the bay, origin at the seated centre) and its
// heading error against the slot's axis, wrapped to (−π/2, π/2].
struct SlotView {
  double along_m = 0.0;    // negative before the box reaches the seat
  double lateral_m = 0.0;  // left of the slot axis positive
  double yaw_err_rad = 0.0;
};
SlotView BoxInSlotFrame(const Observation& o);

// Pure pursuit onto the slot axis: the heading toward the point `lookahead_m` ahead of the
// box's projection on the axis (never past the seat). A slow-turning pusher must be on the
// axis before the bay's mouth: with pre_slot_m the aim point stays that far out from the
// seat, closing in no nearer than min_ahead_m ahead of the box.
double PathHeading(const Observation& o, double lookahead_m, double pre_slot_m = 0.0, double min_ahead_m = 0.15);

// Distance from the nearer robot hand to the pushed face's plane (negative: pressing in), m.
// A hand past that plane but not in front of the face (beside or beyond the box) counts
// its distance to the box's footprint instead.
double HandGap(const Observation& o);

// Distance from the nearer robot hand to the box's footprint, whichever face is nearest
// (0 touching or above it), m. Backing away from a side face, the pushed face's plane
// (HandGap) says nothing.
double HandClearance(const Observation& o);

// A face of the box to push, in the pusher's words: its back (the pushed face, the push
// heading its normal), or its right or left side as seen from behind it (pushing the right
// side moves the box to its left). The heading a push on that face drives the box, how deep
// the box is behind it, and the nearer hand's distance to its plane (negative: pressing in).
enum class BoxFace { kBack, kRight, kLeft };
BoxFace BoxFaceNamed(const std::string& name);
double FaceHeading(const Observation& o, BoxFace face);
double FaceDepth(const Observation& o, BoxFace face);
double FaceGap(const Observation& o, BoxFace face);

// Lateral offset of the hands' midpoint from the pushed face's centre, in the box's frame
// (left of the push direction positive), m.
double HandOffset(const Observation& o);
// How far the outer hand is from the pushed face's centre line, along the face, m.
double OuterHandLateral(const Observation& o);

// The bay as the pilot sees it: its inner half-width, how far its mouth (the side walls'
// open ends) lies before the seat, and the side walls' thickness, m.
struct BayView {
  double half_width_m = 0.19;
  double mouth_m = 0.22;
  double wall_m = 0.04;
};

// Whether the box is caught at the bay's mouth on one side (side +1: left of the slot axis,
// −1: right): within_m less the distance from that side wall's open end to the box's
// footprint, m — positive when the box touches (or nearly touches) the wall's end, which
// then holds it against a push into the bay; −1 once the box's centre is past the mouth.
double CaughtAtMouth(const Observation& o, const BayView& bay, int side, double within_m);

// The pilot's own judgement that the box is home: centre within tol_m of the seat along the
// slot's axis and within lateral_tol_m across it (the bay is wider than the box; < 0: tol_m,
// as a distance), heading within yaw_tol_rad of the slot's.
bool SeenSeated(const Observation& o, double tol_m, double yaw_tol_rad, double lateral_tol_m = -1.0);

}  // namespace dlmsim::pilot

#endif  // DLMSIM_PILOT_BOX_PLAN_H_
