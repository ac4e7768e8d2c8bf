#!/usr/bin/env bash
# DDS latency and loss: `skidloc play` publishes rawlogs/figure8.rawlog's IMU and wheel data,
# `skidloc live` estimates and publishes a pose per IMU sample, `skidloc echo` receives them.
# Latency = arrival of the pose (rt/skidloc/pose) at echo − publication of its IMU sample by
# play (both on the machine's monotonic clock). At 125 Hz (real time) and 1 kHz (8 x real
# time), each rate once through skidloc and once through the bare relay (build/tests/dds_relay:
# the same profile, topics and QoS, a PoseStamped per IMU sample and nothing else), in the same
# run: the relay is the floor this machine's DDS transport and scheduler set. Loopback profile;
# as root inside a loopback-only network namespace. Needs a build with tests (scripts/test.sh
# or scripts/build.sh -DSKIDLOC_BUILD_TESTS=ON).
# Usage: scripts/bench_dds_latency.sh [--inside]
# Environment: LIVE_ARGS (extra options of `skidloc live`, e.g. --no-map); RUN_PREFIX (a command
# in front of all three programs, e.g. "chrt -f 20" for SCHED_FIFO, as root).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" != "--inside" ] && [ "$(id -u)" = 0 ] && unshare -n true 2> /dev/null; then
  exec unshare -n sh -c 'ip link set lo up && exec bash "$0" --inside' "$0"
fi
bin="${RUN_PREFIX:-} build/bin/skidloc"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

measure() {  # rate label [relay]
  local rate=$1 label=$2 relay=${3:-} d="$tmp/r$1${3:-}"
  mkdir -p "$d"
  if [ -n "$relay" ]; then
    ${RUN_PREFIX:-} build/tests/dds_relay --idle-exit 2 2> "$d/live.err" &
  else
    # shellcheck disable=SC2086
    $bin live --quiet --idle-exit 2 --out "$d/live" ${LIVE_ARGS:-} 2> "$d/live.err" &
  fi
  local live=$!
  $bin echo --topic pose --timeout 120 > "$d/echo.jsonl" &
  local echo=$!
  $bin play --rate "$rate" --subscribers 1 --rawlog rawlogs/figure8.rawlog --sent-log "$d/sent.csv" 2> "$d/play.err"
  wait $live
  kill -INT $echo 2> /dev/null || true
  wait $echo || true
  # IMU stamps: the estimates' stamps. Join on the stamp rounded to 0.1 ms.
  awk -F, 'NR == FNR { if (FNR > 1) sent[sprintf("%.4f", $1)] = $2; next }
    { match($0, /"stamp":[0-9.e+]+/); s = substr($0, RSTART + 8, RLENGTH - 8)
      match($0, /"received_ns":[0-9]+/); r = substr($0, RSTART + 14, RLENGTH - 14)
      k = sprintf("%.4f", s); if (k in sent) print (r - sent[k]) / 1000.0 }' \
    "$d/sent.csv" "$d/echo.jsonl" | sort -n > "$d/lat_us"
  local n imu
  n=$(wc -l < "$d/lat_us")
  local handling=""
  if [ -n "$relay" ]; then
    imu=$(grep -o '[0-9]* poses published' "$d/live.err" | tr -dc 0-9)
  else
    imu=$(grep -o '"imu": [0-9]*' "$d/live/summary.json" | head -1 | tr -dc 0-9)
    handling=$(tr -d ' \n' < "$d/live/summary.json" | grep -o '"handling_us":{[^}]*}' |
      sed 's/.*"median":\([0-9.e+-]*\).*"p99":\([0-9.e+-]*\).*/\1 \2/' || true)
  fi
  awk -v label="$label" -v n="$n" -v imu="$imu" -v sent="$(($(wc -l < "$d/sent.csv") - 1))" \
    -v h="$handling" '
    { v[NR] = $1 }
    END { split(h, hh, " "); hs = h == "" ? "–" : sprintf("%.0f / %.0f", hh[1], hh[2])
          printf "| %s | %d | %d | %d | %.0f | %.0f | %.0f | %s |\n",
          label, sent, imu, n, v[int(0.5 * NR) + 1], v[int(0.99 * NR) + 1], v[NR], hs }' \
    "$d/lat_us"
}

echo "| rate | samples published (IMU + wheels) | IMU samples in the filter (relay: poses sent) | poses matched at echo | median [µs] | p99 [µs] | max [µs] | in skidloc: median / p99 [µs] |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
measure 1 "125 Hz: bare relay" relay
measure 1 "125 Hz: skidloc live"
measure 8 "1 kHz: bare relay" relay
measure 8 "1 kHz: skidloc live"
