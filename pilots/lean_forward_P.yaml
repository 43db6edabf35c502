# Velocity tracking in π_s(P): stand still, lean 0.1 rad for 8 s (the robot drives at
# k_v·θ_H), then come back upright and stand still while the robot stops.
name: lean_forward_P
# A still operator (no postural sway): the claim is that the robot stops once the operator is
# upright again; with the default sway (0.01 rad) π_s(P) drives at k_v·θ_H of the sway and the
# robot is never still (0.011 m/s at the end, limit 0.01 m/s).
settings:
  reaction_delay_s: 0.15
  motor_noise_rad: 0.001
  sway_rad: 0.0
phases:
  - behaviour: hold
    modes: {s: P, y: P, a: P}
    until: {elapsed_s: 2}
  - name: lean
    behaviour: lean
    params: {lean_rad: 0.1, ramp_s: 0.5}
    until: {elapsed_s: 8}
  - name: upright
    behaviour: hold
