#!/usr/bin/env bash
# The slide monitor's default thresholds on datasets simulated with other seeds and robots:
# for each scenario and seed, `skidloc sim`, `skidloc replay --no-map`, `skidloc eval
# --slides --alerts` (one line each). Needs a build (scripts/build.sh).
# Usage: scripts/slide_survey.sh [--robot FILE] SEED...   e.g. scripts/slide_survey.sh 2 3 4 5 6
#        scripts/slide_survey.sh --robot config/robots/jackal_like.yaml 1 2 3 4 5
set -euo pipefail
cd "$(dirname "$0")/.."
robot=""
if [ "${1:-}" = "--robot" ]; then robot=$(realpath "$2"); shift 2; fi
[ $# -gt 0 ] || set -- 2 3 4 5 6
bin=build/bin/skidloc
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
config=()
if [ -n "$robot" ]; then
  # The default pipeline (estimator, monitor thresholds) with the other robot.
  cat > "$tmp/pipeline.yaml" <<YAML
robot: $robot
estimator: {class_name: skidloc::SlipAwareEKF, params: {estimate_biases: true}}
YAML
  config=(--config "$tmp/pipeline.yaml")
fi
for seed in "$@"; do
  for sc in circle_sand figure8 random_mixed spiral straight; do
    d="$tmp/$sc.$seed"
    mkdir -p "$d"
    $bin sim --quiet --scenario "$sc" --seed "$seed" --out "$d/x.rawlog" ${robot:+--robot "$robot"}
    $bin replay --quiet --no-map --rawlog "$d/x.rawlog" --out "$d/out" "${config[@]}" 2> /dev/null
    printf '%-13s seed %s: ' "$sc" "$seed"
    $bin eval --gt "$d/x.gt.tum" --est "$d/out/trajectory.tum" --slides "$d/x.slides.json" \
      --alerts "$d/out/alerts.jsonl" | head -n 1
  done
done
