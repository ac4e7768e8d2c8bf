#!/usr/bin/env bash
# The velocity-error prediction (23)-(24) against the real error where the yaw error dominates
# (docs/results.md, "Velocity-error prediction with a dominant yaw error"): for each seed,
# `skidloc sim --scenario figure8_gyro_bias`, `skidloc replay --no-map` with the default
# filter (15 states) and with the paper's 9-state filter, then `skidloc eval --truth` with each
# form of the prediction (--velocity-model) and each definition of the error (--velocity-frame).
# Prints one line per run, then the medians over the seeds of the correlations (x / y) of
# predicted and real error and of the RMS of real minus predicted (and of the real error).
# Needs a build (scripts/build.sh).
# Usage: scripts/velocity_error_check.sh [SEED...]     (default: seeds 1 to 8)
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -gt 0 ] || set -- 1 2 3 4 5 6 7 8
bin=build/bin/skidloc
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/nine.yaml" <<YAML
robot: $PWD/config/robot.yaml
estimator: {class_name: skidloc::SlipAwareEKF, params: {estimate_biases: false, vy_huber: 0}}
YAML
# The printed form, each correction alone on top of the derived sign, and the derived form
# (all corrections) with each sign.
models=(printed printed+sign printed+sign,exact printed+sign,rotation printed+sign,sequential
        printed+sign,pre_update printed+exact,rotation,sequential,pre_update derived)
runs="$tmp/runs.tsv"
for seed in "$@"; do
  d="$tmp/$seed"
  mkdir -p "$d"
  $bin sim --quiet --scenario figure8_gyro_bias --seed "$seed" --out "$d/x.rawlog"
  for filter in 15 9; do
    cfg=()
    [ "$filter" = 9 ] && cfg=(--config "$tmp/nine.yaml")
    $bin replay --quiet --no-map --rawlog "$d/x.rawlog" --out "$d/out$filter" "${cfg[@]}"
    for frame in inertial body; do
      for model in "${models[@]}"; do
        $bin eval --json --gt "$d/x.gt.tum" --est "$d/out$filter/trajectory.tum" \
          --truth "$d/x.truth.csv" --velocity-model "$model" --velocity-frame "$frame" |
          jq -r --arg s "$seed" --arg f "$filter" '.estimates[0].velocity_error |
            [$f, .frame, .model, $s, .correlation_x, .correlation_y, .difference_rmse,
             .real_rmse, .predicted_rmse] | @tsv'
      done
    done
  done
done > "$runs"
printf 'states\tframe\tmodel\tseed\tr_x\tr_y\tRMS(real-pred)\tRMS real\tRMS pred\n'
awk -F'\t' '{printf "%s\t%s\t%s\t%s\t%.2f\t%.2f\t%.4f\t%.4f\t%.4f\n", $1,$2,$3,$4,$5,$6,$7,$8,$9}' "$runs"
echo
echo "Medians over seeds $*:"
echo "| states | error | model | r_x | r_y | RMS(real − pred) [m/s] | RMS real [m/s] |"
echo "|---|---|---|---:|---:|---:|---:|"
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2)}'; }
for filter in 15 9; do
  for frame in inertial body; do
    for model in "${models[@]}"; do
      sel=$(awk -F'\t' -v f="$filter" -v e="$frame" -v m="$model" '$1 == f && $2 == e && $3 == m' "$runs")
      col() { cut -f "$1" <<< "$sel" | median; }
      printf '| %s | %s | %s | %.2f | %.2f | %.4f | %.4f |\n' "$filter" "$frame" "$model" \
        "$(col 5)" "$(col 6)" "$(col 7)" "$(col 8)"
    done
  done
done
