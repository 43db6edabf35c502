# Collaborative carry, follower role in P/P throughout (paper Fig. 6C): after latching the
# operator keeps velocity mode and joint-space arms and follows the collaborator by eye —
# leaning for the speed it sees them walk and for the distance it sees change, and turning
# the hands with the bar it sees. Every error in that estimate (its reaction delay, its lag
# in judging speed) is a position error the stiff base and arms push and pull on the
# collaborator with.
name: hrc_follower_stiff
settings: {reaction_delay_s: 0.15, balance: {pitch_zeta: 2.0}}
phases:
  - name: latch
    behaviour: latch_bar
    modes: {s: P, y: P, a: P}
    until: {latched: true, timeout_s: 15}
  - name: follow
    behaviour: follow_bar
    params: {track_gain_per_s: 1.0, speed_gain: 1.0, arm_track: 1.0, adapt_per_s: 2.0}
