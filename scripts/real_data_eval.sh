#!/usr/bin/env bash
# Issue 32's evaluation on real robots' recordings (../shared/realdata: its README gives the
# formats; a user's clone does not have it, and this script then says so and exits 0).
#
# For every run folder (imu.csv, wheels.csv, gt.tum when there is a reference) of every robot:
#   - `skidloc import --dir RUN` (the report: rates, sample-and-hold repeats dropped);
#   - `skidloc geometry` (what the data imply: the effective track width from the gyro against
#     the wheels and from the reference, the effective wheel radius from the reference);
#   - replays of the default filter (self-calibrating online, robot file of config/robots/),
#     skidloc::ConventionalEKF and skidloc::WheelOdometry;
#   - per robot, `skidloc calibrate` on the run that turns most (the one a user would drive
#     to calibrate), and the other runs replayed with the written file (default filter and
#     WheelOdometry);
#   - for runs with a reference: `skidloc eval --align se2 --planar` (ATE RMSE, RPE over 1 m and 10 m,
#     final drift in % of the path), and how soon the online W_e came within 10 % of its
#     final value (seconds of turning, |yaw rate| >= 0.3 rad/s, from states.csv).
# Prints one row per run and the medians per robot (Markdown), and writes OUT/real_data.json.
#
# Usage: scripts/real_data_eval.sh [DIR] [OUT]   (DIR default ../shared/realdata, OUT default
#        build/real_data). Needs a build (scripts/build.sh) and python3. ROBOT_FILES="name=F ..."
#        maps a robot folder to its robot.yaml (default: config/robots/<folder>.yaml, then the
#        table below). Runs whose reference is no accuracy reference (README: pathfinder s5t1,
#        GNSS sigma 1.5-3.3 m) are listed but left out of the medians.
set -euo pipefail
cd "$(dirname "$0")/.."
data=${1:-../shared/realdata}
out=${2:-build/real_data}
if [ ! -d "$data" ]; then
  echo "real_data_eval.sh: no real data at '$data' (the development set is ../shared/realdata;" \
       "a clone without it has nothing to evaluate): skipped"
  exit 0
fi
bin=build/bin/skidloc
[ -x "$bin" ] || { echo "real_data_eval.sh: no $bin: run scripts/build.sh first" >&2; exit 1; }
command -v python3 > /dev/null || { echo "real_data_eval.sh: needs python3" >&2; exit 1; }

robot_file() {
  local name=$1
  for kv in ${ROBOT_FILES:-}; do [ "${kv%%=*}" = "$name" ] && { echo "${kv#*=}"; return; }; done
  case $name in
    warthog) echo config/robots/warthog.yaml ;;
    husky*) echo config/robots/husky_a200.yaml ;;
    pathfinder) echo config/robots/pathfinder.yaml ;;
    *) [ -f "config/robots/$name.yaml" ] && echo "config/robots/$name.yaml" ;;
  esac
}

mkdir -p "$out"
: > "$out/runs.txt"
for robot_dir in "$data"/*/; do
  robot=$(basename "$robot_dir")
  rfile=$(robot_file "$robot")
  if [ -z "$rfile" ]; then
    echo "real_data_eval.sh: no robot file for '$robot' (ROBOT_FILES=$robot=F.yaml): skipped" >&2
    continue
  fi
  longest="" longest_s=-1
  for run_dir in "$robot_dir"*/; do
    [ -f "$run_dir/imu.csv" ] || continue
    run=$(basename "$run_dir")
    d="$out/$robot/$run"
    mkdir -p "$d"
    $bin import --quiet --json --dir "$run_dir" --robot "$rfile" --out "$d/x.rawlog" > "$d/import.json"
    gt=""; [ -f "$d/x.gt.tum" ] && gt="--gt $d/x.gt.tum"
    # shellcheck disable=SC2086
    $bin geometry --json --rawlog "$d/x.rawlog" --robot "$rfile" $gt > "$d/geometry.json"
    for v in default conventional wheel_odometry; do
      est=""
      [ $v = conventional ] && est="--estimator skidloc::ConventionalEKF"
      [ $v = wheel_odometry ] && est="--estimator skidloc::WheelOdometry"
      # shellcheck disable=SC2086
      $bin replay --quiet --no-map --rawlog "$d/x.rawlog" --robot "$rfile" $est --out "$d/$v" \
        > /dev/null
    done
    # the calibration drive: the run with the most turning (1 s windows of the gyro's)
    turns=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['effective_track_width_gyro']['windows'])" "$d/geometry.json")
    if [ "$turns" -gt "$longest_s" ]; then longest=$run; longest_s=$turns; fi
    echo "$robot $run $d $rfile" >> "$out/runs.txt"
  done
  [ -n "$longest" ] || continue
  cal="$out/$robot/calibrated.yaml"
  $bin calibrate --json --rawlog "$out/$robot/$longest/x.rawlog" --robot "$rfile" --out "$cal" \
    > "$out/$robot/calibrate.json" 2> "$out/$robot/calibrate.txt"
  echo "$longest" > "$out/$robot/calibrated_on.txt"
  while read -r r run d _; do
    [ "$r" = "$robot" ] && [ "$run" != "$longest" ] || continue
    for v in default wheel_odometry; do
      est=""; [ $v = wheel_odometry ] && est="--estimator skidloc::WheelOdometry"
      # shellcheck disable=SC2086
      $bin replay --quiet --no-map --rawlog "$d/x.rawlog" --robot "$cal" $est \
        --out "$d/calibrated_$v" > /dev/null
    done
  done < "$out/runs.txt"
done

# Metrics of every run with a reference.
while read -r robot run d _; do
  [ -f "$d/x.gt.tum" ] || continue
  for v in default conventional wheel_odometry calibrated_default calibrated_wheel_odometry; do
    [ -f "$d/$v/trajectory.tum" ] || continue
    for m in 1 10; do
      $bin eval --json --align se2 --planar --rpe-distance $m --gt "$d/x.gt.tum" \
        --est "$d/$v/trajectory.tum" > "$d/$v/eval_$m.json"
    done
  done
done < "$out/runs.txt"

python3 scripts/real_data_report.py "$out" "$data"
