#!/bin/bash
# Validation (label long): rigid mode is the limit of the flexible one. The default scene run
# with its rigid cone and with a modal cone a thousand times stiffer and ten times denser than
# steel (f1 ten times the steel cone's, its displacements a thousandth) gives the same load
# statistics within their uncertainty: the mean and std of Fx and the mean of Fz agree within
# three times the combined batch-means error of the two runs (at twice, three statistics of two
# chaotic runs would fail about one change in eight by chance alone).
#   stiff_structure_is_rigid.sh FLOE SCENE
set -uo pipefail
floe=$1
scene=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
common=(--set "Run/progress interval=1000" --set "Run/threads=1" --set "Run/frame interval=1")
"$floe" run "$scene" "${common[@]}" -o "$work/rigid" > "$work/rigid.log" || { cat "$work/rigid.log"; exit 1; }
"$floe" run "$scene" "${common[@]}" --set "Structure/mode=modal" --set "Structure/youngs modulus=2e14" \
  --set "Structure/density=78500" -o "$work/stiff" > "$work/stiff.log" || { cat "$work/stiff.log"; exit 1; }
failed=0
for statistic in Fx.mean Fx.std Fz.mean; do
  read -r a ea < <(jq -r ".forces.$statistic | \"\(.value) \(.uncertainty)\"" "$work/rigid/summary.json")
  read -r b eb < <(jq -r ".forces.$statistic | \"\(.value) \(.uncertainty)\"" "$work/stiff/summary.json")
  verdict=$(awk -v a="$a" -v ea="$ea" -v b="$b" -v eb="$eb" \
    'BEGIN { d = a - b; s = sqrt(ea * ea + eb * eb); printf "%s %.2f", (d * d <= 9 * s * s && s > 0) ? "ok" : "FAIL", (s > 0 ? d / s : 0) }')
  echo "$statistic: rigid $a +- $ea, stiff modal $b +- $eb: $verdict sigma"
  [[ $verdict == ok* ]] || failed=1
done
f1=$(jq '.structure.natural_frequencies_hz[0]' "$work/stiff/summary.json")
echo "the stiff cone's f1: $f1 Hz"
exit $failed
