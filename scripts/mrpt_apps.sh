#!/usr/bin/env bash
# MRPT's own icp-slam (Debian's mrpt-apps) on skidloc's odometry (issue 19): replays RAWLOG
# twice, with the default slip-aware filter and with the raw wheel odometry
# (skidloc::WheelOdometry), writes each as an actions/sensory-frames rawlog
# (replay --mrpt-odometry), runs icp-slam headless on both (config/mrpt/icp-slam.ini) and
# prints the ATE of icp-slam's path on each against the ground truth X.gt.tum beside RAWLOG,
# with the two odometries themselves for reference. All four are aligned in SE(2) first
# (icp-slam's path starts at its first frame). Needs a build (scripts/build.sh).
# Usage: scripts/mrpt_apps.sh RAWLOG [OUT_DIR] [--json]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin="$root/build/bin/skidloc"
[ $# -ge 1 ] || { echo "usage: scripts/mrpt_apps.sh RAWLOG [OUT_DIR] [--json]" >&2; exit 2; }
rawlog=$(realpath "$1")
out=${2:-$(mktemp -d)}
fmt=${3:-}
gt="${rawlog%.rawlog}.gt.tum"
[ -f "$rawlog" ] || { echo "mrpt_apps.sh: $rawlog: no such file" >&2; exit 1; }
[ -f "$gt" ] || { echo "mrpt_apps.sh: $gt: no ground truth beside the rawlog" >&2; exit 1; }
[ -x "$bin" ] || { echo "mrpt_apps.sh: $bin missing: run scripts/build.sh" >&2; exit 1; }
for app in icp-slam rawlog-edit; do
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
      --est "$out/corrected/trajectory.tum" --est "$out/wheels/trajectory.tum"
      --names icp-slam_on_skidloc,icp-slam_on_wheels,skidloc,wheel_odometry)
case "$fmt" in
  --json) "$bin" eval "${args[@]}" --json ;;
  *) "$bin" eval "${args[@]}" ;;
esac
