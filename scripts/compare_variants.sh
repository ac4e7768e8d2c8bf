#!/usr/bin/env bash
# Compares variants of the default pipeline (config/skidloc.yaml edited by sed expressions)
# with it and with ConventionalEKF, run by run, over scenarios and seeds: for finding out what
# a change does before scripts/results.sh reports it (tune on these seeds, report on others).
#
#   bash scripts/compare_variants.sh "SCENARIOS" "SEEDS" [NAME=SED_EXPRESSION ...]
#   e.g. bash scripts/compare_variants.sh "kin_figure8 figure8" "301 302 303 304" \
#          'nocal=s/online_calibration: auto/online_calibration: false/'
#
# Prints per scenario and over all of them, for each variant: the median ATE RMSE [m], the
# median time-averaged NEES, the median run-by-run ratio of ATE to ConventionalEKF's, how many
# runs are no worse than it, and the median final wheel-radius scale of the online
# calibration (summary.json). Needs a build (scripts/build.sh), jq and python3.
# ROBOT=config/robots/jackal_like.yaml for the second robot; P=2 replays two at a time;
# KEEP=DIR keeps the rawlogs and replays there (DIR/SCENARIO/VARIANT/SEED, for `skidloc eval
# --runs`, e.g. the slide scores) and prints each variant's pooled slide precision and recall.
set -euo pipefail
# KEEP is resolved before the cd below, so a relative DIR is the caller's.
keep=${KEEP:+$(realpath -m "$KEEP")}
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { sed -n '2,16p' "$0" >&2; exit 2; }
scenarios=$1 seeds=$2
shift 2
bin=${SKIDLOC_BIN:-build/bin/skidloc}
robot=$(realpath "${ROBOT:-config/robot.yaml}")
if [ -n "$keep" ]; then
  # A used DIR would mix its old seeds into the medians and the slide scores.
  if [ -e "$keep" ] && [ -n "$(ls -A "$keep")" ]; then
    echo "compare_variants.sh: KEEP=$KEEP is not empty" >&2
    exit 2
  fi
  mkdir -p "$keep" && work=$keep
else
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi
declare -A cfg
with_robot() { sed -e "s#^robot:.*#robot: $robot#" "$@" config/skidloc.yaml; }
with_robot > "$work/default.yaml"
cfg[default]="--config $work/default.yaml"
cfg[conv]="--config $work/default.yaml --estimator skidloc::ConventionalEKF"
for v in "$@"; do
  name=${v%%=*}
  with_robot -e "${v#*=}" > "$work/$name.yaml"
  if cmp -s "$work/$name.yaml" "$work/default.yaml"; then
    echo "compare_variants.sh: variant '$name' does not change config/skidloc.yaml" >&2
    exit 2
  fi
  cfg[$name]="--config $work/$name.yaml"
done
for sc in $scenarios; do
  for k in "${!cfg[@]}"; do mkdir -p "$work/$sc/$k"; done
  for s in $seeds; do
    "$bin" sim --quiet --scenario "$sc" --seed "$s" --robot "$robot" --out "$work/$sc.$s.rawlog"
    for k in "${!cfg[@]}"; do
      d="$work/$sc/$k/$s" e="$work/$sc.$k.$s"
      echo "$bin replay --quiet --no-map --rawlog $work/$sc.$s.rawlog --out $d ${cfg[$k]}" \
        "> /dev/null 2> $e.err && rm -f $d/estimates.rawlog || { cat $e.err >&2; exit 255; }"
    done | xargs -d '\n' -n1 -P"${P:-1}" bash -c
  done
  for k in "${!cfg[@]}"; do
    "$bin" eval --json --runs "$work/$sc/$k"/* |
      jq -r --arg sc "$sc" --arg k "$k" '.runs[] | [$sc, $k, .seed, .ate_rmse, (.nees.mean // "nan")] | @tsv'
    for s in $seeds; do
      jq -r --arg sc "$sc" --arg k "$k" --arg s "$s" \
        '["ws", $sc, $k, $s, (.calibration.wheel_scale // "nan")] | @tsv' "$work/$sc/$k/$s/summary.json"
    done
  done
done > "$work/all.tsv"
if [ -n "$keep" ]; then
  for k in "${!cfg[@]}"; do
    runs=()
    for sc in $scenarios; do runs+=("$work/$sc/$k"/*); done
    "$bin" eval --json --runs "${runs[@]}" | jq -r --arg k "$k" \
      '["slides", $k, (.summary.slides.precision // "nan"), (.summary.slides.recall // "nan"),
        (.summary.slides.true_slides // 0), (.summary.slides.alerts // 0)] | @tsv'
  done >> "$work/all.tsv"
fi
python3 - "$work/all.tsv" <<'PY'
import collections, statistics as st, sys
runs, ws = collections.defaultdict(dict), collections.defaultdict(dict)
slides = {}
for line in open(sys.argv[1]):
    f = line.rstrip("\n").split("\t")
    if f[0] == "slides":
        slides[f[1]] = f[2:]
        continue
    if f[0] == "ws":
        ws[(f[1], f[3])][f[2]] = float(f[4])
    else:
        runs[(f[0], f[2])][f[1]] = (float(f[3]), float(f[4]))
variants = sorted({k for v in runs.values() for k in v})
scenarios = sorted({sc for sc, _ in runs})
for sc in scenarios + ["all"]:
    keys = [key for key in runs if sc in ("all", key[0])]
    print(f"{sc} ({len(keys)} runs)")
    for k in variants:
        ate = [runs[key][k][0] for key in keys]
        nees = [runs[key][k][1] for key in keys]
        ratio = [runs[key][k][0] / runs[key]["conv"][0] for key in keys]
        scale = [ws[key][k] for key in keys if ws[key].get(k) == ws[key].get(k)]
        print(f"  {k:12s} ATE {st.median(ate):.3f} m  NEES {st.median(nees):7.2f}  "
              f"ATE/conv {st.median(ratio):.2f}  no worse {sum(r <= 1 for r in ratio)}/{len(ratio)}"
              + (f"  wheel scale {st.median(scale):.4f}" if scale else ""))
if slides:
    print("slide alerts, pooled over every scenario and seed (precision / recall, true slides, alerts)")
    for k in variants:
        p, r, n, a = slides[k]
        if int(n) == 0 and int(a) == 0:
            print(f"  {k:12s} no slides, no alerts")
        else:
            print(f"  {k:12s} {float(p):.2f} / {float(r):.2f}  {n} slides  {a} alerts")
PY
