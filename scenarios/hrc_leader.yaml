# Collaborative carry, the robot as leader (paper §V-B, Fig. 6D): the pilot latches onto the
# bar in P/P and leads the collaborator along an arc of radius 1.5 m for more than 60°,
# mostly in P/P; the collaborator follows by admittance (their hand goes with the force it
# feels), except for 4 s, 8 s after the latch, when they resist (dig in: 20× the
# admittance). The pilot sees the robot lean into the bar and feels the push, resets in
# π_s(D) and leads on (§V-B: "if they noticed ... the human collaborator was resisting
# motion"). The bar's centre must stay on the intended arc and the collaborator must not be
# shoved, nor pushed through while resisting.
name: hrc_leader
description: Lead the collaborator along a 1.5 m arc, mostly in P/P, resetting in D when they resist.
task: hrc_leader
duration_s: 28
seed: 7
pilot: pilots/hrc_leader.yaml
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
