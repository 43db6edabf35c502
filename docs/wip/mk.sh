#!/bin/bash
# mk.sh NAME "approach params" "push params" [--set ...]
n=$1; ap=$2; pp=$3; shift 3; W=${W:-3}
cat > ps_$n.yaml <<EOP
name: slot
settings: {reaction_delay_s: 0.15, balance: {pitch_omega_n: $W}}
phases:
  - name: approach
    behaviour: line_up
    modes: {s: P, y: P, a: P}
    params: {$ap}
    until: {box_gap_below_m: 0.03, timeout_s: 25}
  - name: push
    behaviour: push_stroke
    modes: {s: D}
    params: {$pp}
    branches:
      - {when: {box_seated_m: ${SEAT:-0.012}, box_seated_yaw_rad: ${SEATYAW:-0.05}, box_still_s: 0.5}, next: done}
    until: {behaviour_done: true}
  - name: release
    behaviour: back_off
    modes: {s: D}
    params: {ease_s: 0.6, retract_s: 0.5, retract: 0.9, speed_m_s: 0.0, $(echo "$ap" | grep -o 'hand_spread_m: [-0-9.]*, hand_down_m: [0-9.]*')}
    until: {elapsed_s: 1.1}
  - name: back_off
    behaviour: back_off
    modes: {s: P}
    params: {$(echo "$ap" | grep -o 'hand_spread_m: [-0-9.]*, hand_down_m: [0-9.]*')}
    until: {box_gap_above_m: ${BG:-0.3}}
    next: approach
  - name: done
    behaviour: back_off
    modes: {s: P}
    until: {box_gap_above_m: 0.3}
  - name: rest
    behaviour: hold
EOP
SLOT=${SLOT:-2.7, 0.7, 25}; MASS=${MASS:-10.5}; BOX=${BOX:-0.7, 0.0, 0.0}
sed "s|/tmp/slotwip/p1.yaml|/tmp/slotwip/ps_$n.yaml|; s/duration_s: 60/duration_s: ${D:-300}/; s/mass_kg: 10.5/mass_kg: $MASS/; s/pose: \[0.7, 0.0, 0.0\]/pose: [$BOX]/; s/pose: \[2.7, 0.7, 25.0\]/pose: [$SLOT]/" s1.yaml > ss_$n.yaml
/tmp/wt-wip/build/dlmsim run ss_$n.yaml --out o_$n "$@" > /dev/null; echo "$n rc=$?"
