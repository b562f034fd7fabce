#!/usr/bin/env bash
# Installs what the build needs from Debian 12's packages, then configures the build folder.
# Safe to run again: packages already present are skipped by apt-get.
set -euo pipefail
cd "$(dirname "$0")/.."

# libopenblas0-serial: an optimised single-threaded BLAS, which Debian's alternatives then give
# CHOLMOD in place of the reference BLAS: the elastic structure's step (its supernodal solves) is
# about 30 % faster with it (bench/structure_bench.cc).
packages=(cmake g++ make ccache libeigen3-dev libgtest-dev libvtk9-dev libdeal.ii-dev libsuitesparse-dev
          libopenblas0-serial nlohmann-json3-dev jq pkg-config libfftw3-dev python3-matplotlib python3-numpy python3-scipy python3-vtk9)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
