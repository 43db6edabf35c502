# Box push with both hands (telemanipulation, paper §III-C, §IV): the robot pushes the
# 10.5 kg box a metre in π_s(D) and turns it toward a slot ahead and to the left. Graded on
# the push and on feedback_fidelity: the estimated contact moment (Eq. 25, from the arm
# motor torques) against the true one from MuJoCo's contact forces.
name: box_push
description: Push the heavy box a metre with both hands and turn it; the wrench estimate must follow the truth.
task: box_push
duration_s: 30
seed: 3
pilot: pilots/box_push.yaml
world:
  box:
    mass_kg: 10.5
    pose: [0.7, 0.0, 0.0]
  slot:
    pose: [3.5, 1.2, 25.0]
grading:
  box_travel_m: 0.8
  box_turn_deg: 10
