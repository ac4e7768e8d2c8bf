#!/usr/bin/env bash
# Builds skidloc with its tests and runs them all (GoogleTest through ctest).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh -DSKIDLOC_BUILD_TESTS=ON
ctest --test-dir build --output-on-failure -j"$(nproc)"
