# Velocity tracking (π_s P, Eq. 2): the operator leans 0.1 rad; the base's steady speed is
# k_v·θ_H within 10 %, and after the operator comes back upright the robot stops within
# 0.05 m of where the lean ended.
name: velocity_tracking
description: Operator leans 0.1 rad in π_s(P) for 8 s, then stands upright.
task: velocity_tracking
duration_s: 18
seed: 4
pilot: pilots/lean_forward_P.yaml
world:
  box:
    pose: [-3.0, -2.0, 0.0]
  slot:
    pose: [-4.5, 2.0, 25.0]
grading:
  steady_from_s: 5.0
  steady_to_s: 10.0
  speed_tol: 0.10
  rest_tol_m: 0.05
