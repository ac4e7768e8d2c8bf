#!/usr/bin/env bash
# The default pipeline on datasets simulated with other seeds and robots: for each scenario and
# seed, `skidloc sim`, `skidloc replay --no-map`, then one line with the slide alerts scored by
# `skidloc eval --slides --alerts` and the trajectory's ATE and slip RMSE (with `--truth`).
# Needs a build (scripts/build.sh).
# Usage: scripts/slide_survey.sh [--robot FILE] [--params "KEY: VALUE, ..."] [--monitor "..."] SEED...
#   --robot FILE   another robot description (default: config/robot.yaml)
#   --params ...   estimator parameters over the defaults of config/skidloc.yaml, as a YAML
#                  flow mapping's entries, e.g. --params "slip_time_constant: 0.2"
#   --monitor ...  slide monitor keys the same way, e.g. --monitor "residual_fall_raise: 0"
# e.g. scripts/slide_survey.sh 2 3 4 5 6
#      scripts/slide_survey.sh --robot config/robots/jackal_like.yaml 1 2 3 4 5
set -euo pipefail
cd "$(dirname "$0")/.."
robot="" params="" monitor=""
while [ $# -gt 0 ]; do
  case "$1" in
    --robot) robot=$(realpath "$2"); shift 2 ;;
    --params) params="$2"; shift 2 ;;
    --monitor) monitor="$2"; shift 2 ;;
    -*) echo "slide_survey.sh: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
[ $# -gt 0 ] || set -- 2 3 4 5 6
bin=build/bin/skidloc
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
config=()
if [ -n "$params$monitor" ]; then
  # The default pipeline of config/skidloc.yaml with some of its estimator parameters or
  # monitor keys replaced (or added): set KEY VALUE SECTION-INDENT.
  cp config/skidloc.yaml "$tmp/pipeline.yaml"
  sed -i "s|^robot: robot.yaml|robot: $PWD/config/robot.yaml|" "$tmp/pipeline.yaml"
  set_key() {  # set_key SECTION_LINE_REGEX INDENT KEY VALUE
    awk -v sec="$1" -v ind="$2" -v key="$3" -v val="$4" '
      $0 ~ sec { print; insec = 1; next }
      insec && $0 ~ "^" ind key ":" { sub(key ":[^#]*", key ": " val " "); done = 1 }
      insec && $0 !~ "^" ind && $0 !~ "^ *#" && $0 !~ "^ *$" { if (!done) print ind key ": " val; insec = 0; done = 1 }
      { print }' "$tmp/pipeline.yaml" > "$tmp/p.yaml" && mv "$tmp/p.yaml" "$tmp/pipeline.yaml"
  }
  IFS=',' read -ra kv <<< "$params"
  for x in "${kv[@]}"; do [ -n "$x" ] && set_key '^  params:' '    ' "$(echo "${x%%:*}" | xargs)" "$(echo "${x#*:}" | xargs)"; done
  IFS=',' read -ra kv <<< "$monitor"
  for x in "${kv[@]}"; do [ -n "$x" ] && set_key '^monitor:' '  ' "$(echo "${x%%:*}" | xargs)" "$(echo "${x#*:}" | xargs)"; done
  config=(--config "$tmp/pipeline.yaml")
fi
[ -n "$robot" ] && config+=(--robot "$robot")
for seed in "$@"; do
  for sc in circle_sand figure8 random_mixed spiral straight; do
    d="$tmp/$sc.$seed"
    mkdir -p "$d"
    $bin sim --quiet --scenario "$sc" --seed "$seed" --out "$d/x.rawlog" ${robot:+--robot "$robot"}
    $bin replay --quiet --no-map --rawlog "$d/x.rawlog" --out "$d/out" "${config[@]}" 2> /dev/null
    # One eval: the alerts' line, then "NAME: ATE RMSE 0.106 m (...), ..., slip RMSE a/b, ...".
    lines=$($bin eval --gt "$d/x.gt.tum" --est "$d/out/trajectory.tum" --truth "$d/x.truth.csv" \
      --slides "$d/x.slides.json" --alerts "$d/out/alerts.jsonl")
    alerts=$(head -n 1 <<< "$lines")
    errors=$(sed -n -E '2s/.*ATE RMSE ([0-9.]+ m).*(slip RMSE [0-9.]+\/[0-9.]+).*/ATE \1, \2/p' <<< "$lines")
    printf '%-13s seed %s: %s; %s\n' "$sc" "$seed" "$alerts" "$errors"
  done
done
