#!/usr/bin/env bash
# Mapping speed: OctoMap's insertPointCloud against skidloc's ScanInserter (Google Benchmark,
# same 20 simulated 16-beam scans, 0.1 m), and OctoMap's own graph2tree tool on the same scans
# written as a scan graph. Builds the benchmarks if needed. Usage: scripts/bench_mapping.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DSKIDLOC_BUILD_BENCHMARKS=ON > /dev/null
cmake --build build -j2 --target skidloc_mapping_benchmarks > /dev/null
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

build/tests/skidloc_mapping_benchmarks --benchmark_counters_tabular=true

build/tests/skidloc_mapping_benchmarks --write-graph "$tmp/scans.graph" 2>/dev/null | tail -1
/usr/bin/time -f '%e %M' -o "$tmp/time" graph2tree -i "$tmp/scans.graph" -o "$tmp/g2t.bt" \
  -res 0.1 -m 30 > "$tmp/g2t.log" 2>&1
read -r wall rss_kb < "$tmp/time"
points=$(build/tests/skidloc_mapping_benchmarks --write-graph "$tmp/x.graph" 2>/dev/null | tail -1 | awk '{print $3}')
echo "graph2tree (OctoMap's tool, reading the scan graph and writing the map too):" \
  "wall ${wall} s, $(awk -v p="$points" -v w="$wall" 'BEGIN { printf "%.0f", p / w }') points/s," \
  "peak RSS $((rss_kb / 1024)) MB"
grep -iE "time|took|sec" "$tmp/g2t.log" | head -5 || true
