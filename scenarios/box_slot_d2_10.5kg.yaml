# Box slotting (paper §V-A, Fig. 5). Destination 2: 2.2 m ahead and 1.1 m to the right, the slot turned −45°.
# The pilot (pilots/box_slot_push.yaml) does as the paper's: it lines up in π_s(P), pushes
# once in π_s(D) near 0.2 m/s with the arm lift, steering the box with its heading and the
# r-adjustment of its hands (π_y(P), π_A(P)), and pushes again only when the box needs it.
# Moment feedback off, as the paper's pilot preferred for slotting.
name: box_slot_d2_10.5kg
description: Slot the 10.5 kg box at destination 2.
task: box_slot
duration_s: 360
seed: 3
pilot: pilots/box_slot_push.yaml
feedback: {moment_gain: 0.0}
world:
  box:
    mass_kg: 10.5
    pose: [0.7, 0.0, 0.0]
  slot:
    pose: [2.9, -1.1, -45.0]
grading:
  upright_pitch_rad: 0.6
