--set pilot=pilots/traces/dcm_push.csv
# DCM push (π_s D, Eq. 3–4): the robot accelerates with the operator's lean; a wall 0.6 m
# ahead holds it back, and the haptic force then opposes the operator's lean, never
# beyond the HMI's 400 N.
name: dcm_push
description: Lean in π_s(D) into a wall; the operator feels the wall through F_xH.
task: dcm_push
duration_s: 10
seed: 6
pilot: pilots/dcm_push.yaml
world:
  box:
    pose: [-3.0, -2.0, 0.0]
  wall:
    pose: [0.6, 0.0, 0.0]
grading:
  oppose_fraction: 0.9
