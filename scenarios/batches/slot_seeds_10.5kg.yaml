# The heaviest box at both destinations × pilot seeds 1–10, with the operator's variability of
# slot_seeds.yaml (motor noise 0.002 rad, postural sway 0.01 rad). The ctest slot_seed_sweep
# runs it: these 20 runs are the sweep's slowest (up to 264 s of 300/360) and were its last
# failures; the whole 60-run sweep (slot_seeds.yaml, ≈ 6.5 min) would take CI past its budget.
name: slot_seeds_10.5kg
scenarios: [../box_slot_d1_10.5kg.yaml, ../box_slot_d2_10.5kg.yaml]
set: {operator: {motor_noise_rad: 0.002, sway_rad: 0.01}}
seeds: 10
