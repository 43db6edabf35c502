# Velocity tracking in π_s(P): stand still, lean 0.1 rad for 8 s (the robot drives at
# k_v·θ_H), then come back upright and stand still while the robot stops.
name: lean_forward_P
settings:
  reaction_delay_s: 0.15
  motor_noise_rad: 0.001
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
