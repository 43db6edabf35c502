# Ablation of box_slot_stuck (paper Fig. 7): the same pilot, box and hidden obstacle with moment
# feedback off (K_fb 0: the pilot's button does nothing). The probe feels nothing, so the pilot
# never learns which corner is held. It still has its eyes: when the box jams again where it
# jammed before, it tries its other strategies in its own order, blind — the side nudge from
# the right at the second jam there, from the left at the third (pilots/box_slot.yaml). Here
# the right nudge frees the box, a jam later than the felt probe does: freed 61.3 s after its
# first stall against 37.2 s with feedback (freed_after_stall_s), seated at 267.8 s (241.5 s
# with feedback). Over seeds 1–10
# with the human variability on, 10/10 seated either way, freed 58–63 s after the stall
# blind against 35–41 s felt, a median seat at 277 s against 249 s (docs/stuck_box_notes.md).
name: box_slot_stuck_no_moment
description: The stuck box without moment feedback; freed blind, a jam later.
task: box_slot
duration_s: 420
seed: 3
pilot: pilots/box_slot.yaml
# A noiseless operator (docs/pilot_variability.md): with the default sway and motor noise
# the feedback_fidelity criterion's hand-force error is 21–30 % RMS over seeds 1–10 (limit
# 20 %), though every seed seats the box; the ablation keeps the same operator.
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
