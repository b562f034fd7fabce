#!/bin/bash
# `floe report` of a flexible run and its rigid twin (the same scene rigid, at the same drift
# speed): the flexible run's report has its response figures and its lock-in indicator, the
# response share that report.md prints is summary.json's to the printed digits (%.3g), and the
# report across the two pairs them: lock_in.png and load_spectra.png exist and across_runs.json
# names the rigid run as the flexible one's twin.
#   flexible_report.sh FLOE SCENE
set -uo pipefail
floe=$1
scene=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
small=(--set "Ice/width=0.3" --set "Ice/length=0.2" --set "Run/end time=0.1" --set "Analysis/settling time=0.01"
       --set "Run/threads=1" --set "Run/progress interval=1000" --set "Run/frame interval=1")
"$floe" run "$scene" "${small[@]}" --set "Structure/mode=modal" -o "$work/modal" > "$work/log" || { cat "$work/log"; exit 1; }
"$floe" run "$scene" "${small[@]}" -o "$work/rigid" > "$work/log" || { cat "$work/log"; exit 1; }
"$floe" report "$work/modal" "$work/rigid" -o "$work/across" > "$work/log" || { cat "$work/log"; exit 1; }
failed=0
for file in modal/response.png modal/response_spectrum.png across/lock_in.png across/load_spectra.png; do
  [ -s "$work/$file" ] || { echo "missing or empty: $file"; failed=1; }
done
[ -e "$work/rigid/response.png" ] && { echo "the rigid run has a response figure"; failed=1; }
printed=$(awk -F'|' '$2 ~ /share of the response.s variance at f1/ { gsub(/ /, "", $3); print $3 }' "$work/modal/report.md")
expected=$(printf '%.3g' "$(jq '.analysis.response.lock_in.response_share_at_natural_frequency' "$work/modal/summary.json")")
echo "response share at f1: report.md $printed, summary.json $expected"
[ -n "$printed" ] && [ "$printed" = "$expected" ] || failed=1
twin=$(jq -r '.lock_in[0].rigid_twin' "$work/across/across_runs.json")
echo "rigid twin: $twin"
[ "$twin" = "$work/rigid" ] || failed=1
exit $failed
