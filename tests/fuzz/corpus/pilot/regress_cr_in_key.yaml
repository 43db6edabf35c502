name: regress_cr_in_key
settings:
  sway_hz: 0.25
phases:
  - behaviour: hold
