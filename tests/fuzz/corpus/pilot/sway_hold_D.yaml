# The same swaying operator, doing the same, with the sagittal mapping in D (DCM): the lean
# now sets the robot's acceleration, wheel position is not tracked, and the sway and the
# delayed corrections add up to drift — the paper's reason for preferring P to stand still.
name: sway_hold_D
settings:
  reaction_delay_s: 0.15
  sway_rad: 0.02
  sway_hz: 0.25
  motor_noise_rad: 0.002
phases:
  - behaviour: station_hold
    params: {gain_rad_per_m: 0.3, damping_rad_s_per_m: 0.1, max_lean_rad: 0.05}
    modes: {s: D, y: P, a: P}
