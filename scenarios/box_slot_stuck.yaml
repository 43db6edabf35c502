# Stuck box (paper Fig. 7): box slotting at destination 1 (as box_slot_d1_10.5kg) with an
# obstacle the pilot cannot see: a short fixed rail (a horizontal capsule, models/scene_box.xml,
# 14–24 cm up so the wheels pass under it) just beyond the box's far face, overlapping its
# right edge by 2 cm, so the first push jams the box's far right corner on it. Moment feedback
# is on request, as the paper's operator asked for it (§V-C, Eq. 26: K_fb 0.5, contact-only,
# moment_switch: button): the pilot presses the button for its one-hand probe, feels which side
# is held, lets go, goes round to that side and nudges the box off the rail, elbows bent,
# before slotting on, with the slotting scenarios' long-push pilot (pilots/box_slot_push.yaml;
# the stroke pilot, pilots/box_slot.yaml, did until 2026-12-18 and seated it at 241.5 s).
# Seated at 101.5 s, the moment felt at 14.0 s and the box freed 24.4 s later; over seeds 1–10
# with the variability on, 10/10 in 86–101–115 s, no falls (docs/stuck_box_notes.md). Graded as
# destination 1 and on feedback_fidelity: the felt moment must follow the true one (the probe
# straightens the arm onto its elbow stop, which the estimator weights out; the nudge keeps its
# elbows bent, since a straight arm hides a push along it from Eq. 25). The ablation without moment feedback: box_slot_stuck_no_moment.yaml.
name: box_slot_stuck
description: Slot the 10.5 kg box past a hidden obstacle that catches its far right corner.
task: box_slot
duration_s: 420
seed: 3
pilot: pilots/box_slot_push.yaml
# A noiseless operator (docs/pilot_variability.md), as the lighter boxes' scenarios: with the
# default sway and motor noise, feedback_fidelity holds in all of seeds 1–10 here and at 5 kg,
# but its hand-force error is 20–21 % RMS (limit 20 %) in 6 of 10 at 7.5 kg; every seed seats
# the box, no falls (docs/stuck_box_notes.md). The ablation keeps the same operator.
operator: {motor_noise_rad: 0.0, sway_rad: 0.0}
feedback: {moment_gain: 0.5, moment_mode: contact_only, moment_switch: button}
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
  fidelity: true
