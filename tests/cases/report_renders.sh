#!/bin/bash
# `floe report` renders a finished run: report.md and its figures (spectrum.png where the run has
# a spectrum) exist and are not empty, the Fx mean that report.md prints is summary.json's to
# the printed digits (%.4g, the report's format), and so is the sum of the depth bands' Fx means
# (%.3g): the force profile distributes the whole load; a run that ended before its analysis
# window must say that it has no statistics.
#   report_renders.sh FLOE RUN_FOLDER_OR_SCENE [--set section/key=value ...]
# A scene file is run first (into a temporary folder, with the overrides); a run folder is
# copied, so that the test leaves it as it was.
set -uo pipefail
floe=$1
source=$2
shift 2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run="$work/run"
if [ -f "$source" ]; then
  "$floe" run "$source" --set "Run/progress interval=1000" "$@" -o "$run" > "$work/log" || { cat "$work/log"; exit 1; }
else
  cp -r "$source" "$run" || exit 1
fi
"$floe" report "$run" > "$work/report.log" || { cat "$work/report.log"; exit 1; }
for file in report.md forces.png cracks.png; do
  [ -s "$run/$file" ] || { echo "missing or empty: $file"; exit 1; }
done
if [ "$(jq '.forces' "$run/summary.json")" = null ]; then
  grep -q '^No statistics' "$run/report.md" || { echo "report.md does not say it has no statistics"; exit 1; }
  echo "no statistics (the run ended before its window); report.md says so"
  exit 0
fi
figures="profiles.png"
[ "$(jq '.analysis.spectra.Fx != null' "$run/summary.json")" = true ] && figures="$figures spectrum.png"
for file in $figures; do
  [ -s "$run/$file" ] || { echo "missing or empty: $file"; exit 1; }
done
printed=$(awk -F'|' '$2 ~ /^ *Fx *$/ && $3 ~ /this run/ { split($6, e, " ± "); gsub(/ /, "", e[1]); print e[1] }' \
  "$run/report.md")
mean=$(jq '.forces.Fx.mean.value' "$run/summary.json")
expected=$(printf '%.4g' "$mean")
echo "Fx mean: report.md $printed, summary.json $expected"
[ -n "$printed" ] && [ "$printed" = "$expected" ] || exit 1
# The depth bands split the load the cone takes: their Fx means sum to the run's (printed %.3g).
banded=$(awk -F'|' '$2 ~ /\*\*all\*\*/ { gsub(/ /, "", $3); print $3 }' "$run/report.md")
expected=$(printf '%.3g' "$mean")
echo "Fx mean over the depth bands: report.md $banded, summary.json $expected"
[ -n "$banded" ] && [ "$banded" = "$expected" ]
