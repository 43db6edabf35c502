# The nine box-slotting scenarios × pilot seeds 1–10, with the pilot's human variability on:
# motor noise 0.002 rad (low-passed) and postural sway 0.01 rad on the lean target. The
# slotting pilot has none of its own, so without this every seed would be the same run.
# Measures the pilot's success rate over that variability (README, Figures).
name: slot_seeds
scenarios: [../box_slot_d1_5kg.yaml, ../box_slot_d1_7.5kg.yaml, ../box_slot_d1_10.5kg.yaml,
            ../box_slot_d2_5kg.yaml, ../box_slot_d2_7.5kg.yaml, ../box_slot_d2_10.5kg.yaml,
            ../box_slot_d3_5kg.yaml, ../box_slot_d3_7.5kg.yaml, ../box_slot_d3_10.5kg.yaml]
set: {operator: {motor_noise_rad: 0.002, sway_rad: 0.01}}
seeds: 10
