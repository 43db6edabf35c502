# Slotting experiment, destination 1 (docs/wip/SLOTTING.md). Haptic moment feedback off
# (as in all the slotting runs), so feedback_fidelity is expected to fail.
name: slot_dest1
task: box_push
duration_s: 450
seed: 3
pilot: docs/wip/slot_pilot.yaml
feedback: {moment_gain: 0.0}
world:
  box: {mass_kg: 10.5, pose: [0.7, 0.0, 0.0]}
  slot: {pose: [2.7, 0.7, 25.0]}
