#!/bin/bash
# matrix.sh TAG "extra line_up params" "extra push_stroke params": dest 1/2 x 10.5/7.5/5 kg + two moved slots
. /tmp/slotwip/params.sh; tag=$1; xa=$2; xp=$3
for cfg in "2.7, 0.7, 25|10.5" "2.7, 0.7, 25|7.5" "2.7, 0.7, 25|5" "2.9, -1.1, -45|10.5" "2.9, -1.1, -45|7.5" "2.9, -1.1, -45|5" "3.0, 0.7, 25|10.5" "2.7, 1.0, 25|10.5"; do
  slot=${cfg%|*}; m=${cfg#*|}; n=${tag}_$(echo "$slot $m" | tr -d ' ,.-' )
  SLOT="$slot" MASS=$m D=${D:-450} W=6 bash /tmp/slotwip/mk.sh $n "$AP$xa" "$PP$xp" >/dev/null
  echo "slot=($slot) m=$m $(python3 /tmp/slotwip/seat.py o_$n "$(echo $slot | tr -d ' ')") $(grep -o '"verdict": "[a-z]*"' o_$n/summary.json)"
done
