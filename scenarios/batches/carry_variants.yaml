# The carry scenarios against varied collaborators, pilot seeds 1–10, with the pilot's human
# variability on (motor noise 0.002 rad, postural sway 0.01 rad, as slot_seeds.yaml): the
# same pilot files throughout. 9 variants × 10 seeds = 90 runs, about a minute on 2 cores:
#   dlmsim batch scenarios/batches/carry_variants.yaml --jobs 2
# Follower (hrc_follower): as shipped; walking at 0.5× and 1.5× the speed (move_s 10 and
# 3.33 s for the 0.8 m); turning the bar ±45° instead of ±30°, starting either way; pausing
# 3 s instead of 1 s between moves. Leader (hrc_leader, whose collaborator resists for 4 s):
# as shipped; a collaborator twice as hard to move (admittance 50 N·s/m) and half as hard
# (12.5 N·s/m). The longer timetables get the time they need (duration_s).
name: carry_variants
set: {operator: {motor_noise_rad: 0.002, sway_rad: 0.01}}
runs:
  - {scenario: ../hrc_follower.yaml}
  - {scenario: ../hrc_follower.yaml, set: {world.collaborator.move_s: 10, duration_s: 48}}
  - {scenario: ../hrc_follower.yaml, set: {world.collaborator.move_s: 3.333}}
  - {scenario: ../hrc_follower.yaml, set: {world.collaborator.rotate_deg: 45}}
  - {scenario: ../hrc_follower.yaml, set: {world.collaborator.rotate_deg: -45}}
  - {scenario: ../hrc_follower.yaml, set: {world.collaborator.pause_s: 3, duration_s: 46}}
  - {scenario: ../hrc_leader.yaml}
  - {scenario: ../hrc_leader.yaml, set: {world.collaborator.admittance_n_s_m: 50}}
  - {scenario: ../hrc_leader.yaml, set: {world.collaborator.admittance_n_s_m: 12.5}}
seeds: 10
group_by: [scenario, world.collaborator.move_s, world.collaborator.rotate_deg, world.collaborator.pause_s, world.collaborator.admittance_n_s_m]
timeout_s: 300
