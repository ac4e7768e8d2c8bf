#!/usr/bin/env bash
# The main job on the bundled default dataset: builds skidloc, replays rawlogs/figure8.rawlog
# (the paper's figure-eight experiment, simulated with ground truth) with the slip-aware EKF,
# maps its LiDAR scans into an OctoMap, and compares the estimate and the map with the ground
# truth (numbers and plots).
# Usage: scripts/demo.sh [RAWLOG]   (a rawlog without X.gt.tum beside it is only replayed)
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
base=${RAWLOG%.rawlog}
if [ -f "$base.gt.tum" ]; then
  truth=()
  [ -f "$base.truth.csv" ] && truth=(--truth "$base.truth.csv")
  echo
  echo "Accuracy against the ground truth ($base.gt.tum), plots in $OUT/plots/:"
  build/bin/skidloc eval --gt "$base.gt.tum" --est "$OUT/trajectory.tum" "${truth[@]}" --plot "$OUT/plots"
fi
name=$(basename "$RAWLOG" .rawlog)
if [ -f "config/scenarios/$name.yaml" ] && [ -f "$OUT/map.bt" ]; then
  echo
  echo "Map $OUT/map.bt against the simulated world (config/scenarios/$name.yaml):"
  build/bin/skidloc eval-map --world "$name" --map "$OUT/map.bt" --names "$name"
fi
