#!/usr/bin/env bash
# The main job on the default dataset: builds skidloc, then replays MRPT's real SENA dataset
# (Debian package mrpt-common: odometry actions + 2-D laser scans of one loop of a building).
set -euo pipefail
cd "$(dirname "$0")/.."
SKIDLOC_TARGETS="skidloc skidloc_mrpt" bash scripts/build.sh
RAWLOG="/usr/share/mrpt/datasets/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog"
OUT=out/sena
build/bin/skidloc replay --rawlog "$RAWLOG" --out "$OUT"
echo
echo "Outputs in $OUT/:"
ls -l "$OUT"
echo
echo "Summary ($OUT/summary.json):"
cat "$OUT/summary.json"
