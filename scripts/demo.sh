#!/usr/bin/env bash
# The main job on the bundled default dataset: builds skidloc, then replays
# rawlogs/figure8.rawlog (the paper's figure-eight experiment, simulated with ground truth).
# Usage: scripts/demo.sh [RAWLOG]
set -euo pipefail
cd "$(dirname "$0")/.."
SKIDLOC_TARGETS="skidloc skidloc_mrpt" bash scripts/build.sh
RAWLOG=${1:-rawlogs/figure8.rawlog}
OUT=out/$(basename "$RAWLOG" .rawlog)
build/bin/skidloc replay --rawlog "$RAWLOG" --out "$OUT"
echo
echo "Outputs in $OUT/:"
ls -l "$OUT"
echo
echo "Summary ($OUT/summary.json):"
cat "$OUT/summary.json"
