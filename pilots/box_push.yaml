# Box push (paper §V-A, Fig. 5): walk up to the box in π_s(P), touch it with both hands,
# then push it in π_s(D) with the hands raised a little to unload it (the arm lift that
# breaks stiction), steering it toward the slot: the robot's heading and the hand contact
# offset turn the box. Stops once the box has moved a metre.
name: box_push
settings: {reaction_delay_s: 0.15}
phases:
  - name: approach
    behaviour: approach_box
    modes: {s: P, y: P, a: P}
    params: {max_offset_m: 0.0}
    until: {box_gap_below_m: 0.03, timeout_s: 20}
  - name: push
    behaviour: push_box
    modes: {s: D}
    params: {lift_m: 0.08, speed_m_s: 0.12, lean_ff_rad: 0.1, k_lean: 0.1, ki_lean: 0.03, ramp_rad_s: 0.004, max_lean_rad: 0.13,
             yaw_gain_per_s: 0.4, steer_lead: 0.3, shift_gain_m_per_rad: 0.05}
    until: {box_moved_m: 1.0, timeout_s: 30}
  - name: stand_back
    behaviour: hold
    modes: {s: P}
