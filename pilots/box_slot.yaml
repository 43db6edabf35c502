# The stroke pilot: no scenario's since 2026-12-18 (the long-push pilot, pilots/box_slot_push.yaml,
# slots every box_slot scenario, the stuck box included); kept as the reference the fidelity
# figures are measured against, and runnable on any of them with --set pilot=pilots/box_slot.yaml.
#
# Box slotting (paper §V-A, Fig. 5): the pilot pushes in strokes. Each stroke: line up behind
# the box in P/P/P (square to its face, the hands placed off-centre when the box must turn —
# right of centre turns it left: the r-adjustment), push in π_s(D) with the heading held until
# the box has gone a stroke or turned far enough, ease off in D, back away in P, and plan the
# next stroke from what it sees: the box, the slot, and a point on the slot's axis 0.5 m
# before the bay. Done when the box looks seated (1.2 cm, 0.05 rad) and has stopped.
#
# A stuck box (paper Fig. 7), handled from what the pilot sees (box, slot, its hands) and feels
# (its own lean, the haptic contact moment):
#  - jam: pushing in π_s(D) the box has not moved for 2 s while the pilot leans 0.03 rad
#    more than the most it has ever leant while this box slid (push_stroke jam_margin_rad;
#    at 0.015 a box that only paused in the first stroke, turning a little, was taken for
#    jammed, and the probe of a box that was free tipped the robot over), or the robot
#    pitches on it (the stall below),
#    and the box is not yet near the bay (a jam there, at the mouth or the backrest, only
#    ends the stroke);
#  - probe: it asks for moment feedback (the HMI's button, modes.fb: on; paper §V-C: the
#    pilot asked for it only when it needed it) and, leaning gently (0.06 rad), reaches the
#    right hand 12 cm further into the face, then the left. If the box stays still and the
#    felt contact moment exceeds 1 N·m, that hand bears the load: the box is held on that
#    side. If the box moves the probe stops. Either way it switches the feedback off again
#    (fb: off in the phases after a probe). Without moment feedback (feedback.moment_gain: 0)
#    the probe feels nothing and the pilot falls back on its visual retry loop (release,
#    back off, line up, push again); when the box jams again where it jammed before (the
#    pilot remembers, jams_here_at_least), it tries the side nudges below blind, in its own
#    order: from the right at the second jam there, from the left at the third. With
#    feedback it knows the side at the first;
#  - dislodge, once it knows which corner is held: back off, go round to the box's side on
#    the held side, nudge the box ~12 cm sideways away from the obstacle (π_s(D), hands
#    centred on the side face), back away, line up behind it again and carry on slotting.
#    The paper's operator lifted the box; here the hands' friction bounds the lift at ≈ 10 N
#    (the model's 0.3) or ≈ 20 N (a rubber pad's 0.7, docs/contact_physics.md), which cannot
#    free a corner caught on a fixed obstacle (docs/stuck_box_notes.md), so the informed
#    strategy is the sideways nudge.
# A box caught at the bay's mouth (human variability puts it there misaligned: shifted
# sideways or turned, a front corner or edge on a side wall's open end):
#  - stall: pushing in π_s(D) the box has not moved for 1 s while the robot pitches beyond
#    0.2 rad (push_stroke stall_pitch_rad; no push that moved a box needed more than 0.17) —
#    the robot leans further and further on a box that will not give, and falls when it does;
#    so the stroke ends jammed;
#    A jammed stroke eases off in π_s(P), not D: a wedged box that gives while the robot,
#    pitched on it in D, eases its lean lets the robot fall after it; in P it stays up;
#  - caught: the jam is at the mouth, a side wall's end touching the box (box_caught);
#  - free it: back off, turn a quarter turn in π_y(D) toward the box's side on the caught side
#    (back to π_y(P): the torso's reach re-centres on the new heading, Eq. 12), line up on
#    that side face, nudge the box sideways (slowly: 3 cm/s, a light box runs on) until that
#    wall's end is 1 cm clear of it, back away, turn back, and line up behind it again. Only
#    a box not yet half into the bay is caught; past the mouth the walls guide it.
# A box that would pass beside the bay (a stroke ends with its centre more than 0.3 m off the
# axis, from 0.5 m before the mouth on: box_beside_mouth) is nudged the same way from the
# side it is on, back onto the axis (within 5 cm).
# The lift: a fixed 8 cm hand raise from the stroke's start (lift_pitch_comp_m_per_rad: 0,
# lift_from_lean_rad: 0). ArmLift's defaults (raise with the robot's pitch, lift as the pilot
# leans in) seat all six box_slot scenarios 10–28 % sooner but tip the robot over at box
# friction 0.45 (docs/slotting_notes.md, session 5).
# Hands and turns (from the ten-seed sweep, docs/slotting_notes.md, session 4):
#  - an off-centre stroke (the stance 5 cm off the face's centre) put the outer hand 0.14 m
#    out on the 0.15 m half-face; pushing a heavy box it slid round the corner, the inner
#    hand pushed alone and turned the box the wrong way. push_stroke draws the hands
#    together until the outer one is 3.5 cm inside the edge (edge_margin_m), keeping their
#    midpoint, the lever;
#  - the approach turns its heading at most 1 rad/s (max_turn_rate_rad_s): a stance point
#    that jumped behind the robot (the box settled back off a wall's end) was turned to at
#    ≈3 rad/s, a wheel slipped braking the spin, and the robot fell;
#  - after a side nudge the pilot backs off until its hands are 0.45 m clear of the box
#    (box_clear_m): the back face's gap does not grow going sideways, so it used to back
#    off 1.1 m, to the 10 s timeout.
# Without a jam the stuck-box phases never run; the jam's only other effect is that a jam near
# the bay ends the stroke sooner (in box_slot_d2_5kg: seated at the same 131.6 s, peak pitch
# 0.23 rad instead of 0.32; the other five box_slot logs are bit-identical).
name: box_slot
settings: {reaction_delay_s: 0.15, balance: {pitch_omega_n: 6}}
phases:
  - name: approach
    behaviour: line_up
    modes: {s: P, y: P, a: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, max_offset_m: 0.05, offset_gain_m_per_rad: 0.5,
             turn_tol_rad: 0.03, lookahead_m: 1.5, steer_lead: 1.0, tol_m: 0.02, align_tol_rad: 0.02,
             pre_slot_m: 0.5, min_ahead_m: 0.3, max_turn_rate_rad_s: 1.0}
    branches:
      - {when: {face_off_centre_deg: 80}, next: face_turn}
    until: {box_gap_below_m: 0.03, timeout_s: 25}
  - name: push
    behaviour: push_stroke
    modes: {s: D}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, ramp_rad_s: 0.004, speed_m_s: 0.08, k_lean: 0.6,
             ki_lean: 0.3, lift_m: 0.08, lift_pitch_comp_m_per_rad: 0, lift_from_lean_rad: 0,
             lift_full_lean_rad: 0.001, lean_ff_rad: 0.03, max_lean_rad: 0.15, min_lean_rad: 0.0,
             stroke_m: 0.6, turn_stroke_m: 0.15, turn_tol_rad: 0.03, max_drift_m: 0.04, max_rel_rad: 0.1,
             steer_lead: 0.0, yaw_gain_per_s: 0.0, centre_rate_per_s: 1.0, max_shift_m: 0.04,
             lookahead_m: 1.5, pre_slot_m: 0.5, min_ahead_m: 0.3, jam_margin_rad: 0.03, jam_s: 2,
             stall_pitch_rad: 0.2, stall_s: 1.0, edge_margin_m: 0.035}
    branches:
      - {when: {box_seated_m: 0.012, box_seated_yaw_rad: 0.05, box_still_s: 0.5}, next: done}
      - {when: {behaviour_jammed: true, box_caught: right, caught_within_m: 0.015}, next: caught_right_ease}
      - {when: {behaviour_jammed: true, box_caught: left, caught_within_m: 0.015}, next: caught_left_ease}
      - {when: {jams_here_at_least: 3, box_off_seat_m: 0.5}, next: held_left_ease}
      - {when: {jams_here_at_least: 2, box_off_seat_m: 0.5}, next: held_right_ease}
      - {when: {behaviour_jammed: true, box_off_seat_m: 0.5}, next: probe_right}
      - {when: {behaviour_jammed: true}, next: jam_release}
      - {when: {behaviour_done: true, box_beside_mouth: right}, next: beside_right_ease}
      - {when: {behaviour_done: true, box_beside_mouth: left}, next: beside_left_ease}
    until: {behaviour_done: true}
    next: release
  - name: probe_right
    behaviour: probe_push
    modes: {s: D, fb: on}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, hand: right, reach_m: 0.12, ramp_s: 1.0, lean_rad: 0.06}
    branches:
      - {when: {moment_above_nm: 1.0, box_still_s: 1.0}, next: held_right_ease}
      - {when: {box_moved_m: 0.02}, next: release}
    until: {elapsed_s: 3}
  - name: probe_left
    behaviour: probe_push
    modes: {s: D}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, hand: left, reach_m: 0.12, ramp_s: 1.0, lean_rad: 0.06}
    branches:
      - {when: {moment_above_nm: 1.0, box_still_s: 1.0}, next: held_left_ease}
      - {when: {box_moved_m: 0.02}, next: release}
    until: {elapsed_s: 3}
    next: release
  - name: held_right_ease
    behaviour: back_off
    modes: {s: D, fb: off}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1}
  - name: held_right_back
    behaviour: back_off
    modes: {s: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {box_gap_above_m: 0.45, timeout_s: 10}
  - name: held_right_line_up
    behaviour: line_up
    modes: {s: P, y: P, a: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, face: right, standoff_m: 0.5, turn_tol_rad: 0.03, steer_lead: 0.3, yaw_gain_per_s: 1.0,
             tol_m: 0.02, align_tol_rad: 0.1, done_gap_m: 0.03, mind_reach: true}
    until: {behaviour_done: true, timeout_s: 40}
  - name: held_right_nudge
    behaviour: nudge
    modes: {s: D}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, face: right, speed_m_s: 0.05, moved_m: 0.12, stuck_s: 4,
             ramp_rad_s: 0.004, k_lean: 0.6, ki_lean: 0.3, lean_ff_rad: 0.03, max_lean_rad: 0.15, min_lean_rad: 0.0}
    until: {behaviour_done: true}
  - name: held_right_release
    behaviour: back_off
    modes: {s: D}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1}
  - name: held_right_away
    behaviour: back_off
    modes: {s: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 3}
  - name: held_right_return
    behaviour: line_up
    modes: {s: P, y: P, a: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, max_offset_m: 0.05, offset_gain_m_per_rad: 0.5,
             turn_tol_rad: 0.03, lookahead_m: 1.5, steer_lead: 0.3, yaw_gain_per_s: 1.0, tol_m: 0.02,
             align_tol_rad: 0.02, pre_slot_m: 0.5, min_ahead_m: 0.3, done_gap_m: 0.03, mind_reach: true}
    until: {behaviour_done: true, timeout_s: 40}
    next: push
  - name: held_left_ease
    behaviour: back_off
    modes: {s: D, fb: off}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1}
  - name: held_left_back
    behaviour: back_off
    modes: {s: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {box_gap_above_m: 0.45, timeout_s: 10}
  - name: held_left_line_up
    behaviour: line_up
    modes: {s: P, y: P, a: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, face: left, standoff_m: 0.5, turn_tol_rad: 0.03, steer_lead: 0.3, yaw_gain_per_s: 1.0,
             tol_m: 0.02, align_tol_rad: 0.1, done_gap_m: 0.03, mind_reach: true}
    until: {behaviour_done: true, timeout_s: 40}
  - name: held_left_nudge
    behaviour: nudge
    modes: {s: D}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, face: left, speed_m_s: 0.05, moved_m: 0.12, stuck_s: 4,
             ramp_rad_s: 0.004, k_lean: 0.6, ki_lean: 0.3, lean_ff_rad: 0.03, max_lean_rad: 0.15, min_lean_rad: 0.0}
    until: {behaviour_done: true}
  - name: held_left_release
    behaviour: back_off
    modes: {s: D}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1}
  - name: held_left_away
    behaviour: back_off
    modes: {s: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 3}
  - name: held_left_return
    behaviour: line_up
    modes: {s: P, y: P, a: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, max_offset_m: 0.05, offset_gain_m_per_rad: 0.5,
             turn_tol_rad: 0.03, lookahead_m: 1.5, steer_lead: 0.3, yaw_gain_per_s: 1.0, tol_m: 0.02,
             align_tol_rad: 0.02, pre_slot_m: 0.5, min_ahead_m: 0.3, done_gap_m: 0.03, mind_reach: true}
    until: {behaviour_done: true, timeout_s: 40}
    next: push
  - name: caught_right_ease
    behaviour: back_off
    modes: {s: P}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1}
  - name: caught_right_back
    behaviour: back_off
    modes: {s: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {box_gap_above_m: 0.45, timeout_s: 10}
  - name: caught_right_turn
    behaviour: turn
    modes: {y: D}
    params: {angle_deg: 90, rate_rad_s: 0.5, brake_rad_s2: 0.5}
    until: {turned_deg: 87, yaw_rate_below: 0.1, timeout_s: 15}
  - name: caught_right_settle
    behaviour: hold
    modes: {y: P}
    until: {elapsed_s: 1.5}
  - name: caught_right_line_up
    behaviour: line_up
    modes: {s: P, y: P, a: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, face: right, standoff_m: 0.5, turn_tol_rad: 0.03, steer_lead: 0.3, yaw_gain_per_s: 1.0,
             tol_m: 0.02, align_tol_rad: 0.1, done_gap_m: 0.03, mind_reach: true}
    until: {behaviour_done: true, timeout_s: 40}
  - name: caught_right_nudge
    behaviour: nudge
    modes: {s: D}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, face: right, speed_m_s: 0.03, moved_m: 0.05, stuck_s: 4,
             bay_clear_m: 0.01, max_moved_m: 0.35,
             ramp_rad_s: 0.004, k_lean: 0.6, ki_lean: 0.3, lean_ff_rad: 0.03, max_lean_rad: 0.15, min_lean_rad: 0.0}
    until: {behaviour_done: true}
  - name: caught_right_release
    behaviour: back_off
    modes: {s: D}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1}
  - name: caught_right_away
    behaviour: back_off
    modes: {s: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {box_clear_m: 0.45, timeout_s: 10}
  - name: caught_right_turn_back
    behaviour: turn
    modes: {y: D}
    params: {angle_deg: -90, rate_rad_s: 0.5, brake_rad_s2: 0.5}
    until: {turned_deg: 87, yaw_rate_below: 0.1, timeout_s: 15}
  - name: caught_right_settle_back
    behaviour: hold
    modes: {y: P}
    until: {elapsed_s: 1.5}
    next: back_off
  - name: caught_left_ease
    behaviour: back_off
    modes: {s: P}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1}
  - name: caught_left_back
    behaviour: back_off
    modes: {s: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {box_gap_above_m: 0.45, timeout_s: 10}
  - name: caught_left_turn
    behaviour: turn
    modes: {y: D}
    params: {angle_deg: -90, rate_rad_s: 0.5, brake_rad_s2: 0.5}
    until: {turned_deg: 87, yaw_rate_below: 0.1, timeout_s: 15}
  - name: caught_left_settle
    behaviour: hold
    modes: {y: P}
    until: {elapsed_s: 1.5}
  - name: caught_left_line_up
    behaviour: line_up
    modes: {s: P, y: P, a: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, face: left, standoff_m: 0.5, turn_tol_rad: 0.03, steer_lead: 0.3, yaw_gain_per_s: 1.0,
             tol_m: 0.02, align_tol_rad: 0.1, done_gap_m: 0.03, mind_reach: true}
    until: {behaviour_done: true, timeout_s: 40}
  - name: caught_left_nudge
    behaviour: nudge
    modes: {s: D}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, face: left, speed_m_s: 0.03, moved_m: 0.05, stuck_s: 4,
             bay_clear_m: 0.01, max_moved_m: 0.35,
             ramp_rad_s: 0.004, k_lean: 0.6, ki_lean: 0.3, lean_ff_rad: 0.03, max_lean_rad: 0.15, min_lean_rad: 0.0}
    until: {behaviour_done: true}
  - name: caught_left_release
    behaviour: back_off
    modes: {s: D}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1}
  - name: caught_left_away
    behaviour: back_off
    modes: {s: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {box_clear_m: 0.45, timeout_s: 10}
  - name: caught_left_turn_back
    behaviour: turn
    modes: {y: D}
    params: {angle_deg: 90, rate_rad_s: 0.5, brake_rad_s2: 0.5}
    until: {turned_deg: 87, yaw_rate_below: 0.1, timeout_s: 15}
  - name: caught_left_settle_back
    behaviour: hold
    modes: {y: P}
    until: {elapsed_s: 1.5}
    next: back_off
  - name: beside_right_ease
    behaviour: back_off
    modes: {s: P}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1}
  - name: beside_right_back
    behaviour: back_off
    modes: {s: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {box_gap_above_m: 0.45, timeout_s: 10}
  - name: beside_right_turn
    behaviour: turn
    modes: {y: D}
    params: {angle_deg: 90, rate_rad_s: 0.5, brake_rad_s2: 0.5}
    until: {turned_deg: 87, yaw_rate_below: 0.1, timeout_s: 15}
  - name: beside_right_settle
    behaviour: hold
    modes: {y: P}
    until: {elapsed_s: 1.5}
  - name: beside_right_line_up
    behaviour: line_up
    modes: {s: P, y: P, a: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, face: right, standoff_m: 0.5, turn_tol_rad: 0.03, steer_lead: 0.3, yaw_gain_per_s: 1.0,
             tol_m: 0.02, align_tol_rad: 0.1, done_gap_m: 0.03, mind_reach: true}
    until: {behaviour_done: true, timeout_s: 40}
  - name: beside_right_nudge
    behaviour: nudge
    modes: {s: D}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, face: right, speed_m_s: 0.03, moved_m: 0.05, stuck_s: 4,
             axis_tol_m: 0.05, max_moved_m: 0.6,
             ramp_rad_s: 0.004, k_lean: 0.6, ki_lean: 0.3, lean_ff_rad: 0.03, max_lean_rad: 0.15, min_lean_rad: 0.0}
    until: {behaviour_done: true}
  - name: beside_right_release
    behaviour: back_off
    modes: {s: D}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1}
  - name: beside_right_away
    behaviour: back_off
    modes: {s: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {box_clear_m: 0.45, timeout_s: 10}
  - name: beside_right_turn_back
    behaviour: turn
    modes: {y: D}
    params: {angle_deg: -90, rate_rad_s: 0.5, brake_rad_s2: 0.5}
    until: {turned_deg: 87, yaw_rate_below: 0.1, timeout_s: 15}
  - name: beside_right_settle_back
    behaviour: hold
    modes: {y: P}
    until: {elapsed_s: 1.5}
    next: back_off
  - name: beside_left_ease
    behaviour: back_off
    modes: {s: P}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1}
  - name: beside_left_back
    behaviour: back_off
    modes: {s: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {box_gap_above_m: 0.45, timeout_s: 10}
  - name: beside_left_turn
    behaviour: turn
    modes: {y: D}
    params: {angle_deg: -90, rate_rad_s: 0.5, brake_rad_s2: 0.5}
    until: {turned_deg: 87, yaw_rate_below: 0.1, timeout_s: 15}
  - name: beside_left_settle
    behaviour: hold
    modes: {y: P}
    until: {elapsed_s: 1.5}
  - name: beside_left_line_up
    behaviour: line_up
    modes: {s: P, y: P, a: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, face: left, standoff_m: 0.5, turn_tol_rad: 0.03, steer_lead: 0.3, yaw_gain_per_s: 1.0,
             tol_m: 0.02, align_tol_rad: 0.1, done_gap_m: 0.03, mind_reach: true}
    until: {behaviour_done: true, timeout_s: 40}
  - name: beside_left_nudge
    behaviour: nudge
    modes: {s: D}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, face: left, speed_m_s: 0.03, moved_m: 0.05, stuck_s: 4,
             axis_tol_m: 0.05, max_moved_m: 0.6,
             ramp_rad_s: 0.004, k_lean: 0.6, ki_lean: 0.3, lean_ff_rad: 0.03, max_lean_rad: 0.15, min_lean_rad: 0.0}
    until: {behaviour_done: true}
  - name: beside_left_release
    behaviour: back_off
    modes: {s: D}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1}
  - name: beside_left_away
    behaviour: back_off
    modes: {s: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {box_clear_m: 0.45, timeout_s: 10}
  - name: beside_left_turn_back
    behaviour: turn
    modes: {y: D}
    params: {angle_deg: 90, rate_rad_s: 0.5, brake_rad_s2: 0.5}
    until: {turned_deg: 87, yaw_rate_below: 0.1, timeout_s: 15}
  - name: beside_left_settle_back
    behaviour: hold
    modes: {y: P}
    until: {elapsed_s: 1.5}
    next: back_off
  - name: jam_release
    behaviour: back_off
    modes: {s: P}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1}
    next: back_off
  - name: release
    behaviour: back_off
    modes: {s: D, fb: off}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1}
  - name: back_off
    behaviour: back_off
    modes: {s: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {box_gap_above_m: 0.3, timeout_s: 10}
    next: approach
  - name: done
    behaviour: back_off
    modes: {s: P}
    until: {box_gap_above_m: 0.3}
  - name: rest
    behaviour: hold
  # A push that needs the robot to face beyond π_y(P)'s reach (the box's push heading more
  # than 80° from the torso-square heading; the reach is k_y·60° = 90°): turn round in
  # π_y(D) to face it, stop with D→P (Eq. 12 re-centres the reach on the new heading), and
  # line up again (paper §V-A: yaw position control most of the time, "except when rotating
  # the robot's body beyond the teleoperator's limited workspace").
  - name: face_turn
    behaviour: turn
    modes: {y: D}
    params: {to: box_face, rate_rad_s: 0.6, brake_rad_s2: 0.5, done_tol_deg: 8, done_rate_rad_s: 1.0}
    until: {behaviour_done: true, timeout_s: 20}
  - name: face_settle
    behaviour: hold
    modes: {y: P}
    until: {elapsed_s: 1.0}
    next: approach
