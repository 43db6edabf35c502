# DCM push: in π_s(D) the operator leans forward; the robot accelerates with the lean until
# a wall holds it back, and the operator then feels the force opposing their lean (Eq. 4).
# Standing up again, the pilot returns to π_s(P): Eq. 6 resets x_des to where the robot is.
name: dcm_push
settings:
  reaction_delay_s: 0.15
phases:
  - behaviour: hold
    modes: {s: D, y: P, a: P}
    until: {elapsed_s: 1.5}
  - name: lean_in
    behaviour: lean
    params: {lean_rad: 0.05, ramp_s: 0.5}
    until: {elapsed_s: 6}
  - name: back_to_precision
    behaviour: hold
    modes: {s: P}
