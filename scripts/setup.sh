#!/usr/bin/env bash
# Installs the missing Debian 12 packages (as root) and builds skateproof into build/.
# Usage: bash scripts/setup.sh [BUILD_DIR [extra cmake args...]]
# SKATEPROOF_TARGETS="a b" builds only those targets (scripts/main.sh: the program alone);
# unset, everything (the tests, benchmarks, fuzz targets of the configuration).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true

packages=(build-essential cmake pkg-config libeigen3-dev libboost-dev libcgal-dev catch2
          libgmp-dev libmpfr-dev libmpfi-dev libflint-dev libflint-arb-dev libtbb-dev
          libtomlplusplus-dev libcli11-dev nlohmann-json3-dev gnuplot-nox
          coq libcoq-interval libcoq-coquelicot
          clang libclang-rt-14-dev clang-format libopenmpi-dev openmpi-bin
          pybind11-dev python3-dev python3-pytest python3-numpy python3-matplotlib)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup: missing Debian packages and not root: run as root (or with sudo)" >&2
    exit 2
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
targets=()
for t in ${SKATEPROOF_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build" -j"$(nproc)" "${targets[@]}"
