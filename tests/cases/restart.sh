#!/bin/bash
# A run killed (SIGTERM) and restarted from its checkpoint ends as the uninterrupted run: the same
# force, response, crack (and with the inflow, refused-bond) series, byte for byte, every row once, the same load and response
# analyses (statistics, spectra, breaking events, profiles, lock-in) and the same summary counts.
# The scene is small but complete: a bonded sheet breaking on the elastic cone, exchanging every
# 3 DEM steps, so that the checkpoint holds particles, bonds, contacts, the mesh wall, the
# structure's state and the coupling window (MODE elastic; MODE implicit iterates each window
# of 10 steps in two structural steps, so that the checkpoint also comes in the middle of a
# window's last pass, with a substep's loads summed); or on the rigid cone moving with a
# prescribed velocity, which the coupling leaves to the DEM, the sheet fed by the inflow
# boundary (three rows) between the basin's side walls (MODE rigid).
#   restart.sh FLOE SCENE MODE
set -uo pipefail
floe=$1
scene=$2
mode=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
settings=(--set "Run/end time=0.04" --set "Run/checkpoint interval=0.01" --set "Run/threads=1"
          --set "Ice/width=0.3" --set "Ice/length=0.2" --set "Run/progress interval=1000"
          --set "Analysis/settling time=0.002" --set "Analysis/bin interval=0.0002"
          --set "Ice/drift ramp time=0.005")
analysis=(spectrum.csv breaking_events.csv profile_depth.csv profile_polar.csv)
if [ "$mode" == elastic ] || [ "$mode" == implicit ]; then
  settings+=(--set "Structure/mode=elastic" --set "Coupling/steps per exchange=3")
  [ "$mode" == implicit ] && settings+=(--set "Coupling/exchange=implicit" --set "Coupling/steps per exchange=10"
                                        --set "Coupling/structure substeps=2")
  files=(forces.csv response.csv response_spectrum.csv cracks.csv "${analysis[@]}")
else
  # The rigid run is fast: long enough that the kill after its first checkpoint comes mid-run.
  settings+=(--set "Structure/rigid velocity=-0.05, 0, 0" --set "Run/end time=0.2"
             --set "Ice/window length=0.15" --set "Ice/side boundary=walls")
  files=(forces.csv cracks.csv refused_bonds.csv "${analysis[@]}")
fi

"$floe" run "$scene" "${settings[@]}" -o "$work/whole" > /dev/null || { echo "the uninterrupted run failed"; exit 1; }

"$floe" run "$scene" "${settings[@]}" -o "$work/killed" > "$work/killed.log" 2>&1 &
pid=$!
# Kill it after its first periodic checkpoint (t = 0.01 s, the ice on the cone), mid-run.
for _ in $(seq 600); do
  [ -f "$work/killed/checkpoint.bin" ] && break
  sleep 0.1
done
sleep 1
kill -TERM "$pid"
wait "$pid"
status=$?
if [ "$status" -ne 143 ]; then
  echo "the run was not interrupted (exit status $status): the test would prove nothing"; cat "$work/killed.log"; exit 1
fi
grep -q "interrupted at" "$work/killed.log" || { echo "no interruption message"; exit 1; }
"$floe" run --restart "$work/killed" > /dev/null || { echo "the restart failed"; exit 1; }

failed=0
for file in "${files[@]}"; do
  if ! cmp -s "$work/whole/$file" "$work/killed/$file"; then
    echo "$file differs between the uninterrupted and the restarted run"; diff "$work/whole/$file" "$work/killed/$file" | head -5
    failed=1
  fi
done
for key in particles bonds_broken steps particle_steps lost_particles particles_cleared particles_fed bonds_fed bonds_refused cracks; do
  a=$(jq -c ".$key" "$work/whole/summary.json"); b=$(jq -c ".$key" "$work/killed/summary.json")
  [ "$a" == "$b" ] || { echo "summary $key: $a vs $b"; failed=1; }
done
for key in forces analysis; do
  a=$(jq -c ".$key" "$work/whole/summary.json"); b=$(jq -c ".$key" "$work/killed/summary.json")
  [ "$a" == "$b" ] || { echo "summary $key differs: $a vs $b"; failed=1; }
done
jq -e '.forces.Fx.steps > 0' "$work/whole/summary.json" > /dev/null || { echo "the analysis window never opened"; failed=1; }
if [ "$mode" == rigid ]; then
  jq -e '.particles_fed > 0 and .bonds_fed > 0' "$work/killed/summary.json" > /dev/null ||
    { echo "the inflow fed nothing: the restart across it is not tested"; failed=1; }
fi
# The wall time of the restarted run's phases adds up to no more than its whole wall time.
jq -e '(.time_split_s | add) <= .wall_seconds + 0.5' "$work/killed/summary.json" > /dev/null ||
  { echo "the restarted run's phases exceed its wall time: $(jq -c '[.time_split_s, .wall_seconds]' "$work/killed/summary.json")"; failed=1; }
rows=$(($(wc -l < "$work/whole/forces.csv") - 1))
broken="bonds broken: $(jq .bonds_broken "$work/whole/summary.json")"
cracks=$(($(wc -l < "$work/whole/cracks.csv") - 1))
echo "forces.csv: $rows rows identical; cracks.csv: $cracks rows identical; $broken; particles fed: $(jq .particles_fed "$work/whole/summary.json"), bonds refused: $(jq .bonds_refused "$work/whole/summary.json")"
exit $failed
