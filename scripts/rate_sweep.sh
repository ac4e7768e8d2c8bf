#!/usr/bin/env bash
# The accuracy of the default filter and ConventionalEKF against the IMU's and the wheels'
# rates (docs/results.md, "Rates the filter needs"): one rate changed at a time on copies of
# the figure-eight and random_mixed scenarios (LiDARs off), seeds 501-503; prints the medians
# of the ATE RMSE as a Markdown table. About 5 minutes. Needs a build and python3.
# Usage: scripts/rate_sweep.sh [SEED...]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/bin/skidloc
[ $# -gt 0 ] || set -- 501 502 503
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for sc in figure8 random_mixed; do
  for combo in "125 50" "50 50" "20 50" "10 50" "5 50" "125 20" "125 8" "125 4" "125 2" "20 8"; do
    read -r imu wh <<< "$combo"
    f=$tmp/$sc.$imu.$wh.yaml
    sed "s/  imu: {rate: [0-9]*}/  imu: {rate: $imu}/; s/  wheels: {rate: [0-9]*}/  wheels: {rate: $wh}/;
         s/  lidar: {rate: 1,/  lidar: {enabled: false, rate: 1,/;
         s/  lidar2d: {enabled: true,/  lidar2d: {enabled: false,/" "config/scenarios/$sc.yaml" > "$f"
    for seed in "$@"; do
      o=$tmp/$sc.$imu.$wh.$seed
      $bin sim --quiet --scenario "$f" --seed "$seed" --out "$o.rawlog"
      for est in default conv; do
        e=""; [ $est = conv ] && e="--estimator skidloc::ConventionalEKF"
        # shellcheck disable=SC2086
        $bin replay --quiet --no-map --rawlog "$o.rawlog" --out "$o.$est" $e > /dev/null 2>&1
        a=$($bin eval --json --gt "$o.gt.tum" --est "$o.$est/trajectory.tum" |
            python3 -c "import json,sys; print(json.load(sys.stdin)['estimates'][0]['ate']['rmse'])")
        echo "$sc $imu $wh $seed $est $a"
      done
      rm -f "$o.rawlog"
    done
  done
done > "$tmp/out.txt"
python3 - "$tmp/out.txt" <<'PY'
import collections, statistics, sys
d = collections.defaultdict(list)
for line in open(sys.argv[1]):
    sc, imu, wh, seed, est, ate = line.split()
    d[(sc, int(imu), int(wh), est)].append(float(ate))
rows = sorted({(k[1], k[2]) for k in d}, key=lambda x: (-x[0], -x[1]))
print("| IMU [Hz] | wheels [Hz] | figure8 default | figure8 ConventionalEKF | random_mixed default | random_mixed ConventionalEKF |")
print("|---|---|---|---|---|---|")
for imu, wh in rows:
    f = lambda sc, e: "%.3f" % statistics.median(d[(sc, imu, wh, e)])
    print("| %d | %d | %s | %s | %s | %s |" % (imu, wh, f("figure8", "default"), f("figure8", "conv"),
                                            f("random_mixed", "default"), f("random_mixed", "conv")))
PY
