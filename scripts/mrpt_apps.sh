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
# The apps see the range observations of the sensors --scans names (sensor labels, comma
# separated). Default: the planar scanner `lidar2d` (skidloc sim's) when the data has one, else
# every range sensor. icp-slam and pf-localization are planar: a 3-D cloud's ground hits are
# rings around the robot, and 2-D ICP matching them against the rings of earlier frames pulls
# the pose back towards where those were taken (docs/results.md, "MRPT's apps").
# With --rbpf also MRPT's rbpf-slam (config/mrpt/rbpf-slam.ini: a particle filter of occupancy
# grids; needs 2-D scans) on both odometries.
# Usage: scripts/mrpt_apps.sh RAWLOG [OUT_DIR] [--json] [--pf MAP_RAWLOG] [--rbpf] [--scans LABELS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin="$root/build/bin/skidloc"
usage="usage: scripts/mrpt_apps.sh RAWLOG [OUT_DIR] [--json] [--pf MAP_RAWLOG] [--rbpf] [--scans LABELS]"
rawlog="" out="" fmt="" pf_map="" scans="" rbpf=""
while [ $# -gt 0 ]; do
  case "$1" in
    --json) fmt=--json ;;
    --rbpf) rbpf=1 ;;
    --pf) [ $# -ge 2 ] || { echo "$usage" >&2; exit 2; }; pf_map=$(realpath "$2"); shift ;;
    --scans) [ $# -ge 2 ] || { echo "$usage" >&2; exit 2; }; scans=${2// /}; shift ;;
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
for app in icp-slam pf-localization rbpf-slam rawlog-edit; do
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

# The sensor labels of a rawlog, one per line (rawlog-edit --info: "All sensor labels : a, b").
labels_of() {
  rawlog-edit --info -i "$1" 2>/dev/null |
    sed -n 's/^All sensor labels *: *//p' | tr ',' '\n' | sed 's/^ *//; s/ *$//' | sed '/^$/d'
}

declare -A apps_of  # per odometry: the rawlog the apps read
# The data's range sensors: a first run's odometry rawlog holds them alone.
"$bin" replay --quiet --no-map --rawlog "$rawlog" --out "$out/corrected" \
  --mrpt-odometry "$out/corrected.rawlog"
range_labels=$(labels_of "$out/corrected.rawlog")
if [ -z "$scans" ]; then
  if grep -qxF lidar2d <<< "$range_labels"; then scans=lidar2d
  else scans=$(paste -sd, <<< "$range_labels"); fi
fi
for l in ${scans//,/ }; do
  grep -qxF -- "$l" <<< "$range_labels" ||
    { echo "mrpt_apps.sh: --scans $l: $rawlog has no range observations with that label (it has: $(paste -sd' ' <<< "$range_labels"))" >&2; exit 1; }
done
# The range sensors the apps do not see (removed from the map's rawlog too).
others=$(grep -vxF -f <(tr ',' '\n' <<< "$scans") <<< "$range_labels" | paste -sd, || true)
input=$rawlog
if [ -n "$others" ]; then
  # They leave the input before the odometry is made, so that its frames are at the chosen
  # sensors' times alone: removed from the odometry rawlog after, they would leave empty
  # sensory frames, on which icp-slam asserts. The estimates do not change (no estimator
  # reads range data).
  input="$out/input.$(tr ',' '+' <<< "$scans").rawlog"
  rawlog-edit --quiet --overwrite --remove-label "$others" -i "$rawlog" -o "$input" > /dev/null 2>&1 ||
    { echo "mrpt_apps.sh: rawlog-edit --remove-label $others failed on $rawlog" >&2; exit 1; }
fi
for kind in corrected wheels; do
  apps="$out/$kind.rawlog"
  [ -n "$others" ] && apps="$out/$kind.$(tr ',' '+' <<< "$scans").rawlog"
  if [ "$kind" = wheels ] || [ -n "$others" ]; then
    est=""
    [ "$kind" = wheels ] && est="--estimator skidloc::WheelOdometry"
    # shellcheck disable=SC2086
    "$bin" replay --quiet --no-map $est --rawlog "$input" --out "$out/$kind" \
      --mrpt-odometry "$apps"
  fi
  mkdir -p "$out/icp_$kind"
  (cd "$out/icp_$kind" && icp-slam "$root/config/mrpt/icp-slam.ini" "$apps" > icp-slam.log 2>&1) ||
    { echo "mrpt_apps.sh: icp-slam failed on $apps (see $out/icp_$kind/icp-slam.log)" >&2; exit 1; }
  to_tum "$apps" "$out/icp_$kind/LOG_ICP-SLAM/log_estimated_path.txt" "$out/icp_$kind.tum"
  apps_of[$kind]=$apps
done
args=(--gt "$gt" --align se2 --est "$out/icp_corrected.tum" --est "$out/icp_wheels.tum"
      --est "$out/corrected/trajectory.tum" --est "$out/wheels/trajectory.tum")
names=icp-slam_on_skidloc,icp-slam_on_wheels,skidloc,wheel_odometry
if [ -n "$pf_map" ]; then
  [ -f "${pf_map%.rawlog}.gt.tum" ] ||
    { echo "mrpt_apps.sh: ${pf_map%.rawlog}.gt.tum: no ground truth beside the map rawlog" >&2; exit 1; }
  map_input="$pf_map"
  if [ -n "$others" ]; then
    map_input="$out/map_input.rawlog"
    rawlog-edit --quiet --overwrite --remove-label "$others" -i "$pf_map" -o "$map_input" > /dev/null 2>&1 ||
      { echo "mrpt_apps.sh: rawlog-edit --remove-label $others failed on $pf_map" >&2; exit 1; }
  fi
  "$bin" replay --quiet --no-map --rawlog "$map_input" --map-poses "${pf_map%.rawlog}.gt.tum" \
    --out "$out/map_run" --mrpt-simplemap "$out/map.simplemap"
  for kind in corrected wheels; do
    mkdir -p "$out/pf_$kind"
    sed -e "s|^map_file =.*|map_file = $out/map.simplemap|" \
        -e "s|^rawlog_file =.*|rawlog_file = ${apps_of[$kind]}|" \
        "$root/config/mrpt/pf-localization.ini" > "$out/pf_$kind/pf.ini"
    (cd "$out/pf_$kind" && pf-localization pf.ini > pf-localization.log 2>&1) ||
      { echo "mrpt_apps.sh: pf-localization failed on ${apps_of[$kind]} (see $out/pf_$kind/pf-localization.log)" >&2; exit 1; }
    # Its estimate per step, as it logs it: "PDF estimation: (x,y,phi_deg)".
    sed -n 's/.*PDF estimation: (\([-0-9.e]*\),\([-0-9.e]*\),\([-0-9.e]*\)deg).*/\1 \2 \3/p' \
      "$out/pf_$kind/pf-localization.log" |
      awk 'NR == FNR { if (!($1 in seen)) { seen[$1] = 1; t[n++] = $1 } next }
           { ph = $3 * 3.14159265358979 / 180
             printf "%s %s %s 0 0 0 %.9f %.9f\n", t[FNR - 1], $1, $2, sin(ph / 2), cos(ph / 2) }' \
        "${apps_of[$kind]}.times" - > "$out/pf_$kind.tum"
    args+=(--est "$out/pf_$kind.tum")
  done
  names+=,pf-localization_on_skidloc,pf-localization_on_wheels
fi
if [ -n "$rbpf" ]; then
  for kind in corrected wheels; do
    mkdir -p "$out/rbpf_$kind"
    sed -e "s|^rawlog_file =.*|rawlog_file = ${apps_of[$kind]}|" \
        "$root/config/mrpt/rbpf-slam.ini" > "$out/rbpf_$kind/rbpf.ini"
    (cd "$out/rbpf_$kind" && rbpf-slam rbpf.ini > rbpf-slam.log 2>&1) ||
      { echo "mrpt_apps.sh: rbpf-slam failed on ${apps_of[$kind]} (see $out/rbpf_$kind/rbpf-slam.log)" >&2; exit 1; }
    # Its path: "step x y z yaw pitch roll t" per step, yaw in radians.
    awk '{ printf "%s %s %s 0 0 0 %.9f %.9f\n", $8, $2, $3, sin($5 / 2), cos($5 / 2) }' \
      "$out/rbpf_$kind/LOG_RBPF-SLAM/log_estimated_path.txt" > "$out/rbpf_$kind.tum"
    args+=(--est "$out/rbpf_$kind.tum")
  done
  names+=,rbpf-slam_on_skidloc,rbpf-slam_on_wheels
fi
args+=(--names "$names")
"$bin" eval "${args[@]}" $fmt
