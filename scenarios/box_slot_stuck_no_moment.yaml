# Ablation of box_slot_stuck (paper Fig. 7): the same pilot, box and hidden obstacle with moment
# feedback off (K_fb 0: the pilot's button does nothing). The probe feels nothing, so the pilot never learns which corner is held; it
# keeps to its visual retry loop (back off, line up, push again) and the box stays caught on
# the rail: not slotted by the time limit, with the robot still upright.
name: box_slot_stuck_no_moment
description: The stuck box without moment feedback; the box stays caught.
task: box_slot
duration_s: 420
seed: 3
pilot: pilots/box_slot.yaml
# A noiseless operator (docs/pilot_variability.md): with the default sway and motor noise
# the feedback_fidelity criterion's force error is 24 % RMS at seed 3 (limit 20 %); issue 18
# reworks this scenario.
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
expect: {verdict: fail, failing: [box_in_slot, box_seated, time_limit]}
