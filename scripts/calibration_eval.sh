#!/usr/bin/env bash
# Issue 16's evaluation of the online calibration: each robot starts from the paper's Ŝ(γ)
# (its robot.yaml without `s_model`), on simulated data it was not tuned on; prints per run
# the calibrated S at the run's median |γ| against the truth's, when it came within 10 % and
# stayed, and the ATE against a run that knows the truth-fitted law. Needs a build.
# Usage: [ROBOTS="a.yaml b.yaml"] scripts/calibration_eval.sh [SEED...]   (default 201 202 203;
# robots: config/robot.yaml and config/robots/jackal_like.yaml)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/bin/skidloc
[ $# -gt 0 ] || set -- 201 202 203
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
command -v python3 > /dev/null || { echo "calibration_eval.sh: needs python3" >&2; exit 1; }

strip_s_model() { awk '/^s_model:/ { skip = 1; next } skip && /^[^ #]/ { skip = 0 } !skip' "$1"; }

printf '%-9s %-13s %4s  %9s %9s %9s  %12s  %8s %8s %8s\n' robot scenario seed "S_true" \
  "S_cal" "err%" "within10%@" "ATE_cal" "ATE_true" "ATE_off"
for robot in ${ROBOTS:-config/robot.yaml config/robots/jackal_like.yaml}; do
  tag=$(basename "$robot" .yaml)
  strip_s_model "$robot" > "$tmp/$tag.nofit.yaml"
  for sc in calibration figure8 random_mixed kin_figure8 kin_random mm_geometry straight; do
    for seed in "$@"; do
      d="$tmp/$tag.$sc.$seed"; mkdir -p "$d"
      $bin sim --quiet --scenario "$sc" --seed "$seed" --robot "$robot" --out "$d/x.rawlog"
      # Self-calibrated from the paper's law; knowing the truth-fitted law; no calibration.
      $bin replay --quiet --no-map --rawlog "$d/x.rawlog" --robot "$tmp/$tag.nofit.yaml" --out "$d/cal" 2> /dev/null
      $bin replay --quiet --no-map --rawlog "$d/x.rawlog" --robot "$robot" --out "$d/true" 2> /dev/null
      sed -e "s|^robot: robot.yaml|robot: $tmp/$tag.nofit.yaml|" \
          -e 's/^    online_calibration: auto /    online_calibration: false/' config/skidloc.yaml > "$d/off.yaml"
      $bin replay --quiet --no-map --rawlog "$d/x.rawlog" --config "$d/off.yaml" --out "$d/off" 2> /dev/null
      ate() { $bin eval --json --gt "$d/x.gt.tum" --est "$d/$1/trajectory.tum" | python3 -c \
        'import json,sys; print("%.3f" % json.load(sys.stdin)["estimates"][0]["ate"]["rmse"])'; }
      # The truth's S: the fitted law of robot.yaml for the dynamics, the ICR offset (its
      # truth.csv S column, median) for the kinematic model.
      python3 - "$d" "$robot" "$sc" "$tag" "$seed" "$(ate cal)" "$(ate true)" "$(ate off)" <<'PY'
import csv, math, sys, statistics, re
d, robot, sc, tag, seed, a_cal, a_true, a_off = sys.argv[1:]
rows = list(csv.DictReader(open(d + "/cal/states.csv")))
truth = list(csv.DictReader(open(d + "/x.truth.csv")))
g = [abs(float(r["gamma"])) for r in rows if r["gamma"] not in ("nan", "") and abs(float(r["yaw_rate"])) > 0.3]
if not g:
    print("%-9s %-13s %4s  %9s (no turning: the prior is kept)  %8s %8s %8s" % (tag, sc, seed, "-", a_cal, a_true, a_off)); sys.exit()
gm = statistics.median(g)
if sc.startswith("kin_"):
    S_true = statistics.median([float(t["S"]) for t in truth if t["S"] not in ("nan", "") and t["sliding"] == "0"])
else:
    txt = open(robot).read()
    a1, a2, a3 = (float(re.search(r"^  %s: *([-0-9.e]+)" % k, txt, re.M).group(1)) for k in ("a1", "a2", "a3"))
    S_true = a1 / (a2 * gm + a3)
def S_at(r):
    s0, s1 = float(r["s0"]), float(r["s1"])
    return 1 / ((1 - gm) / s0 + gm / s1)
t0 = float(rows[0]["t"]); S_cal = S_at(rows[-1]); within = None
for r in rows:
    ok = abs(S_at(r) - S_true) <= 0.1 * S_true
    if ok and within is None: within = float(r["t"]) - t0
    if not ok: within = None
print("%-9s %-13s %4s  %8.2fcm %8.2fcm %8.1f%%  %11s  %8s %8s %8s" % (tag, sc, seed, 100 * S_true, 100 * S_cal,
      100 * (S_cal - S_true) / S_true, ("%.1f s" % within) if within is not None else "never", a_cal, a_true, a_off))
PY
    done
  done
done
