# Ablation of box_slot_stuck (paper Fig. 7): the same pilot, box and hidden obstacle with moment
# feedback off (K_fb 0: the pilot's button does nothing). The probe feels nothing, so the pilot
# never learns which corner is held. It still has its eyes: when the box jams again where it
# jammed before, it tries its other strategies in its own order, blind — the side nudge from
# the right at the second jam there, from the left at the third (pilots/box_slot_push.yaml).
# Here the right nudge frees the box, a jam later than the felt probe does: freed 50.4 s after
# its first stall against 29.6 s with feedback (freed_after_stall_s), seated at 122.5 s (101.5 s
# with feedback). Over seeds 1–10 with the human variability on: 9/10 seated (seed 2 seats the box
# at 127.4 s and falls 2.5 s later, a wheel spinning) against 10/10 felt, freed 48–52 s after the
# stall blind against 26–32 s felt, a median seat at 123 s against 101 s (docs/stuck_box_notes.md).
name: box_slot_stuck_no_moment
description: The stuck box without moment feedback; freed blind, a jam later.
task: box_slot
duration_s: 420
seed: 3
pilot: pilots/box_slot_push.yaml
# The noiseless operator of box_slot_stuck.yaml, so that the two differ only in the feedback.
operator: {motor_noise_rad: 0.0, sway_rad: 0.0}
feedback: {moment_gain: 0.0, moment_mode: contact_only, moment_switch: button}
world:
  box:
    mass_kg: 10.5
    pose: [0.7, 0.0, 0.0]
  slot:
    pose: [2.7, 0.7, 25.0]
  obstacle:
    pose: [1.0, -0.16, 0.0]
grading:
  upright_pitch_rad: 0.6
expect: {verdict: pass}
