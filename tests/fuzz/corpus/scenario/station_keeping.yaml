# Balance and station keeping (foundation): a neutral operator, LQR K_vel holding the robot
# upright in place; a 20 N push on the torso for 0.2 s at t = 10 s must be rejected.
# The operator feels no haptic force here (feedback.force_gain 0), so the scenario isolates
# the robot's balance controller: with the force on, the push is felt and drags a passive
# operator's lean (and so x_des) along — see station_keeping_P for the bilateral case.
name: station_keeping
description: Neutral operator; the robot balances in place and rejects a 20 N, 0.2 s push at t = 10 s.
task: station_keeping
duration_s: 30
seed: 1
pilot: neutral
world:
  scene: box
  robot:
    pose: [0.0, 0.0, 0.0]
  box:
    mass_kg: 10.5
    friction: 0.35
    pose: [3.0, -2.0, 0.0]  # parked out of the way
  slot:
    pose: [4.5, 2.0, 25.0]
feedback:
  force_gain: 0.0
disturbance:
  push:
    t_s: 10.0
    duration_s: 0.2
    force_n: [20.0, 0.0, 0.0]
grading:
  upright_pitch_rad: 0.3
  drift_m: 0.02
  recover_by_s: 20.0
  recover_tol_m: 0.05
