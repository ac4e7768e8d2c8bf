#!/usr/bin/env bash
# The stability condition against the simulator's dynamics (docs/results.md, "Stability
# condition against the dynamics"): for both robots, `skidloc stability --empirical` sweeps
# steady wheel-speed pairs on concrete, grass, gravel and sand, prints the simulator's boundary
# beside eq. (31) and the derived condition with each one's agreement, and draws
# docs/img/stability_map.png (config/robot.yaml) and docs/img/stability_map_jackal_like.png
# (config/robots/jackal_like.yaml). With --csv DIR every run also goes to DIR/stability_runs_*.csv.
# Needs a build (scripts/build.sh).
# Usage: scripts/stability_map.sh [--csv DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
csv=""
if [ "${1:-}" = --csv ]; then
  csv=$(realpath "${2:?--csv needs a folder}")
  mkdir -p "$csv"
elif [ $# -gt 0 ]; then
  echo "stability_map.sh: unknown option $1" >&2
  exit 2
fi
mkdir -p docs/img
for robot in config/robot.yaml config/robots/jackal_like.yaml; do
  name=$(basename "$robot" .yaml)
  suffix=""
  [ "$name" = robot ] || suffix="_$name"
  echo "== $robot"
  build/bin/skidloc stability --robot "$robot" --empirical --plot "docs/img/stability_map$suffix.png" \
    ${csv:+--csv "$csv/stability_runs_$name.csv"}
done
