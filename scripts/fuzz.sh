#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (build-fuzz/, sanitizers on) and runs each one.
#   bash scripts/fuzz.sh            bounded run: 10,000 executions per target, fixed seed (CI)
#   bash scripts/fuzz.sh long 3600  each target for 3600 s, growing build-fuzz/corpus/
# A finding (crash, sanitizer report, leak, > 1 GB RSS, > 20 s for one input) stops the run
# with the reproducer written as build-fuzz/fuzz/crash-* (replay: build-fuzz/fuzz/TARGET FILE).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-ci}
seconds=${2:-600}
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (apt-get install clang)" >&2; exit 1; }
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSKIDLOC_BUILD_TESTS=OFF -DSKIDLOC_BUILD_FUZZERS=ON >/dev/null
nice cmake --build build-fuzz -j"$(nproc)" --target fuzz_config fuzz_text fuzz_rawlog
# The allocation guard replaces operator new (malloc underneath): not a mismatch.
export ASAN_OPTIONS=alloc_dealloc_mismatch=0:detect_leaks=1
export UBSAN_OPTIONS=print_stacktrace=1
export LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan.supp
for t in config text rawlog; do
  corpus=build-fuzz/corpus/$t
  mkdir -p "$corpus"
  common=(-rss_limit_mb=1024 -timeout=20 -max_len=65536 -artifact_prefix=build-fuzz/fuzz/)
  if [ "$mode" = long ]; then
    build-fuzz/fuzz/fuzz_$t "${common[@]}" -max_total_time="$seconds" "$corpus" tests/fuzz/corpus/$t
  else
    build-fuzz/fuzz/fuzz_$t "${common[@]}" -seed=18 -runs=10000 "$corpus" tests/fuzz/corpus/$t
  fi
done
