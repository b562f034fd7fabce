#!/bin/bash
# A run done writes its final state: the last row of forces.csv and cracks.pvd's and
# particles.pvd's last frames are at the end time (within half a step), with an end time that is
# no multiple of the intervals, and one that is (where the last sample falls on the final step
# and is written once).
#   final_state.sh FLOE SCENE
set -uo pipefail
floe=$1
scene=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
for end in 0.0123 0.012; do
  "$floe" run "$scene" --set "Ice/width=0.3" --set "Ice/length=0.2" --set "Run/end time=$end" \
    --set "Run/force interval=0.0005" --set "Run/frame interval=0.004" --set "Run/threads=1" \
    --set "Run/progress interval=1000" -o "$work/$end" > "$work/log" || { cat "$work/log"; exit 1; }
  half=$(jq '.dt / 2' "$work/$end/summary.json")
  last_row=$(tail -n 1 "$work/$end/forces.csv" | cut -d, -f1)
  rows=$(($(wc -l < "$work/$end/forces.csv") - 1))
  distinct=$(tail -n +2 "$work/$end/forces.csv" | cut -d, -f1 | sort -u | wc -l)
  for pvd in particles cracks; do
    last_frame=$(grep -o 'timestep="[^"]*"' "$work/$end/$pvd.pvd" | tail -n 1 | cut -d'"' -f2)
    ok=$(awk -v t="$last_frame" -v e="$end" -v h="$half" 'BEGIN { print (t - e <= h && e - t <= h) ? 1 : 0 }')
    echo "end $end s: $pvd.pvd's last frame at $last_frame s"
    [ "$ok" = 1 ] || { echo "  not at the end time"; failed=1; }
  done
  ok=$(awk -v t="$last_row" -v e="$end" -v h="$half" 'BEGIN { print (t - e <= h && e - t <= h) ? 1 : 0 }')
  echo "end $end s: forces.csv's last row at $last_row s, $rows rows, $distinct distinct times"
  [ "$ok" = 1 ] || { echo "  not at the end time"; failed=1; }
  [ "$rows" = "$distinct" ] || { echo "  a row written twice"; failed=1; }
done
exit $failed
