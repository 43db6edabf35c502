# The heaviest box at the three destinations × pilot seeds 1–10, with the operator's
# variability of slot_seeds.yaml (motor noise 0.002 rad, postural sway 0.01 rad). The ctest
# slot_seed_sweep runs it: the 10.5 kg runs are the sweep's slowest and were its last
# failures; the whole 90-run sweep (slot_seeds.yaml, ≈ 2 min on 2 cores) and its 20-seed
# twin are measured (README, Figures), not run in CI. Every destination has the long-push
# pilot (pilots/box_slot_push.yaml).
name: slot_seeds_10.5kg
scenarios: [../box_slot_d1_10.5kg.yaml, ../box_slot_d2_10.5kg.yaml, ../box_slot_d3_10.5kg.yaml]
set: {operator: {motor_noise_rad: 0.002, sway_rad: 0.01}}
seeds: 10
