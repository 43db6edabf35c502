# Turn in place (π_y D then D→P, Eq. 8–12): at least 360°, no heading jump at the switch,
# settled within 2 s, then heading tracks k_y φ_H + φ_offset within 3° in P.
name: turn_in_place
description: Full turn with π_y(D), stopped by D→P, then yaw position tracking in π_y(P).
task: turn_in_place
duration_s: 22
seed: 5
pilot: pilots/turn_in_place.yaml
world:
  box:
    pose: [3.0, -2.0, 0.0]
grading:
  turn_deg: 360
  settle_s: 2.0
  heading_jump_deg: 1.0
  steady_from_s: 19.0
  steady_to_s: 22.0
  yaw_track_deg: 3.0
