#!/usr/bin/env bash
# Configures and builds skidloc in build/ (Release). Installs missing Debian packages first.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@"
# SKIDLOC_TARGETS="a b" builds only those targets (the demo needs no test programs).
targets=()
for t in ${SKIDLOC_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build build -j"$(nproc)" "${targets[@]}"
