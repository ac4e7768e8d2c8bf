#!/usr/bin/env bash
# docs/results.md, "MRPT's apps": scripts/mrpt_apps.sh over scenarios and seeds, with the
# scenarios' 2-D LiDAR (icp-slam matches its 5 Hz scans and the 1 Hz 3-D clouds) and without
# it (the 1 Hz 3-D clouds alone, sparser and with ground hits: where the odometry matters).
# Prints one row per run (ATE RMSE [m], SE(2)-aligned) and, per scenario and sensor set, the
# median and 90th percentile. Usage: scripts/mrpt_apps_seeds.sh [SEED...] (default 211-215)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin="$root/build/bin/skidloc"
[ $# -gt 0 ] || set -- 211 212 213 214 215
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
command -v jq > /dev/null || { echo "mrpt_apps_seeds.sh: needs jq (scripts/setup.sh)" >&2; exit 1; }
printf '%-12s %-6s %5s %10s %10s %10s %10s\n' scenario lidar seed icp_skidloc icp_wheels skidloc wheels \
  | tee "$tmp/rows.txt"
for sc in figure8 circle_sand random_mixed; do
  for set in 2d+3d 3d; do
    f="$root/config/scenarios/$sc.yaml"
    if [ "$set" = 3d ]; then
      sed 's/^  lidar2d: {enabled: true/  lidar2d: {enabled: false/' "$f" > "$tmp/$sc.3d.yaml"
      f="$tmp/$sc.3d.yaml"
    fi
    for seed in "$@"; do
      d="$tmp/$sc.$set.$seed"; mkdir -p "$d"
      "$bin" sim --quiet --scenario "$f" --seed "$seed" --out "$d/x.rawlog"
      bash "$root/scripts/mrpt_apps.sh" "$d/x.rawlog" "$d/out" --json > "$d/ate.json"
      jq -r --arg sc "$sc" --arg set "$set" --arg seed "$seed" \
        '[.estimates[].ate.rmse] | "\($sc) \($set) \($seed) \(map(. * 1000 | round / 1000) | join(" "))"' \
        "$d/ate.json" | awk '{ printf "%-12s %-6s %5s %10s %10s %10s %10s\n", $1, $2, $3, $4, $5, $6, $7 }' \
        | tee -a "$tmp/rows.txt"
    done
  done
done
echo
echo "| scenario | LiDAR | runs | icp-slam on skidloc: median / p90 [m] | icp-slam on wheels: median / p90 [m] | skidloc alone | wheels alone | icp-slam better on skidloc |"
echo "|---|---|---|---|---|---|---|---|"
awk 'NR > 1 { k = $1 " " $2; n[k]++; a[k, n[k]] = $4; b[k, n[k]] = $5; c[k, n[k]] = $6; w[k, n[k]] = $7;
       if ($4 < $5) win[k]++; keys[k] = 1 }
     function q(arr, k, m, f,   i, j, t, v, x) {
       for (i = 1; i <= m; i++) v[i] = arr[k, i]
       for (i = 1; i <= m; i++) for (j = i + 1; j <= m; j++) if (v[j] < v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
       x = 1 + (m - 1) * f; i = int(x); return (i >= m) ? v[m] : v[i] + (v[i + 1] - v[i]) * (x - i) }
     END { for (k in keys) { m = n[k]; split(k, p, " ");
       printf "| %s | %s | %d | %.3f / %.3f | %.3f / %.3f | %.3f | %.3f | %d of %d |\n", p[1], p[2], m,
         q(a, k, m, 0.5), q(a, k, m, 0.9), q(b, k, m, 0.5), q(b, k, m, 0.9), q(c, k, m, 0.5), q(w, k, m, 0.5), win[k] + 0, m } }' \
  "$tmp/rows.txt" | sort
