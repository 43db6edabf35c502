# Box slotting (paper §V-A, Fig. 5): the pilot pushes in strokes. Each stroke: line up behind
# the box in P/P/P (square to its face, the hands placed off-centre when the box must turn —
# right of centre turns it left: the r-adjustment), push in π_s(D) with the heading held until
# the box has gone a stroke or turned far enough, ease off in D, back away in P, and plan the
# next stroke from what it sees: the box, the slot, and a point on the slot's axis 0.5 m
# before the bay. Done when the box looks seated (1.2 cm, 0.05 rad) and has stopped.
name: box_slot
settings: {reaction_delay_s: 0.15, balance: {pitch_omega_n: 6}}
phases:
  - name: approach
    behaviour: line_up
    modes: {s: P, y: P, a: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, max_offset_m: 0.05, offset_gain_m_per_rad: 0.5,
             turn_tol_rad: 0.03, lookahead_m: 1.5, steer_lead: 1.0, tol_m: 0.02, align_tol_rad: 0.02,
             pre_slot_m: 0.5, min_ahead_m: 0.3}
    until: {box_gap_below_m: 0.03, timeout_s: 25}
  - name: push
    behaviour: push_stroke
    modes: {s: D}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, ramp_rad_s: 0.004, speed_m_s: 0.08, k_lean: 0.6,
             ki_lean: 0.3, lift_m: 0.08, lean_ff_rad: 0.03, max_lean_rad: 0.15, min_lean_rad: 0.0,
             stroke_m: 0.6, turn_stroke_m: 0.15, turn_tol_rad: 0.03, max_drift_m: 0.04, max_rel_rad: 0.1,
             steer_lead: 0.0, yaw_gain_per_s: 0.0, centre_rate_per_s: 1.0, max_shift_m: 0.04,
             lookahead_m: 1.5, pre_slot_m: 0.5, min_ahead_m: 0.3}
    branches:
      - {when: {box_seated_m: 0.012, box_seated_yaw_rad: 0.05, box_still_s: 0.5}, next: done}
    until: {behaviour_done: true}
  - name: release
    behaviour: back_off
    modes: {s: D}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1}
  - name: back_off
    behaviour: back_off
    modes: {s: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {box_gap_above_m: 0.3}
    next: approach
  - name: done
    behaviour: back_off
    modes: {s: P}
    until: {box_gap_above_m: 0.3}
  - name: rest
    behaviour: hold
