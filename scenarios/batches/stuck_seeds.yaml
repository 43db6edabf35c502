# The stuck box (Fig. 7) × pilot seeds 1–10, with the pilot's human variability on (motor
# noise 0.002 rad low-passed, postural sway 0.01 rad; docs/pilot_variability.md): the three
# masses with moment feedback on request, and the no-feedback ablation at 10.5 kg. Issue 18's
# seed study (docs/stuck_box_notes.md, README Figures): seated, no falls, and how soon after
# the felt moment (freed_after_felt_s) and after the first stall (freed_after_stall_s) the box
# is freed, with feedback and blind. 40 runs, about 3 min on 2 cores.
name: stuck_seeds
scenarios: [../box_slot_stuck.yaml, ../box_slot_stuck_7.5kg.yaml, ../box_slot_stuck_5kg.yaml,
            ../box_slot_stuck_no_moment.yaml]
set: {operator: {motor_noise_rad: 0.002, sway_rad: 0.01}}
seeds: 10
