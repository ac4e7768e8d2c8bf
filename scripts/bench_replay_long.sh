#!/usr/bin/env bash
# Replay speed on a long log, whole process (issue 17): `skidloc replay --no-map` and
# `skidloc replay` (with the map) against MRPT's plain reading loop as a process
# (build/tests/read_rawlog: CFileGZInputStream and CArchive::ReadObject, nothing else; MRPT's
# `rawlog-edit --info` is about 3x slower than that) on one 20-minute simulated log (random_mixed with
# duration 1200 s, seed 1; made once into build/bench/, not in git). Runs alternate, N of each
# (default 5); prints medians and ranges of wall and CPU (user + system) time and the ratios.
# Needs a build with tests (scripts/test.sh). Usage: scripts/bench_replay_long.sh [N]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-5}
dir=build/bench
log=$dir/long_random_mixed.rawlog
mkdir -p "$dir"
if [ ! -s "$log" ]; then
  sed 's/^duration: .*/duration: 1200.0            # [s] (bench_replay_long.sh)/' \
    config/scenarios/random_mixed.yaml > "$dir/long_random_mixed.yaml"
  build/bin/skidloc sim --scenario "$dir/long_random_mixed.yaml" --seed 1 --out "$log" --quiet
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run() {  # label command...
  local label=$1; shift
  /usr/bin/time -f '%e %U %S' -o "$tmp/t" "$@" > /dev/null 2>&1
  awk -v l="$label" '{ print l, $1, $2 + $3 }' "$tmp/t" >> "$tmp/all"
}
for _ in $(seq "$n"); do
  run read build/tests/read_rawlog "$log"
  rm -rf "$tmp/out"; run nomap build/bin/skidloc replay --quiet --no-map --rawlog "$log" --out "$tmp/out"
  rm -rf "$tmp/out"; run map build/bin/skidloc replay --quiet --rawlog "$log" --out "$tmp/out"
done
objects=$(build/tests/read_rawlog "$log")
echo "log: $log, $(du -m "$log" | cut -f1) MB, ${objects:-?} objects; $n runs each, alternating"
stat() {  # label column -> "median lo hi"
  awk -v l="$1" -v c="$2" '$1 == l { print $c }' "$tmp/all" | sort -g |
    awk '{ v[NR] = $1 } END { m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
      print m, v[1], v[NR] }'
}
read -r rw _ _ <<< "$(stat read 2)"
read -r rc _ _ <<< "$(stat read 3)"
echo "| run | wall [s] median (range) | CPU [s] median (range) | wall / reading | CPU / reading |"
echo "|---|---:|---:|---:|---:|"
for r in read nomap map; do
  case $r in
    read) name="read_rawlog (MRPT's plain reading loop)" ;;
    nomap) name="skidloc replay --no-map" ;;
    map) name="skidloc replay (with the map)" ;;
  esac
  read -r mw wl wh <<< "$(stat $r 2)"
  read -r mc cl ch <<< "$(stat $r 3)"
  awk -v n="$name" -v mw="$mw" -v wl="$wl" -v wh="$wh" -v mc="$mc" -v cl="$cl" -v ch="$ch" \
    -v rw="$rw" -v rc="$rc" 'BEGIN { printf "| %s | %.2f (%.2f-%.2f) | %.2f (%.2f-%.2f) | %.2fx | %.2fx |\n",
      n, mw, wl, wh, mc, cl, ch, mw / rw, mc / rc }'
done
