#!/usr/bin/env bash
# Issue 16's evaluation of the effective track width W_e (docs/equations.md, "The effective
# track width"): per robot, scenario and seed, `skidloc calibrate` on simulated data, with the
# robot's own robot.yaml as the prior; the written file's wheel odometry gain W_e/r against the
# truth's (least squares of omega_R - omega_L = (W_e/r) yaw_rate over the turning samples of
# X.truth.csv), and wheel odometry's ATE (`--estimator skidloc::WheelOdometry`) with
# robot.yaml and with the written file. Prints one row per run, then medians and 90th
# percentiles per robot and scenario as a Markdown table. Needs a build and python3.
# Usage: [ROBOTS="a.yaml b.yaml"] [SCENARIOS="..."] scripts/track_width_eval.sh [SEED...]
#        (default seeds 251 252 253; robots: config/robot.yaml, config/robots/jackal_like.yaml)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/bin/skidloc
[ $# -gt 0 ] || set -- 251 252 253
command -v python3 > /dev/null || { echo "track_width_eval.sh: needs python3" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scenarios=${SCENARIOS:-figure8 circle_sand random_mixed spiral kin_figure8 kin_random kin_strip mm_geometry mm_encoders}
for robot in ${ROBOTS:-config/robot.yaml config/robots/jackal_like.yaml}; do
  tag=$(basename "$robot" .yaml)
  for sc in $scenarios; do
    for seed in "$@"; do
      d="$tmp/$tag.$sc.$seed"; mkdir -p "$d"
      $bin sim --quiet --scenario "$sc" --seed "$seed" --robot "$robot" --out "$d/x.rawlog"
      $bin calibrate --json --rawlog "$d/x.rawlog" --robot "$robot" --out "$d/cal.yaml" \
        > "$d/cal.json" 2> /dev/null
      for v in plain cal; do
        f=$robot; [ $v = cal ] && f=$d/cal.yaml
        $bin replay --quiet --no-map --rawlog "$d/x.rawlog" --robot "$f" \
          --estimator skidloc::WheelOdometry --out "$d/$v" > /dev/null 2>&1
      done
      $bin eval --json --gt "$d/x.gt.tum" --est "$d/plain/trajectory.tum" "$d/cal/trajectory.tum" \
        > "$d/eval.json"
      echo "$tag $sc $seed $d"
    done
  done
done > "$tmp/runs.txt"
python3 - "$tmp/runs.txt" <<'PY'
import csv, json, re, statistics as st, sys

def quantile(v, q):
    v = sorted(v)
    x = q * (len(v) - 1)
    i = int(x)
    return v[i] if i + 1 >= len(v) else v[i] + (x - i) * (v[i + 1] - v[i])

def number(text, key):
    m = re.search(r"^%s: *([-0-9.e]+)" % key, text, re.M)
    return float(m.group(1)) if m else None

rows = {}
print("%-11s %-13s %4s  %8s %8s %7s %6s  %8s %8s" % ("robot", "scenario", "seed", "true W/r", "cal W/r",
      "err%", "sd%", "ATE r.y", "ATE cal"))
for line in open(sys.argv[1]):
    tag, sc, seed, d = line.split()
    truth = list(csv.DictReader(open(d + "/x.truth.csv")))
    num = den = 0.0
    for t in truth:
        w = float(t["yaw_rate"])
        if abs(w) > 0.3:
            num += (float(t["omega_r"]) - float(t["omega_l"])) * w
            den += w * w
    j = json.load(open(d + "/cal.json"))
    text = open(d + "/cal.yaml").read()
    r_cal = number(text, "wheel_radius")
    tw = j["effective_track_width"]
    ates = [e["ate"]["rmse"] for e in json.load(open(d + "/eval.json"))["estimates"]]
    true_gain = num / den
    cal_gain = tw["value"] / r_cal
    err = 100 * (cal_gain / true_gain - 1)
    sd = 100 * tw["std"] / tw["value"]
    print("%-11s %-13s %4s  %8.3f %8.3f %+7.1f %6.1f  %8.3f %8.3f" % (tag, sc, seed, true_gain, cal_gain, err,
          sd, ates[0], ates[1]))
    rows.setdefault((tag, sc), []).append((abs(err), sd, abs(err) <= 3 * sd, ates[0], ates[1],
                                           tw["observable"]))
print()
print("| robot | scenario | runs | W_e/r error: median / p90 | its sigma, median | error within 3 sigma | "
      "wheel odometry ATE [m], robot.yaml → calibrated: median / p90 |")
print("|---|---|---:|---:|---:|---:|---:|")
for (tag, sc), v in rows.items():
    e = [x[0] for x in v]; s = [x[1] for x in v]
    a0 = [x[3] for x in v]; a1 = [x[4] for x in v]
    print("| %s | %s | %d | %.1f / %.1f %% | %.1f %% | %d of %d | %.3f / %.3f → %.3f / %.3f |" % (
        tag, sc, len(v), st.median(e), quantile(e, 0.9), st.median(s), sum(x[2] for x in v), len(v),
        st.median(a0), quantile(a0, 0.9), st.median(a1), quantile(a1, 0.9)))
PY
