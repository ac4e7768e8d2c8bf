#!/usr/bin/env bash
# Measures peak memory and throughput of `skidloc replay` on synthetic rawlogs of growing size,
# to show that replay streams in constant memory. Needs a build with tests (scripts/test.sh).
# Usage: scripts/bench_replay_memory.sh [N1 N2 ...]   (numbers of odometry readings)
set -euo pipefail
cd "$(dirname "$0")/.."
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(100000 1000000 3000000)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '%-10s %-12s %-14s %-12s %-14s\n' objects file_MB peak_RSS_MB wall_s objects_per_s
for n in "${sizes[@]}"; do
  build/tests/make_odometry_rawlog "$tmp/r.rawlog" "$n"
  mb=$(du -m "$tmp/r.rawlog" | cut -f1)
  /usr/bin/time -f '%M %e' -o "$tmp/time" build/bin/skidloc replay --quiet --estimator skidloc::WheelOdometry --rawlog "$tmp/r.rawlog" --out "$tmp/out"
  read -r rss_kb wall < "$tmp/time"
  printf '%-10s %-12s %-14s %-12s %-14s\n' "$n" "$mb" "$((rss_kb / 1024))" "$wall" \
    "$(awk -v n="$n" -v w="$wall" 'BEGIN { printf "%.0f", n / w }')"
done
