#!/bin/bash
# The table of README.md: the flexible cone's first six natural frequencies (in water and in air)
# for each mesh, from `floe check` (run from the repository's root, after the build).
for spec in "2 16 0.1" "2 16 0.05" "2 16 0.025" "2 32 0.1" "2 32 0.05" "2 32 0.025" \
            "2 64 0.1" "2 64 0.05" "2 64 0.025" "3 16 0.1" "3 16 0.05" "3 16 0.025" "3 32 0.05"; do
  set -- $spec
  echo "Q$1 $2 $3 | $(build/cases/floe check cases/flexible_cone.prm --set "Structure/fe degree=$1" \
    --set "Structure/cells around=$2" --set "Structure/cell length=$3" \
    --set "Ice/width=0.2" --set "Ice/length=0.2" 2>&1 | grep -E 'natural|degrees' | tr '\n' ' ')"
done
