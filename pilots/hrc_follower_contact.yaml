# Collaborative carry, follower role (paper §V-B, Fig. 6A/B): approach the bar and latch on
# in P/P (velocity mode, joint-space arms: precise, nothing to regulate), then switch to
# π_s(D) and π_A(D) and let the collaborator lead: the operator stands and yields to the
# haptic force, so the robot goes where the bar is pulled and the arms' impedance gives when
# the bar is turned.
# For Eq. 4 with its contact term on (scenarios/hrc_follower_contact.yaml): the felt force is
# then mostly the bar's pull on the hands, and giving way to it is following. With the ξ term
# alone, yielding like this runs away (pilots/hrc_follower.yaml, docs/carry_notes.md).
name: hrc_follower_contact
settings: {reaction_delay_s: 0.15, balance: {pitch_zeta: 2.0}}
phases:
  - name: latch
    behaviour: latch_bar
    modes: {s: P, y: P, a: P}
    until: {latched: true, timeout_s: 15}
  - name: follow
    behaviour: follow_bar
    modes: {s: D, a: D}
    params: {yield_rad_per_n: 0.0}
