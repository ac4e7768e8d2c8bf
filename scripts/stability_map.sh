#!/usr/bin/env bash
# The stability condition against the simulator's dynamics (docs/results.md, "Stability
# condition against the dynamics"): for both robots, `skidloc stability --empirical` sweeps
# steady wheel-speed pairs on concrete, grass, gravel and sand, prints the simulator's boundary
# beside eq. (31) and the derived condition, and draws docs/img/stability_map.png (first robot)
# and docs/img/stability_map_jackal_like.png (second robot); every run goes to
# docs/img/stability_runs*.csv. Needs a build (scripts/build.sh).
# Usage: scripts/stability_map.sh
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p docs/img
for robot in config/robot.yaml config/robots/jackal_like.yaml; do
  name=$(basename "$robot" .yaml)
  suffix=""
  [ "$name" = robot ] || suffix="_$name"
  echo "== $robot"
  build/bin/skidloc stability --robot "$robot" --empirical \
    --plot "docs/img/stability_map$suffix.png" --csv "docs/img/stability_runs$suffix.csv"
done
