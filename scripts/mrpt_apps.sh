#!/usr/bin/env bash
# MRPT's own icp-slam (Debian's mrpt-apps) on skidloc's odometry (issue 19): replays RAWLOG
# twice, with the default slip-aware filter and with the raw wheel odometry
# (skidloc::WheelOdometry), writes each as an actions/sensory-frames rawlog
# (replay --mrpt-odometry), runs icp-slam headless on both (config/mrpt/icp-slam.ini) and
# prints the ATE of icp-slam's path on each against the ground truth X.gt.tum beside RAWLOG,
# with the two odometries themselves for reference. All four are aligned in SE(2) first
# (icp-slam's path starts at its first frame). Needs a build (scripts/build.sh).
# With --pf MAP_RAWLOG also MRPT's pf-localization on both odometries, in an occupancy grid
# built from MAP_RAWLOG's scans at its ground truth (MAP_RAWLOG.gt.tum; replay
# --mrpt-simplemap --map-poses): a map made by another run of the same world.
# Usage: scripts/mrpt_apps.sh RAWLOG [OUT_DIR] [--json] [--pf MAP_RAWLOG]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin="$root/build/bin/skidloc"
usage="usage: scripts/mrpt_apps.sh RAWLOG [OUT_DIR] [--json] [--pf MAP_RAWLOG]"
rawlog="" out="" fmt="" pf_map=""
while [ $# -gt 0 ]; do
  case "$1" in
    --json) fmt=--json ;;
    --pf) [ $# -ge 2 ] || { echo "$usage" >&2; exit 2; }; pf_map=$(realpath "$2"); shift ;;
    -*) echo "$usage" >&2; exit 2 ;;
    *) if [ -z "$rawlog" ]; then rawlog=$(realpath "$1"); elif [ -z "$out" ]; then out=$1; else echo "$usage" >&2; exit 2; fi ;;
  esac
  shift
done
[ -n "$rawlog" ] || { echo "$usage" >&2; exit 2; }
out=${out:-$(mktemp -d)}
gt="${rawlog%.rawlog}.gt.tum"
[ -f "$rawlog" ] || { echo "mrpt_apps.sh: $rawlog: no such file" >&2; exit 1; }
[ -f "$gt" ] || { echo "mrpt_apps.sh: $gt: no ground truth beside the rawlog" >&2; exit 1; }
[ -x "$bin" ] || { echo "mrpt_apps.sh: $bin missing: run scripts/build.sh" >&2; exit 1; }
for app in icp-slam pf-localization rawlog-edit; do
  command -v "$app" > /dev/null ||
    { echo "mrpt_apps.sh: $app not found: apt-get install mrpt-apps" >&2; exit 1; }
done
mkdir -p "$out"
out=$(realpath "$out")

# icp-slam's log_estimated_path.txt ("step x y phi", one line per frame) to TUM, with the
# frames' times from the odometry rawlog (one range observation time per frame).
to_tum() {  # ODOMETRY_RAWLOG PATH_TXT OUT_TUM
  local times="$1.times"
  (cd "$(dirname "$1")" && rawlog-edit --list-timestamps -i "$1" --text-file-output "$times" > /dev/null 2>&1)
  awk 'NR == FNR { if (!($1 in seen)) { seen[$1] = 1; t[n++] = $1 } next }
       { printf "%s %s %s 0 0 0 %.9f %.9f\n", t[$1], $2, $3, sin($4 / 2), cos($4 / 2) }' \
    "$times" "$2" > "$3"
}

for kind in corrected wheels; do
  est=""
  [ "$kind" = wheels ] && est="--estimator skidloc::WheelOdometry"
  # shellcheck disable=SC2086
  "$bin" replay --quiet --no-map $est --rawlog "$rawlog" --out "$out/$kind" \
    --mrpt-odometry "$out/$kind.rawlog"
  mkdir -p "$out/icp_$kind"
  (cd "$out/icp_$kind" && icp-slam "$root/config/mrpt/icp-slam.ini" "$out/$kind.rawlog" \
     > icp-slam.log 2>&1) ||
    { echo "mrpt_apps.sh: icp-slam failed on $out/$kind.rawlog (see $out/icp_$kind/icp-slam.log)" >&2; exit 1; }
  to_tum "$out/$kind.rawlog" "$out/icp_$kind/LOG_ICP-SLAM/log_estimated_path.txt" "$out/icp_$kind.tum"
done
args=(--gt "$gt" --align se2 --est "$out/icp_corrected.tum" --est "$out/icp_wheels.tum"
      --est "$out/corrected/trajectory.tum" --est "$out/wheels/trajectory.tum")
names=icp-slam_on_skidloc,icp-slam_on_wheels,skidloc,wheel_odometry
if [ -n "$pf_map" ]; then
  [ -f "${pf_map%.rawlog}.gt.tum" ] ||
    { echo "mrpt_apps.sh: ${pf_map%.rawlog}.gt.tum: no ground truth beside the map rawlog" >&2; exit 1; }
  "$bin" replay --quiet --no-map --rawlog "$pf_map" --map-poses "${pf_map%.rawlog}.gt.tum" \
    --out "$out/map_run" --mrpt-simplemap "$out/map.simplemap"
  for kind in corrected wheels; do
    mkdir -p "$out/pf_$kind"
    sed -e "s|^map_file =.*|map_file = $out/map.simplemap|" \
        -e "s|^rawlog_file =.*|rawlog_file = $out/$kind.rawlog|" \
        "$root/config/mrpt/pf-localization.ini" > "$out/pf_$kind/pf.ini"
    (cd "$out/pf_$kind" && pf-localization pf.ini > pf-localization.log 2>&1) ||
      { echo "mrpt_apps.sh: pf-localization failed on $out/$kind.rawlog (see $out/pf_$kind/pf-localization.log)" >&2; exit 1; }
    # Its estimate per step, as it logs it: "PDF estimation: (x,y,phi_deg)".
    sed -n 's/.*PDF estimation: (\([-0-9.e]*\),\([-0-9.e]*\),\([-0-9.e]*\)deg).*/\1 \2 \3/p' \
      "$out/pf_$kind/pf-localization.log" |
      awk 'NR == FNR { if (!($1 in seen)) { seen[$1] = 1; t[n++] = $1 } next }
           { ph = $3 * 3.14159265358979 / 180
             printf "%s %s %s 0 0 0 %.9f %.9f\n", t[FNR - 1], $1, $2, sin(ph / 2), cos(ph / 2) }' \
        "$out/$kind.rawlog.times" - > "$out/pf_$kind.tum"
    args+=(--est "$out/pf_$kind.tum")
  done
  names+=,pf-localization_on_skidloc,pf-localization_on_wheels
fi
args+=(--names "$names")
"$bin" eval "${args[@]}" $fmt
