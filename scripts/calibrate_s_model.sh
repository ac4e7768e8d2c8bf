#!/usr/bin/env bash
# Fits a1..a3 of eq. (10) to the simulator's calibration run (config/scenarios/calibration.yaml,
# seed 99), as the paper fitted its robot: prints the s_model block for config/robot.yaml and
# writes docs/img/s_model_fit.png. The datasets in rawlogs/ are never used for the fit.
set -euo pipefail
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
build/bin/skidloc sim --quiet --scenario calibration --seed 99 --out "$tmp/calibration.rawlog"
mkdir -p docs/img
build/bin/skidloc fit --truth "$tmp/calibration.truth.csv" --plot docs/img/s_model_fit.png
