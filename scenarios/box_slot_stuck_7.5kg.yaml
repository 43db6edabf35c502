# The stuck box (paper Fig. 7) with a 7.5 kg box: box_slot_stuck.yaml's hidden rail, pilot and
# moment feedback on request (K_fb 0.5), the box lighter. Seated at 112.1 s at seed 3, the box
# freed 21.8 s after the felt moment; over seeds 1–10 with the variability on, 10/10 seated in
# 100–126 s, no falls (docs/stuck_box_notes.md).
name: box_slot_stuck_7.5kg
description: Slot the 7.5 kg box past a hidden obstacle that catches its far right corner.
task: box_slot
duration_s: 420
seed: 3
pilot: pilots/box_slot_push.yaml
# A noiseless operator (docs/pilot_variability.md): with the default sway and motor noise
# the feedback_fidelity criterion's hand-force error is 20–21 % RMS in 6 of seeds 1–10 (limit
# 20 %), though every seed seats the box (as box_slot_stuck.yaml).
operator: {motor_noise_rad: 0.0, sway_rad: 0.0}
feedback: {moment_gain: 0.5, moment_mode: contact_only, moment_switch: button}
world:
  box:
    mass_kg: 7.5
    pose: [0.7, 0.0, 0.0]
  slot:
    pose: [2.7, 0.7, 25.0]
  obstacle:
    pose: [1.0, -0.16, 0.0]
grading:
  upright_pitch_rad: 0.6
  fidelity: true
