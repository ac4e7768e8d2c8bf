#!/usr/bin/env bash
# Builds skidloc and its tests with sanitizers and runs every test (the DDS tests included,
# in their loopback-only network namespace, as in the normal build):
#   bash scripts/sanitize.sh asan   AddressSanitizer + UndefinedBehaviorSanitizer, build-asan/
#   bash scripts/sanitize.sh tsan   ThreadSanitizer, build-tsan/: the tests labelled `threads`
#                                   (tests/CMakeLists.txt: channels, read-ahead, writers, mapping,
#                                   DDS, whole replays), 5-15x slower under TSan than the others
# Any report fails the test that caused it. Third-party libraries (MRPT, Fast DDS, OctoMap)
# are not instrumented: tests/sanitizers/*.supp names what is theirs and why.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:?usage: sanitize.sh asan|tsan}
targets=() ctest_args=()
case "$mode" in
  asan) flags="address,undefined" ;;
  tsan) flags="thread"
        for t in skidloc io_test replay_test mapping_test mapping_integration_test dds_test \
                 dds_integration_test golden_outputs_test; do targets+=(--target "$t"); done
        # Tests that time processes against each other (a publisher's restart against
        # live's --idle-exit) stretch their times by this much: 5-15x slower under TSan.
        export SKIDLOC_TEST_TIME_SCALE=3
        ctest_args=(-L threads) ;;
  *) echo "sanitize.sh: unknown mode '$mode' (asan or tsan)" >&2; exit 2 ;;
esac
dir=build-$mode
supp=$PWD/tests/sanitizers
start=$(date +%s)
# -O1: what the sanitizers' authors recommend, and a shorter build than -O2 (CI's budget).
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
  -DSKIDLOC_BUILD_TESTS=ON -DSKIDLOC_SANITIZE="$flags" >/dev/null
nice cmake --build "$dir" -j"$(nproc)" "${targets[@]}"
built=$(date +%s)
# The allocation guard replaces operator new on top of malloc: not a mismatch. Fast DDS 2.9
# deletes its readers with a sized delete of another size (~RTPSReader, new-delete-type-
# mismatch inside libfastrtps); ASan cannot suppress that per library, so that check is off.
export ASAN_OPTIONS="alloc_dealloc_mismatch=0:new_delete_type_mismatch=0:detect_leaks=1:abort_on_error=0:exitcode=23"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp"
export TSAN_OPTIONS="suppressions=$supp/tsan.supp:halt_on_error=1:exitcode=66:second_deadlock_stack=1:report_signal_unsafe=0:print_suppressions=0"
rc=0
ctest --test-dir "$dir" --output-on-failure -j"$(nproc)" --timeout 900 "${ctest_args[@]}" || rc=$?
end=$(date +%s)
echo "sanitize.sh $mode: build $((built - start)) s, tests $((end - built)) s, exit $rc"
exit $rc
