# Ablation of Eq. 6: the DCM push with the D→P reset of x_des switched off. Back in π_s(P)
# the controller tries to return to the stale x_des it had before the push, and the wheel
# torque jumps. Expected to fail bumpless_switches — the reason Eq. 6 exists.
name: switch_without_reset
description: dcm_push without the Eq. 6 reset; the D→P switch bumps (expected failure).
task: dcm_push
duration_s: 10
seed: 6
pilot: pilots/dcm_push.yaml
controller:
  apply_switch_resets: false
world:
  box:
    pose: [-3.0, -2.0, 0.0]
  wall:
    pose: [0.6, 0.0, 0.0]
expect:
  verdict: fail
  failing: [bumpless_switches]
