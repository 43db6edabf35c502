# Station keeping in π_s(P) with a swaying operator who feels the robot (Eq. 4 on):
# velocity mode with position tracking keeps the robot in place despite the sway.
name: station_keeping_P
description: Swaying operator (±0.02 rad, seeded), π_s(P); the robot stays within 0.05 m over 30 s.
task: station_keeping
duration_s: 30
seed: 3
pilot: pilots/sway_hold_P.yaml
world:
  box:
    pose: [3.0, -2.0, 0.0]
grading:
  upright_pitch_rad: 0.3
  drift_m: 0.05
