# The nine box-slotting scenarios × pilot seeds 1–20, with the pilot's human variability on
# (motor noise 0.002 rad low-passed, postural sway 0.01 rad; docs/pilot_variability.md) and
# each scenario's shipped pilot. Issue 17's measure of success over variability: at least
# 95 % of the 180 runs and 18 of 20 per scenario seated, no falls (README, Figures). About
# 4 min on 2 cores; slot_seeds.yaml is its first ten seeds.
name: slot_seeds_20
scenarios: [../box_slot_d1_5kg.yaml, ../box_slot_d1_7.5kg.yaml, ../box_slot_d1_10.5kg.yaml,
            ../box_slot_d2_5kg.yaml, ../box_slot_d2_7.5kg.yaml, ../box_slot_d2_10.5kg.yaml,
            ../box_slot_d3_5kg.yaml, ../box_slot_d3_7.5kg.yaml, ../box_slot_d3_10.5kg.yaml]
set: {operator: {motor_noise_rad: 0.002, sway_rad: 0.01}}
seeds: 20
