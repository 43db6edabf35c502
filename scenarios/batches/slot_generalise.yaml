# Generalisation of the box-slotting pilot (issue 17, item 6). The shipped long-push pilot file
# (pilots/box_slot_push.yaml) runs unedited against slot poses and start headings that none of
# the catalogue's scenarios has, at 5, 7.5 and 10.5 kg, with the human variability on and
# pilot seeds 1–3: 17 set-ups × 3 masses × 3 seeds = 153 runs, about 3 min on 2 cores.
#   dlmsim batch scenarios/batches/slot_generalise.yaml --jobs 2
# Measured 2026-12-18: 152 of 153 seated; the one failure seats its box and falls as the robot
# bounces back off it (153 of 153 before the path's aim point change; README, Figures). The set-ups:
#  - destination 1 (2.7 m ahead, to the left): the slot 0.3 m right and turned 15°; 0.3 m and
#    0.6 m left, turned 35° and 45°; 0.4 m further and 0.4 m nearer; straight ahead and square;
#    the robot starting turned 10° either way and 20° left;
#  - destination 2 (to the right): the slot 0.3 m left and turned −35°; 0.3 m further out on
#    both axes; turned −60°; the robot starting turned 10° left and 20° right;
#  - destination 3 (behind, beyond π_y(P)'s reach): the slot 0.3 m further right; 0.4 m
#    nearer and turned 170°; 0.4 m further.
name: slot_generalise
set: {operator: {motor_noise_rad: 0.002, sway_rad: 0.01}}
runs:
  - {scenario: ../box_slot_d1_10.5kg.yaml, set: {world.slot.pose: [2.7, 0.4, 15]}}
  - {scenario: ../box_slot_d1_10.5kg.yaml, set: {world.slot.pose: [2.7, 1.0, 35]}}
  - {scenario: ../box_slot_d1_10.5kg.yaml, set: {world.slot.pose: [2.7, 1.3, 45]}}
  - {scenario: ../box_slot_d1_10.5kg.yaml, set: {world.slot.pose: [3.1, 0.7, 25]}}
  - {scenario: ../box_slot_d1_10.5kg.yaml, set: {world.slot.pose: [2.3, 0.7, 25]}}
  - {scenario: ../box_slot_d1_10.5kg.yaml, set: {world.slot.pose: [2.6, 0.0, 0]}}
  - {scenario: ../box_slot_d1_10.5kg.yaml, set: {world.robot.pose: [0, 0, 10]}}
  - {scenario: ../box_slot_d1_10.5kg.yaml, set: {world.robot.pose: [0, 0, -10]}}
  - {scenario: ../box_slot_d1_10.5kg.yaml, set: {world.robot.pose: [0, 0, 20]}}
  - {scenario: ../box_slot_d2_10.5kg.yaml, set: {world.slot.pose: [2.9, -0.8, -35]}}
  - {scenario: ../box_slot_d2_10.5kg.yaml, set: {world.slot.pose: [3.2, -1.4, -45]}}
  - {scenario: ../box_slot_d2_10.5kg.yaml, set: {world.slot.pose: [2.9, -1.1, -60]}}
  - {scenario: ../box_slot_d2_10.5kg.yaml, set: {world.robot.pose: [0, 0, 10]}}
  - {scenario: ../box_slot_d2_10.5kg.yaml, set: {world.robot.pose: [0, 0, -20]}}
  - {scenario: ../box_slot_d3_10.5kg.yaml, set: {world.slot.pose: [-2.4, -1.4, 180]}}
  - {scenario: ../box_slot_d3_10.5kg.yaml, set: {world.slot.pose: [-2.0, -1.1, 170]}}
  - {scenario: ../box_slot_d3_10.5kg.yaml, set: {world.slot.pose: [-2.8, -1.1, 180]}}
grid:
  world.box.mass_kg: [5.0, 7.5, 10.5]
seeds: 3
group_by: [scenario, world.slot.pose, world.robot.pose]
