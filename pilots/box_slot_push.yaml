# The one-long-push slotting pilot of issue 17, the pilot of every box_slot scenario
# (scenarios/box_slot_d{1,2,3}_*.yaml). Over the seed sweep (scenarios/batches/slot_seeds.yaml:
# the nine box_slot scenarios × seeds 1–10, the human variability on) at the model's hand
# friction 0.3: 90 of 90 seated, and 90 of 90 over seeds 11–20 — 180 of 180, no falls
# (docs/slotting_notes.md, sessions 11 and 15): d1 10.5 kg 37–56 s, 7.5 kg 37–80 s, 5 kg 41–66 s;
# d2 10.5 kg 53–100 s; d3 10.5 kg 36–51 s (at most 2 strokes). Against set-ups no scenario has
# (scenarios/batches/slot_generalise.yaml), 152 of 153. Also the stuck box's pilot
# (scenarios/box_slot_stuck*.yaml, since 2026-12-18: seated at 111.6 s against the stroke
# pilot's 241.5 s). The stroke pilot (pilots/box_slot.yaml) is no scenario's now; it is kept as
# the reference the fidelity figures are measured against (--set pilot=pilots/box_slot.yaml).
# Measure it with
#   build/dlmsim batch scenarios/batches/slot_seeds.yaml --set pilot=pilots/box_slot_push.yaml \
#     --jobs 2 --out DIR && tools/slot_metrics DIR
# (add --set world.robot.hand_friction=0.7 for the rubber hand).
#
# Box slotting (paper §V-A, Fig. 5) as the paper's pilot did it: line up in π_s(P), then one
# long push in π_s(D) that steers the box onto the bay's axis, and a final push only when the
# box needs one. π_y(P) and π_A(P) throughout the push (joint-space arms, as the pilot
# preferred); the pilot sees the box, the slot and its hands (after its 0.15 s reaction delay)
# and feels its own lean. (Measured with the seed sweeps' variability on: postural sway and
# motor noise, docs/pilot_variability.md.)
#
# The push (push_stroke), what each group of params does:
#  - lean by feel: the pilot does not know the box's mass; it leans in at ramp_rad_s while its
#    hands are on a box that does not move, then holds its own speed near speed_m_s with a
#    slow PI (k_lean, ki_lean on its own speed, own_speed): the box, pushed at constant lean,
#    speeds up by ≈ 15 m/s² per radian of excess lean, so a faster loop surges and loses the
#    box. It slows within slow_within_m of the seat and while the box still needs a big turn
#    (turn_slow_rad: pushed slower, the box turns more per metre). A stiffer posture
#    (balance pitch_omega_n 8) and holding the lean against the haptic pull (adapt_per_s 4)
#    keep the robot's surge from pulling the pilot into the push (docs/slotting_notes.md).
#    Going faster than overspeed_ratio times the speed wanted (a box that broke free near
#    the bay, where the speed wanted is low), the pilot takes its lean off at
#    overspeed_ease_rad_s, down to upright: the slow PI alone was still leaning when the box
#    hit the backrest or a wall's end, the wheels spun and the robot fell over the box;
#  - the arm lift (lift_m): the hands are raised as the robot pitches and lift once the pilot
#    leans in, and stay lifted for the push. Held on the face, the rubber hands' friction would
#    carry ≈ 15 N up (docs/contact_physics.md), a fifth less push and lean; in the closed loop
#    the raised hands slide up to the box's top edge within half a second and push there, and
#    the measured lift averages near zero (lift_force_mean_n; docs/slotting_notes.md, session 14);
#  - steering: the path is the slot's axis, aimed at a point on it at least min_ahead_m ahead
#    of the box and no nearer the seat than pre_slot_m. With min_ahead_m 0.3, a box 10 cm off
#    the axis near the bay was aimed so sharply back onto it that it turned the wrong way
#    first, and reached the mouth turned too little and was caught on a wall's end. 0.5 halves
#    the median at d2 10.5 kg (docs/slotting_notes.md, session 15). The robot's heading leads
#    the box toward the path's heading (angle_gain: the
#    paper's "forward movement at a slight angle", π_y(P)), and the hands move along the face
#    and one pushes out — the r-adjustment of Fig. 5D/E (shift_gain_m_per_rad: right of the
#    face's centre turns the box left; reach_gain: the hand on the side to go to reaches
#    further, RHx); the stance the line-up takes is off-centre for the turn ahead (the paper's
#    pre-contact alignment);
#  - when to stop: the box seen home (seated: → seated_ease; against the backrest, square
#    within 0.05 rad and within 4 cm of the axis — the bay's play each side: a box lying
#    against a side wall cannot be pushed nearer the axis, and with 3 cm the pilot pushed
#    such a box to a stall again and again), a box that stops dead near the
#    bay (halt_s: it hit the backrest or a wall's end — "once the box stops moving, the pilot
#    ceases pushing"; → stop), the robot pitching on a box that will not give (stall), or the
#    box nearly at the bay but not lined up with it (align_*: stop short, line up again
#    off-centre and make the final push). A long push that brings the box within
#    coast_within_m of the seat takes its lean off there: the box slides the last 5 cm on its
#    momentum, rather than meeting the backrest with the robot leaning 0.2 rad on it. A light
#    box (slid under less than halt_light_rad of lean) that comes to rest as the pilot eases
#    off a surge (its lean when the box last moved under half the most it leant while it
#    slid: halt_lean_ratio) has hit nothing: the pilot leans in again instead of stopping,
#    backing off and lining up afresh — a 7.5 kg box at destination 1 took 8 strokes of
#    10–14 cm that way. Seen against a wall's end, coasting into the seat, or still turned
#    more than align_yaw_rad from the path (the pause is the chance to line up off-centre
#    for the turn), it halts.
# Stopping: the lean is eased in π_s(D) in 0.45 s with the hands still on the box (a box that
# stopped dead under the lean spins the wheels; easing in D, which does not track the wheels'
# speed, lets them grip again: eased in 0.3 s off a box caught at the bay's mouth at 0.26 rad
# of pitch, the wheels spun and the robot fell; in 1 s, the robot standing up pushed a
# heavy box on 13 cm, ran into it as it stopped, and fell back) and the hands are drawn off it — at the seat in 1 s
# (seated_ease): the box is against the backrest, and easing a 0.16 rad lean in 0.3 s there
# made the wheels drive forward into it and spin (odometry 3.6 m/s, torque at its 7 N·m
# limit), and the switch to π_s(P) after it spun the robot round and over; the pilot stays in π_s(D) until
# it sees the robot upright (pitch_below_rad) and not bouncing (speed_below 0.6 m/s: D does
# not brake an upright robot rolling back, P does — held for 0.1 m/s, most releases ran to
# their 4 s with the robot rolling back at 0.2–0.7 m/s), the hands off the face
# (box_gap_above_m) and the haptic force has died down (force_below_n: in D it pulls the
# operator toward the robot's DCM, so a robot still leaning on the box is felt), 4 s at most;
# only then does it switch to π_s(P) and back away. Switched at once, a robot still leaning
# 0.05 rad on the box, or bouncing back off a box that stopped dead (±2 m/s), is thrown about
# by K_vel and falls. The same holds for every release in the recoveries, and the jammed
# push's ease (caught_*, beside_*) is in D too.
#
# Recoveries, from what the pilot sees and feels (kept from the stroke pilot, see
# docs/slotting_notes.md and docs/stuck_box_notes.md): a box caught on a side wall's open end
# at the bay's mouth (box_caught) is first pushed again from behind — the pilot backs off and
# lines up afresh, which frees a light box — and only when a push jams a second time with the
# box where the first left it (jams_here_at_least: 2, the pilot remembers) is it nudged from
# that side: a quarter turn in π_y(D) there and back, Eq. 12 on each D→P, the stance moved
# along the side face so the nudge also turns the box toward the slot (side_turn_gain). A box
# heading beside the bay (box_beside_mouth) is nudged from that side at once. The side
# nudges' wheels stand near the bay's walls; a wheel against a wall climbs it and throws the
# robot over (docs/slotting_notes.md, session 8), so the fewer nudges the better. A box jammed
# far from the bay (the stuck box, Fig. 7) is probed with one hand and, felt held on one side,
# nudged off the obstacle. For the probe the pilot asks for moment feedback (the HMI's
# button, modes.fb: on in probe_right; paper §V-C) and lets go of it in the phases after it
# (fb: off). It leans in at 0.1 rad: the long push stalls at 0.26 rad of pitch, and at 0.06 the
# robot stood up, the hands left the face and the probe felt 0.67 N·m, under the 1 N·m that
# says "held". The held-side nudges keep the elbows bent (hands 0.25 m forward and 0.5 m down,
# within the operator's 0.58 m reach; the push posture's 0.30 and 0.55 is out of it): a
# straight arm carries a push along itself in its links, which no motor feels, so the hand
# force the robot estimates and feeds back (Eq. 25) missed it: two thirds of the stuck box's
# hand-force error came from the nudge (docs/stuck_box_notes.md). Going round to the held side
# is most of the time from the felt moment to a freed box (issue 18 asks 15 s): the line-up
# drives there at 0.3 m/s, stands 0.4 m off the side face (0.5 before) and creeps in at 0.1
# m/s (0.05, as behind the box: 7 s of creep), and the nudge leans in at 0.01 rad/s (0.004),
# which together free it 21–27 s after the felt moment instead of 27–34 s. Backing off only
# 0.25 m before going round (0.45) saved more and fell going round the box.
# Without feedback (feedback.moment_gain 0) the probe feels nothing; when the box
# jams again where it jammed before (jams_here_at_least, remembered), the pilot tries the side
# nudges blind, in its own order: the right at the second jam there, the left at the third. The eases after a caught or beside push, and `stop`, hand over to π_s(P) below
# 0.8 m/s: an upright robot rolled back from the box at a steady 0.6–0.7 m/s in π_s(D), which
# does not brake it, 2.4–2.7 m to the 4 s timeout (in `stop` after the seat, 2.7 m at d1
# 10.5 kg: most of its robot path; docs/slotting_notes.md, session 16).
name: box_slot
settings: {reaction_delay_s: 0.15, balance: {pitch_omega_n: 8}}
phases:
  - name: approach
    behaviour: line_up
    modes: {s: P, y: P, a: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, max_offset_m: 0.05, offset_gain_m_per_rad: 0.5,
             turn_tol_rad: 0.03, lookahead_m: 1.5, steer_lead: 1.0, tol_m: 0.02, align_tol_rad: 0.02,
             pre_slot_m: 0.5, min_ahead_m: 0.5, max_turn_rate_rad_s: 1.0, mind_reach: true}
    branches:
      - {when: {face_off_centre_deg: 80}, next: face_turn}
      - {when: {box_gap_below_m: 0.03, box_seated_m: 0.15, box_seated_lateral_m: 0.04, box_seated_yaw_rad: 0.1}, next: final_push}
      - {when: {box_seated_m: 0.012, box_seated_lateral_m: 0.04, box_seated_yaw_rad: 0.05, box_still_s: 0.5}, next: done}
    until: {box_gap_below_m: 0.03, timeout_s: 25}
  - name: push
    behaviour: push_stroke
    modes: {s: D}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, edge_margin_m: 0.035,
             ramp_rad_s: 0.03, lean_ff_rad: 0.05, max_lean_rad: 0.25, min_lean_rad: -0.1, speed_m_s: 0.2,
             final_speed_m_s: 0.06, slow_within_m: 0.8, turn_slow_rad: 0.3,
             k_lean: 0.06, ki_lean: 0.05, setpoint_weight: 1.0, own_speed: true, adapt_per_s: 4.0, overspeed_ratio: 2.5, overspeed_ease_rad_s: 0.3,
             lift_m: 0.12,
             lookahead_m: 1.5, pre_slot_m: 0.5, min_ahead_m: 0.5,
             angle_gain: 1.0, max_angle_rad: 0.25, angle_damping_s: 0.5, max_curvature_per_m: 0.6,
             shift_gain_m_per_rad: 0.3, shift_damping_m_s_per_rad: 0.2, max_offset_m: 0.06, centre_rate_per_s: 2.0,
             max_shift_m: 0.08, reach_gain: 0.5, max_reach_m: 0.04,
             stroke_m: 4.0, turn_stroke_m: 4.0, max_rel_rad: 0.3, max_drift_m: 0.1, stuck_s: 0, tip_rad: 0.35,
             stall_pitch_rad: 0.25, stall_s: 0.5, halt_s: 0.15, halt_within_m: 0.8, coast_within_m: 0.05,
             halt_lean_ratio: 0.5, halt_light_rad: 0.14,
             align_check_m: 1.0, align_mouth_m: 0.3, align_yaw_rad: 0.1, align_lateral_m: 0.08}
    branches:
      - {when: {box_seated_m: 0.012, box_seated_lateral_m: 0.04, box_seated_yaw_rad: 0.05, box_still_s: 0.2}, next: seated_ease}
      - {when: {jams_here_at_least: 2, box_caught: right, caught_within_m: 0.015}, next: caught_right_ease}
      - {when: {jams_here_at_least: 2, box_caught: left, caught_within_m: 0.015}, next: caught_left_ease}
      - {when: {jams_here_at_least: 3, box_off_seat_m: 0.8}, next: held_left_ease}
      - {when: {jams_here_at_least: 2, box_off_seat_m: 0.8}, next: held_right_ease}
      - {when: {behaviour_jammed: true, box_off_seat_m: 0.8}, next: probe_right}
      - {when: {behaviour_jammed: true}, next: stop}
      - {when: {behaviour_done: true, box_beside_mouth: right}, next: beside_right_ease}
      - {when: {behaviour_done: true, box_beside_mouth: left}, next: beside_left_ease}
    until: {behaviour_done: true}
    next: release
  - name: stop
    behaviour: back_off
    modes: {s: D}
    params: {ease_s: 0.45, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1, pitch_below_rad: 0.035, speed_below: 0.8, force_below_n: 15, box_gap_above_m: 0.03, timeout_s: 4}
    next: back_off
  - name: release
    behaviour: back_off
    modes: {s: D, fb: off}
    params: {ease_s: 0.3, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 0.8, pitch_below_rad: 0.035, speed_below: 0.6, force_below_n: 15, box_gap_above_m: 0.03, timeout_s: 4}
  - name: back_off
    behaviour: back_off
    modes: {s: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55}
    branches:
      - {when: {box_seated_m: 0.012, box_seated_lateral_m: 0.04, box_seated_yaw_rad: 0.05, box_still_s: 0.5}, next: done}
    until: {box_gap_above_m: 0.3, timeout_s: 10}
    next: approach
  - name: seated_ease
    behaviour: back_off
    modes: {s: D}
    params: {ease_s: 1.0, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.5, pitch_below_rad: 0.035, speed_below: 0.6, force_below_n: 15, box_gap_above_m: 0.03, timeout_s: 4}
  - name: done
    behaviour: back_off
    modes: {s: P}
    until: {box_gap_above_m: 0.3}
  - name: rest
    behaviour: hold
    params: {keep_yaw: true}
  # ---- recoveries ----
  - name: probe_right
    behaviour: probe_push
    modes: {s: D, fb: on}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, hand: right, reach_m: 0.12, ramp_s: 1.0, lean_rad: 0.1}
    branches:
      - {when: {moment_above_nm: 1.0, box_still_s: 1.0}, next: held_right_ease}
      - {when: {box_moved_m: 0.02}, next: release}
    until: {elapsed_s: 3}
  - name: probe_left
    behaviour: probe_push
    modes: {s: D}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, hand: left, reach_m: 0.12, ramp_s: 1.0, lean_rad: 0.1}
    branches:
      - {when: {moment_above_nm: 1.0, box_still_s: 1.0}, next: held_left_ease}
      - {when: {box_moved_m: 0.02}, next: release}
    until: {elapsed_s: 3}
    next: release
  - name: held_right_ease
    behaviour: back_off
    modes: {s: D, fb: off}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1, pitch_below_rad: 0.035, speed_below: 0.6, force_below_n: 15, box_gap_above_m: 0.03, timeout_s: 4}
  - name: held_right_back
    behaviour: back_off
    modes: {s: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {box_gap_above_m: 0.45, timeout_s: 10}
  - name: held_right_line_up
    behaviour: line_up
    modes: {s: P, y: P, a: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, face: right, standoff_m: 0.4, turn_tol_rad: 0.03, steer_lead: 0.3, yaw_gain_per_s: 1.0,
             tol_m: 0.02, align_tol_rad: 0.1, done_gap_m: 0.03, mind_reach: true, creep_m_s: 0.1, speed_m_s: 0.3}
    until: {behaviour_done: true, timeout_s: 40}
  - name: held_right_nudge
    behaviour: nudge
    modes: {s: D}
    params: {hand_spread_m: -0.09, hand_forward_m: 0.25, hand_down_m: 0.5, face: right, speed_m_s: 0.05, moved_m: 0.12, stuck_s: 4,
             ramp_rad_s: 0.01, k_lean: 0.6, ki_lean: 0.3, lean_ff_rad: 0.03, max_lean_rad: 0.15, min_lean_rad: 0.0}
    until: {behaviour_done: true}
  - name: held_right_release
    behaviour: back_off
    modes: {s: D}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1, pitch_below_rad: 0.035, speed_below: 0.6, force_below_n: 15, box_gap_above_m: 0.03, timeout_s: 4}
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
             align_tol_rad: 0.02, pre_slot_m: 0.5, min_ahead_m: 0.5, done_gap_m: 0.03, mind_reach: true}
    until: {behaviour_done: true, timeout_s: 40}
    next: push
  - name: held_left_ease
    behaviour: back_off
    modes: {s: D, fb: off}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1, pitch_below_rad: 0.035, speed_below: 0.6, force_below_n: 15, box_gap_above_m: 0.03, timeout_s: 4}
  - name: held_left_back
    behaviour: back_off
    modes: {s: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {box_gap_above_m: 0.45, timeout_s: 10}
  - name: held_left_line_up
    behaviour: line_up
    modes: {s: P, y: P, a: P}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, face: left, standoff_m: 0.4, turn_tol_rad: 0.03, steer_lead: 0.3, yaw_gain_per_s: 1.0,
             tol_m: 0.02, align_tol_rad: 0.1, done_gap_m: 0.03, mind_reach: true, creep_m_s: 0.1, speed_m_s: 0.3}
    until: {behaviour_done: true, timeout_s: 40}
  - name: held_left_nudge
    behaviour: nudge
    modes: {s: D}
    params: {hand_spread_m: -0.09, hand_forward_m: 0.25, hand_down_m: 0.5, face: left, speed_m_s: 0.05, moved_m: 0.12, stuck_s: 4,
             ramp_rad_s: 0.01, k_lean: 0.6, ki_lean: 0.3, lean_ff_rad: 0.03, max_lean_rad: 0.15, min_lean_rad: 0.0}
    until: {behaviour_done: true}
  - name: held_left_release
    behaviour: back_off
    modes: {s: D}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1, pitch_below_rad: 0.035, speed_below: 0.6, force_below_n: 15, box_gap_above_m: 0.03, timeout_s: 4}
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
             align_tol_rad: 0.02, pre_slot_m: 0.5, min_ahead_m: 0.5, done_gap_m: 0.03, mind_reach: true}
    until: {behaviour_done: true, timeout_s: 40}
    next: push
  - name: caught_right_ease
    behaviour: back_off
    modes: {s: D}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1, pitch_below_rad: 0.035, speed_below: 0.8, force_below_n: 15, box_gap_above_m: 0.03, timeout_s: 4}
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
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, face: right, standoff_m: 0.5, turn_tol_rad: 0.03, steer_lead: 0.3, yaw_gain_per_s: 1.0, side_turn_gain_m_per_rad: 0.3,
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
    until: {elapsed_s: 1.1, pitch_below_rad: 0.035, speed_below: 0.6, force_below_n: 15, box_gap_above_m: 0.03, timeout_s: 4}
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
    modes: {s: D}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1, pitch_below_rad: 0.035, speed_below: 0.8, force_below_n: 15, box_gap_above_m: 0.03, timeout_s: 4}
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
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, face: left, standoff_m: 0.5, turn_tol_rad: 0.03, steer_lead: 0.3, yaw_gain_per_s: 1.0, side_turn_gain_m_per_rad: 0.3,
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
    until: {elapsed_s: 1.1, pitch_below_rad: 0.035, speed_below: 0.6, force_below_n: 15, box_gap_above_m: 0.03, timeout_s: 4}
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
    modes: {s: D}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1, pitch_below_rad: 0.035, speed_below: 0.8, force_below_n: 15, box_gap_above_m: 0.03, timeout_s: 4}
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
    until: {elapsed_s: 1.1, pitch_below_rad: 0.035, speed_below: 0.6, force_below_n: 15, box_gap_above_m: 0.03, timeout_s: 4}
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
    modes: {s: D}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, hand_spread_m: -0.09, hand_down_m: 0.55}
    until: {elapsed_s: 1.1, pitch_below_rad: 0.035, speed_below: 0.8, force_below_n: 15, box_gap_above_m: 0.03, timeout_s: 4}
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
    until: {elapsed_s: 1.1, pitch_below_rad: 0.035, speed_below: 0.6, force_below_n: 15, box_gap_above_m: 0.03, timeout_s: 4}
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
  # The last few centimetres into the seat (the box seen within 15 cm of it, square and on the
  # axis, hands on the face): a short push that regulates the box's speed, not the robot's
  # (own_speed false), with a fast PI. The long push's slow loop leant on into the break-away
  # (0.15 rad held for 0.6 s), the box hit the backrest at 0.15 m/s with the robot pitched
  # 0.2 rad on it, a wheel unloaded and spun, and the robot fell (3 of the long push's 5
  # failures over the seed sweep). Here the lean comes off as soon as the box moves: the
  # robot stands up under itself, its base carries the box home, and the box meets the
  # backrest with the robot near upright (pitch ≈ 0.1 rad, not 0.2) — docs/slotting_notes.md,
  # session 10.
  - name: final_push
    behaviour: push_stroke
    modes: {s: D}
    params: {hand_spread_m: -0.09, hand_down_m: 0.55, edge_margin_m: 0.035,
             ramp_rad_s: 0.02, lean_ff_rad: 0.05, max_lean_rad: 0.2, min_lean_rad: 0.0, speed_m_s: 0.05,
             k_lean: 0.6, ki_lean: 0.3, own_speed: false, adapt_per_s: 4.0, overspeed_ratio: 1.5, overspeed_ease_rad_s: 0.5,
             lift_m: 0.12, lookahead_m: 1.5, pre_slot_m: 0.5, min_ahead_m: 0.5,
             stroke_m: 0.3, max_rel_rad: 0.3, max_drift_m: 0.1, tip_rad: 0.35,
             stall_pitch_rad: 0.25, stall_s: 0.5, halt_s: 0.15, halt_within_m: 0.8}
    branches:
      - {when: {box_seated_m: 0.012, box_seated_lateral_m: 0.04, box_seated_yaw_rad: 0.05, box_still_s: 0.2}, next: seated_ease}
      - {when: {behaviour_jammed: true}, next: stop}
    until: {behaviour_done: true}
    next: release
