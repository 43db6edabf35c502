# The same swaying operator in π_s(D): ξ_R follows ξ_H, wheel position is not tracked, and
# the sway integrates into drift. This scenario exists to show that failure (an ablation).
name: station_keeping_D
description: Swaying operator in π_s(D); the robot drifts (expected to fail the 0.05 m drift limit).
task: station_keeping
duration_s: 30
seed: 3
pilot: pilots/sway_hold_D.yaml
world:
  box:
    pose: [3.0, -2.0, 0.0]
grading:
  upright_pitch_rad: 0.3
  drift_m: 0.05
expect:
  verdict: fail
  failing: [drift]
