#!/usr/bin/env bash
# The IMU-mounting-pitch option against the default, per scenario: the median ATE RMSE [m] over
# seeds in 3-D and of x, y alone, both at the ground truth's times, for config/skidloc.yaml and
# for it with `imu_pitch_std: 0.035` (docs/results.md, "The IMU's mounting pitch").
#
#   bash scripts/imu_pitch_eval.sh ROBOT "SCENARIOS" "SEEDS"
#   e.g. bash scripts/imu_pitch_eval.sh config/robot.yaml "figure8 mm_imu" "301 302 303 304"
#
# Needs a build (scripts/build.sh) and python3; two replays at a time.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -eq 3 ] || { sed -n '2,9p' "$0" >&2; exit 2; }
robot=$(realpath "$1") scenarios=$2 seeds=$3
bin=${SKIDLOC_BIN:-build/bin/skidloc}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed -e "s#^robot:.*#robot: $robot#" config/skidloc.yaml > "$work/default.yaml"
sed -e 's/^    imu_pitch_std: 0.0 /    imu_pitch_std: 0.035 /' "$work/default.yaml" > "$work/pitch.yaml"
if cmp -s "$work/default.yaml" "$work/pitch.yaml"; then
  echo "imu_pitch_eval.sh: config/skidloc.yaml has no 'imu_pitch_std: 0.0' line to change" >&2
  exit 2
fi
for sc in $scenarios; do
  for s in $seeds; do
    "$bin" sim --quiet --scenario "$sc" --seed "$s" --robot "$robot" --out "$work/$sc.$s.rawlog"
    for c in default pitch; do
      echo "$bin replay --quiet --no-map --rawlog $work/$sc.$s.rawlog --out $work/$sc.$c.$s" \
        "--config $work/$c.yaml > /dev/null 2> $work/$sc.$c.$s.err || { cat $work/$sc.$c.$s.err >&2; exit 255; }"
    done
  done | xargs -d '\n' -n1 -P2 bash -c
done
python3 - "$work" "$scenarios" "$seeds" <<'PY'
import bisect, math, statistics as st, sys
work, scenarios, seeds = sys.argv[1], sys.argv[2].split(), sys.argv[3].split()
def tum(path):
    return [[float(x) for x in l.split()] for l in open(path) if l.strip() and not l.startswith("#")]
def ate(gt, est):
    """3-D and horizontal RMSE at the estimate's times that the ground truth has (20 ms)."""
    times = [g[0] for g in gt]
    s2 = s3 = 0.0
    n = 0
    for r in est:
        i = bisect.bisect_left(times, r[0] - 1e-6)
        if i == len(gt) or abs(gt[i][0] - r[0]) > 0.02:
            continue
        g = gt[i]
        d2 = (r[1] - g[1]) ** 2 + (r[2] - g[2]) ** 2
        s2, s3, n = s2 + d2, s3 + d2 + (r[3] - g[3]) ** 2, n + 1
    if n == 0:
        sys.exit("imu_pitch_eval.sh: no estimate at the ground truth's times")
    return math.sqrt(s3 / n), math.sqrt(s2 / n)
print("scenario      default 3-D  pitch 3-D  default horizontal  pitch horizontal")
for sc in scenarios:
    med = {}
    for c in ("default", "pitch"):
        v = [ate(tum(f"{work}/{sc}.{s}.gt.tum"), tum(f"{work}/{sc}.{c}.{s}/trajectory.tum")) for s in seeds]
        med[c] = (st.median(x[0] for x in v), st.median(x[1] for x in v))
    print(f"{sc:13s} {med['default'][0]:11.3f} {med['pitch'][0]:10.3f} {med['default'][1]:19.3f} {med['pitch'][1]:17.3f}")
PY
