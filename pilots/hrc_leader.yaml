# Collaborative carry, leader role (paper §V-B, Fig. 6D): latch onto the bar in P/P, then
# lead mostly in P/P (velocity mode, heading by π_y(P), joint-space arms: stiff and precise)
# along a 1.5 m arc to the left, turning the bar and the collaborator with the hands — the
# left pulled back, the right pushed forward, as far apart as the turn rate wanted
# (`hands_turn_per_s` 0.5: 0.1 rad/s of turn is 0.2 rad of bar to base), while the base turns
# toward the bar as seen; so the bar turns as fast as the hands are apart (Fig. 6D, t = 44 s).
# "At times, the teleoperator would switch into π_s(D) to reset the desired base position
# ... if they noticed the robot was leaning too far or the human collaborator was resisting
# motion" (§V-B): the pilot leaves the lead for a reset when it sees the robot lean forward
# past 0.08 rad (a lead leans back, −0.03 to −0.06 rad; only a held-back robot leans into
# the bar), or feels the haptic force turn to pushing it forward (in a lead it pulls the
# operator back, 8–47 N, as the operator leans for speed; checked from 1.5 s into a lead,
# past the switch's transient). The reset: π_s(D) for at least 0.5 s, standing against the
# felt force (−4 mrad/N, as the follower does), until the robot is back within 0.05 rad of
# upright; the switch back to P resets the desired position (Eq. 6), and the lead goes on
# along the same arc (lead_arc resumes).
name: hrc_leader
settings: {reaction_delay_s: 0.15, balance: {pitch_zeta: 2.0}}
phases:
  - name: latch
    behaviour: latch_bar
    modes: {s: P, y: P, a: P}
    until: {latched: true, timeout_s: 15}
  - name: settle
    behaviour: follow_bar
    until: {elapsed_s: 1.0}
  - name: lead
    behaviour: lead_arc
    modes: {s: P}
    params: {radius_m: 1.5, angle_deg: 65, speed_m_s: 0.15, hands_turn_per_s: 0.5}
    branches:
      - {when: {pitch_above_rad: 0.08}, next: reset}
      - {when: {elapsed_s: 1.5, push_felt_above_n: 0}, next: reset}
  - name: reset
    behaviour: follow_bar
    modes: {s: D}
    params: {yield_rad_per_n: -0.004}
    until: {elapsed_s: 0.5, pitch_below_rad: 0.05}
    next: lead
