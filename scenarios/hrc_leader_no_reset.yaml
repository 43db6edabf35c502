# The leader against the resisting collaborator of hrc_leader, with a pilot that never resets
# in π_s(D) (pilots/hrc_leader_no_reset.yaml): it pushes through in P, its desired position
# running ahead of the held-back robot, and the collaborator takes the push. An ablation of
# the resets: it passes when exactly resets_in_d and resisted_force_peak fail, and — measured —
# bar_turned_by_hands: pushed through, the bar's turn no longer follows the hands (r = 0.66
# against 0.78 with the resets).
name: hrc_leader_no_reset
description: hrc_leader without the resets in D (ablation); the resisting collaborator is pushed through.
task: hrc_leader
duration_s: 28
seed: 7
pilot: pilots/hrc_leader_no_reset.yaml
world:
  scene: carry
  robot:
    pose: [-0.45, 0.0, 0.0]
  bar:
    pose: [0.85, 0.0, 0.0]
    height_m: 0.3
    mass_kg: 0.8
    capture_m: 0.04
  collaborator:
    mode: follow
    admittance_n_s_m: 25
    rot_admittance_nm_s_rad: 3
    resist_at_s: 8
    resist_s: 4
    resist_admittance_n_s_m: 500
feedback:
  moment_gain: 0.0
grading:
  latch_by_s: 10
  interaction_peak_n: 15
  interaction_rms_n: 6
  lead_p_share: 0.8
  resets_min: 1
  resisted_peak_n: 30
  arc_radius_m: 1.5
  arc_deg: 60
  path_rms_m: 0.15
# A compliant heading (PD_yaw 6 rad/s): the bar turns the robot with it. The default 25 rad/s
# is for pushing, where the box must not drag the heading round.
controller:
  yaw_omega_n: 6
expect:
  verdict: fail
  failing: [resets_in_d, resisted_force_peak, bar_turned_by_hands]
