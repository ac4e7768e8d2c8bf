#!/usr/bin/env bash
# Regenerates the committed datasets in rawlogs/ with `skidloc sim` (deterministic: the same
# build gives the same bytes). Usage: scripts/make_rawlogs.sh [OUT_DIR]   (default rawlogs/)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-rawlogs}
mkdir -p "$out"
for s in figure8 circle_sand straight spiral random_mixed kin_figure8 kin_strip mm_geometry mm_nostill; do
  build/bin/skidloc sim --quiet --scenario "$s" --seed 1 --out "$out/$s.rawlog"
done
