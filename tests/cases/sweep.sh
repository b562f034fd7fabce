#!/bin/bash
# `floe sweep` over two time steps of a short run of the default scene: a key the scene does not
# declare stops the sweep with status 2 before any folder is written; the sweep makes one folder
# per value, and sweep.csv one row per folder whose Fx mean and wall time are that folder's
# summary.json values exactly (the table copies them, it does not recompute them); the reference
# row's errors are zero and the other row's Fx mean and std errors are not (a 22 % longer step
# changes the loads); the same sweep given again reruns no member (each finished). A SIGTERM to
# the sweep alone (as a scheduler sends it) reaches its running member, which writes its
# checkpoint: the sweep exits with 143, and given again it continues the member to its end.
#   sweep.sh FLOE SCENE
set -uo pipefail
floe=$1
scene=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The analysis window opens at the first contact (t = 0.03 s on this narrow sheet) plus 2 ms.
settings=(--set "Run/end time=0.04" --set "Run/threads=1" --set "Run/progress interval=1000"
          --set "Ice/width=0.3" --set "Ice/length=0.2"
          --set "Analysis/settling time=0.002" --set "Analysis/bin interval=0.0002")
steps=(4.5e-6 5.5e-6)
sweep=(sweep "$scene" --vary "Run/time step=4.5e-6,5.5e-6" "${settings[@]}" -o "$work/sweep")

"$floe" sweep "$scene" --vary "Ice/no such key=1,2" "${settings[@]}" -o "$work/bad" > "$work/bad.log" 2>&1
status=$?
[ "$status" -eq 2 ] || { echo "an unknown key: exit status $status, not 2"; cat "$work/bad.log"; exit 1; }
[ ! -e "$work/bad" ] || { echo "an unknown key, yet the sweep wrote $work/bad"; exit 1; }
grep -q "no such key" "$work/bad.log" || { echo "the refusal does not name the key:"; cat "$work/bad.log"; exit 1; }

"$floe" "${sweep[@]}" > "$work/log" 2>&1 || { echo "the sweep failed"; cat "$work/log"; exit 1; }
failed=0
folders=$(find "$work/sweep" -mindepth 1 -maxdepth 1 -type d | wc -l)
[ "$folders" -eq 2 ] || { echo "$folders member folders, not 2"; failed=1; }
for file in sweep.csv sweep.json sweep.md sweep.png; do
  [ -s "$work/sweep/$file" ] || { echo "missing or empty: $file"; failed=1; }
done
rows=$(python3 -c 'import csv, json, sys; print(json.dumps(list(csv.DictReader(open(sys.argv[1])))))' \
  "$work/sweep/sweep.csv")
[ "$(jq length <<< "$rows")" -eq 2 ] || { echo "sweep.csv has $(jq length <<< "$rows") rows, not 2"; failed=1; }
for k in 0 1; do
  folder=$(jq -r ".[$k].folder" <<< "$rows")
  [ "$folder" = "$work/sweep/Run_time_step=${steps[$k]}" ] || { echo "row $k: folder $folder"; failed=1; continue; }
  for pair in "Fx_mean_N .forces.Fx.mean.value" "wall_s .wall_seconds"; do
    read -r column key <<< "$pair"
    table=$(jq -r ".[$k].$column" <<< "$rows")
    summary=$(jq "$key" "$folder/summary.json")
    jq -en --argjson a "$table" --argjson b "$summary" '$a == $b' > /dev/null ||
      { echo "row $k: $column $table, summary.json $key $summary"; failed=1; }
  done
done
jq -e '.[0].reference == "true" and ([.[0] | to_entries[] | select(.key | endswith("_error")) | .value | tonumber]
       | length == 7 and all(. == 0))' <<< "$rows" > /dev/null ||
  { echo "the reference row's errors are not all zero: $(jq -c '.[0]' <<< "$rows")"; failed=1; }
jq -e '.[1].reference == "false" and (.[1].Fx_mean_error | tonumber) != 0 and (.[1].Fx_std_error | tonumber) != 0' \
  <<< "$rows" > /dev/null || { echo "the other row's errors are zero: $(jq -c '.[1]' <<< "$rows")"; failed=1; }

walls=$(jq -s -c 'map(.wall_seconds)' "$work"/sweep/*/summary.json)
"$floe" "${sweep[@]}" > "$work/again.log" 2>&1 ||
  { echo "the sweep given again failed"; cat "$work/again.log"; exit 1; }
[ "$(grep -c "finished earlier, not rerun" "$work/again.log")" -eq 2 ] ||
  { echo "the sweep given again reran a member:"; cat "$work/again.log"; failed=1; }
[ "$(jq -s -c 'map(.wall_seconds)' "$work"/sweep/*/summary.json)" = "$walls" ] ||
  { echo "a member's summary.json changed when the sweep was given again"; failed=1; }
interrupted=(sweep "$scene" --vary "Run/time step=5e-6" "${settings[@]}" --set "Run/checkpoint interval=0.005"
             -o "$work/interrupted")
"$floe" "${interrupted[@]}" > "$work/interrupted.log" 2>&1 &
pid=$!
member="$work/interrupted/Run_time_step=5e-6"
for _ in $(seq 600); do
  [ -f "$member/checkpoint.bin" ] && break
  sleep 0.1
done
kill -TERM "$pid"
wait "$pid"
status=$?
if [ "$status" -ne 143 ]; then
  echo "the interrupted sweep exited with $status, not 143"; cat "$work/interrupted.log"; failed=1
elif [ "$(jq -r .status "$member/summary.json")" != interrupted ]; then
  echo "the interrupted member's summary says $(jq -r .status "$member/summary.json")"; failed=1
else
  "$floe" "${interrupted[@]}" > "$work/resumed.log" 2>&1 || { echo "the resumed sweep failed"; cat "$work/resumed.log"; failed=1; }
  grep -q -- "--restart" "$work/resumed.log" || { echo "the resumed sweep did not restart its member"; failed=1; }
  [ "$(jq -r .status "$member/summary.json")" = done ] || { echo "the resumed member did not finish"; failed=1; }
fi
echo "rows: $(jq -c 'map({folder: (.folder | split("/") | last), Fx_mean_N, Fx_mean_error, wall_s})' <<< "$rows")"
exit $failed
