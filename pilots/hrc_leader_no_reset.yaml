# Collaborative carry, leader role (paper §V-B, Fig. 6D): latch onto the bar in P/P, then
# stay in P/P (velocity mode, heading by π_y(P), joint-space arms: stiff and precise) and
# lead the collaborator along a 1.5 m arc to the left, turning the bar with the hands (as
# pilots/hrc_leader.yaml does) — the left pulled back, the right pushed forward.
# It never resets in π_s(D): when the collaborator resists, it pushes through in P, its
# desired position running ahead (scenarios/hrc_leader_no_reset.yaml, the ablation of
# pilots/hrc_leader.yaml's resets).
name: hrc_leader_no_reset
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
    params: {radius_m: 1.5, angle_deg: 65, speed_m_s: 0.15, hands_turn_per_s: 0.5}
