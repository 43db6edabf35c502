# Box slotting (paper §V-A, Fig. 5). Destination 3: the box beside the robot, its slot 2.2 m
# behind it and facing back (180°). Pushing it needs the robot to face 180° from its start,
# beyond π_y(P)'s reach (k_y·π/3 = 90°): the pilot turns round in π_y(D) and stops the turn
# with D→P (Eq. 12), graded by turned_beyond_reach and heading_kept_at_stop.
# The pilot (pilots/box_slot_push.yaml) does as the paper's: it lines up in π_s(P), pushes
# once in π_s(D) near 0.2 m/s with the arm lift, steering the box with its heading and the
# r-adjustment of its hands (π_y(P), π_A(P)), and pushes again only when the box needs it.
# Moment feedback off, as the paper's pilot preferred for slotting.
name: box_slot_d3_10.5kg
description: Slot the 10.5 kg box at destination 3.
task: box_slot
duration_s: 300
seed: 3
pilot: pilots/box_slot_push.yaml
feedback: {moment_gain: 0.0}
world:
  box:
    mass_kg: 10.5
    pose: [-0.2, -1.1, 0.0]
  slot:
    pose: [-2.4, -1.1, 180.0]
grading:
  upright_pitch_rad: 0.6
  turn_beyond_deg: 90
