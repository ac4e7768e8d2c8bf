#!/usr/bin/env bash
# Builds skidloc with its tests and runs them all (GoogleTest through ctest), then again under
# sanitizers (scripts/sanitize.sh): every test with ASan + UBSan, the `threads` ones with TSan.
# SKIDLOC_SANITIZERS=0 skips the sanitizer builds (a quick local run).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
bash scripts/build.sh -DSKIDLOC_BUILD_TESTS=ON
ctest --test-dir build --output-on-failure -j"$(nproc)"
echo "test.sh: build and tests $(( $(date +%s) - start )) s"
if [ "${SKIDLOC_SANITIZERS:-1}" != 0 ]; then
  bash scripts/sanitize.sh asan
  bash scripts/sanitize.sh tsan
fi
echo "test.sh: all passed in $(( $(date +%s) - start )) s"
