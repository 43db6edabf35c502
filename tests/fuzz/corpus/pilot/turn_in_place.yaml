# Turn in place: π_y(D) spins the robot a full turn (yaw acceleration ∝ φ_H, Eq. 8) and
# brakes; the pilot then switches to π_y(P) (Eq. 12 keeps the heading) and finally turns
# the torso 0.2 rad, which P maps to k_y·0.2 rad of robot heading.
name: turn_in_place
settings:
  reaction_delay_s: 0.15
phases:
  - behaviour: hold
    modes: {s: P, y: P, a: P}
    until: {elapsed_s: 1}
  - name: spin
    behaviour: turn
    modes: {y: D}
    params: {angle_deg: 365, rate_rad_s: 2.0, brake_rad_s2: 2.0}
    until: {turned_deg: 362, yaw_rate_below: 0.2, timeout_s: 20}
  - name: stop
    behaviour: hold
    modes: {y: P}
    until: {elapsed_s: 5}
  - name: look
    behaviour: yaw_to
    params: {yaw_rad: 0.2, ramp_s: 1.0}
