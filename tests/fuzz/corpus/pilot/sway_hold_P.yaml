# An operator asked to keep the robot in place: natural postural sway (±0.02 rad, seeded) and
# a little motor noise, watching the robot and leaning gently against its drift; all mappings
# in P. Used by station_keeping_P.
name: sway_hold_P
settings:
  reaction_delay_s: 0.15
  sway_rad: 0.02
  sway_hz: 0.25
  motor_noise_rad: 0.002
phases:
  - behaviour: station_hold
    params: {gain_rad_per_m: 0.3, damping_rad_s_per_m: 0.1, max_lean_rad: 0.05}
    modes: {s: P, y: P, a: P}
