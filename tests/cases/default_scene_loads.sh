#!/bin/bash
# Validation (label long): the default scene run to its end breaks the ice on the cone with the
# loads of cases.md section 2's order-of-magnitude check. The ISO-type (Croasdale) breaking load
# of the study's case is about 45-60 N; the peak Fx must lie within a factor 1.5 of that band
# (30-90 N), the cone must be pushed up (mean Fz > 0, the downward-breaking cone's sign), bonds
# must break, and no particle may be lost.
#   default_scene_loads.sh FLOE SCENE
set -uo pipefail
floe=$1
scene=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$floe" run "$scene" --set "Run/progress interval=1000" -o "$work/run" > "$work/log" || { cat "$work/log"; exit 1; }
summary="$work/run/summary.json"
fx_max=$(jq ".forces.Fx.max.value" "$summary")
fz_mean=$(jq ".forces.Fz.mean.value" "$summary")
broken=$(jq '.bonds_broken' "$summary")
lost=$(jq '.lost_particles' "$summary")
echo "peak Fx $fx_max N (Croasdale: 45-60 N), mean Fz $fz_mean N, bonds broken $broken, lost $lost"
awk -v fx="$fx_max" -v fz="$fz_mean" -v b="$broken" -v l="$lost" \
  'BEGIN { exit !(fx > 30 && fx < 90 && fz > 0 && b > 0 && l == 0) }'
