#!/usr/bin/env bash
# docs/results.md, "MRPT's apps": scripts/mrpt_apps.sh over scenarios and seeds, with the
# scenarios' 2-D LiDAR ("2d": icp-slam matches its 5 Hz scans) and without it ("3d": the 1 Hz
# 3-D clouds alone, sparser and with ground hits: where the odometry matters).
# Prints one row per run (ATE RMSE [m], SE(2)-aligned) and, per scenario and sensor set, the
# median and 90th percentile. The ground truth is the simulator's exact one (resolution 0):
# icp-slam's error is millimetres, below the scenarios' 1.5 cm quantisation (the paper's vision
# system). With the 2-D LiDAR also rbpf-slam (a particle filter of occupancy grids: its
# particles move by each action's PDF). Usage: scripts/mrpt_apps_seeds.sh [SEED...]
# (default 211-215)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin="$root/build/bin/skidloc"
[ $# -gt 0 ] || set -- 211 212 213 214 215
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
command -v jq > /dev/null || { echo "mrpt_apps_seeds.sh: needs jq (scripts/setup.sh)" >&2; exit 1; }
printf '%-12s %-6s %5s %10s %10s %10s %10s %10s %10s\n' scenario lidar seed icp_skidloc icp_wheels \
  skidloc wheels rbpf_skidloc rbpf_wheels \
  | tee "$tmp/rows.txt"
for sc in figure8 circle_sand random_mixed; do
  for set in 2d 3d; do
    f="$tmp/$sc.$set.yaml"
    sed -e 's/^\(  ground_truth: {.*resolution: \)[0-9.e-]*/\10/' \
      "$root/config/scenarios/$sc.yaml" > "$f"
    [ "$set" = 3d ] && sed -i 's/^  lidar2d: {enabled: true/  lidar2d: {enabled: false/' "$f"
    for seed in "$@"; do
      d="$tmp/$sc.$set.$seed"; mkdir -p "$d"
      "$bin" sim --quiet --scenario "$f" --seed "$seed" --out "$d/x.rawlog"
      rbpf=""
      [ "$set" = 2d ] && rbpf=--rbpf  # rbpf-slam's grids need planar scans
      bash "$root/scripts/mrpt_apps.sh" "$d/x.rawlog" "$d/out" --json $rbpf > "$d/ate.json"
      jq -r --arg sc "$sc" --arg set "$set" --arg seed "$seed" \
        '[.estimates[].ate.rmse] | "\($sc) \($set) \($seed) \(map(. * 10000 | round / 10000) | join(" "))"' \
        "$d/ate.json" | awk '{ printf "%-12s %-6s %5s %10s %10s %10s %10s %10s %10s\n", $1, $2, $3, $4, $5, $6, $7,
                               (NF > 7 ? $8 : "-"), (NF > 8 ? $9 : "-") }' \
        | tee -a "$tmp/rows.txt"
    done
  done
done
echo
echo "| scenario | LiDAR | runs | icp-slam on skidloc: median / p90 [m] | icp-slam on wheels: median / p90 [m] | skidloc alone | wheels alone | icp-slam better on skidloc |"
echo "|---|---|---|---|---|---|---|---|"
quantiles='function q(arr, k, m, f,   i, j, t, v, x) {
       for (i = 1; i <= m; i++) v[i] = arr[k, i]
       for (i = 1; i <= m; i++) for (j = i + 1; j <= m; j++) if (v[j] < v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
       x = 1 + (m - 1) * f; i = int(x); return (i >= m) ? v[m] : v[i] + (v[i + 1] - v[i]) * (x - i) }'
awk "$quantiles"'
     NR > 1 { k = $1 " " $2; n[k]++; a[k, n[k]] = $4; b[k, n[k]] = $5; c[k, n[k]] = $6; w[k, n[k]] = $7;
       if ($4 < $5) win[k]++; keys[k] = 1 }
     END { for (k in keys) { m = n[k]; split(k, p, " ");
       printf "| %s | %s | %d | %.4f / %.4f | %.4f / %.4f | %.3f | %.3f | %d of %d |\n", p[1], p[2], m,
         q(a, k, m, 0.5), q(a, k, m, 0.9), q(b, k, m, 0.5), q(b, k, m, 0.9), q(c, k, m, 0.5), q(w, k, m, 0.5), win[k] + 0, m } }' \
  "$tmp/rows.txt" | sort
echo
echo "| scenario | runs | rbpf-slam on skidloc: median / p90 [m] | rbpf-slam on wheels: median / p90 [m] | rbpf-slam better on skidloc |"
echo "|---|---|---|---|---|"
awk "$quantiles"'
     NR > 1 && $8 != "-" { k = $1; n[k]++; a[k, n[k]] = $8; b[k, n[k]] = $9; if ($8 < $9) win[k]++; keys[k] = 1 }
     END { for (k in keys) { m = n[k];
       printf "| %s | %d | %.4f / %.4f | %.4f / %.4f | %d of %d |\n", k, m,
         q(a, k, m, 0.5), q(a, k, m, 0.9), q(b, k, m, 0.5), q(b, k, m, 0.9), win[k] + 0, m } }' \
  "$tmp/rows.txt" | sort
