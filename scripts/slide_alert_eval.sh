#!/usr/bin/env bash
# Issue 33's statistics of the slide alerts, by kind (docs/results.md, "Slide alerts by kind"):
#   - simulated families, per robot and seed: `skidloc sim`, `replay --no-map` (the default
#     pipeline), `eval --slides X.slides.json --alerts` against the simulator's true slides;
#   - real runs (../shared/realdata, when present): every run with a reference labelled by
#     `skidloc label-slides`, replayed and scored the same way; runs without one (the Husky's)
#     give the slide alerts per minute of driving.
# Prints per family and robot, for the `slide` kind alone (and for every alert): slides, pooled
# precision and recall, the recall of the true slides a label-slides label overlaps (the ones the
# body's motion shows), median and 90th-percentile latency of the detected ones, false alarms
# per minute; for each real run with a reference, how much its IMU sees of the reference's
# lateral velocity changes (scripts/slide_observability.py). Needs a build and python3.
# Usage: scripts/slide_alert_eval.sh [--monitor "KEY: VALUE, ..."] [--seeds "401 402 ..."]
#          [--robots "config/robot.yaml ..."] [--families "tyre kin mm"] [--no-real] [REALDATA]
#   (defaults: seeds 401-410, both simulated robots, all families, ../shared/realdata)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${SKIDLOC_BIN:-build/bin/skidloc}  # SKIDLOC_BIN: another build or an installed one
monitor="" seeds="401 402 403 404 405 406 407 408 409 410"
robots="config/robot.yaml config/robots/jackal_like.yaml" families="tyre kin mm" real=1
while [ $# -gt 0 ]; do
  case "$1" in
    --monitor) monitor="$2"; shift 2 ;;
    --seeds) seeds="$2"; shift 2 ;;
    --robots) robots="$2"; shift 2 ;;
    --families) families="$2"; shift 2 ;;
    --no-real) real=0; shift ;;
    -*) echo "slide_alert_eval.sh: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
data=${1:-../shared/realdata}
[ -x "$bin" ] || { echo "slide_alert_eval.sh: no $bin: run scripts/build.sh first" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The default pipeline with some monitor keys replaced: KEY: VALUE entries of --monitor.
pipeline() {  # pipeline ROBOT_FILE OUT_YAML
  cp config/skidloc.yaml "$2"
  sed -i "s|^robot: robot.yaml|robot: $(realpath "$1")|" "$2"
  IFS=',' read -ra kv <<< "$monitor"
  for x in "${kv[@]}"; do
    [ -n "$x" ] || continue
    key=$(echo "${x%%:*}" | xargs) val=$(echo "${x#*:}" | xargs)
    if grep -q "^  $key:" "$2"; then sed -i "s|^  $key:[^#]*|  $key: $val |" "$2"
    else sed -i "s|^monitor: *\(#.*\)\{0,1\}$|&\n  $key: $val|" "$2"; fi
  done
}

family_scenarios() {
  case $1 in
    tyre) echo "circle_sand random_mixed spiral figure8 straight" ;;
    kin) echo "kin_strip kin_random kin_figure8" ;;
    mm) echo "mm_encoders mm_geometry mm_imu mm_nostill" ;;
  esac
}

: > "$tmp/runs.txt"
for robot in $robots; do
  tag=$(basename "$robot" .yaml)
  pipeline "$robot" "$tmp/$tag.yaml"
  for fam in $families; do
    for sc in $(family_scenarios "$fam"); do
      for seed in $seeds; do
        d="$tmp/$tag.$sc.$seed"; mkdir -p "$d"
        $bin sim --quiet --scenario "$sc" --seed "$seed" --robot "$robot" --out "$d/x.rawlog"
        $bin replay --quiet --no-map --rawlog "$d/x.rawlog" --config "$tmp/$tag.yaml" \
          --out "$d/out" > /dev/null 2>&1
        $bin eval --json --gt "$d/x.gt.tum" --est "$d/out/trajectory.tum" \
          --slides "$d/x.slides.json" --alerts "$d/out/alerts.jsonl" > "$d/eval.json"
        # the labeller against the simulator's true slides
        $bin label-slides --quiet --gt "$d/x.gt.tum" --rawlog "$d/x.rawlog" --robot "$robot" \
          --out "$d/x.labels.json"
        rm -f "$d/x.rawlog" "$d/out/estimates.rawlog" "$d/out/states.csv"
        echo "$fam $tag $sc $seed $d/eval.json $d/x.slides.json $d/x.labels.json" >> "$tmp/runs.txt"
      done
    done
  done
done

if [ "$real" = 1 ] && [ -d "$data" ]; then
  for robot_dir in "$data"/*/; do
    name=$(basename "$robot_dir")
    case $name in
      warthog) rfile=config/robots/warthog.yaml ;;
      husky*) rfile=config/robots/husky_a200.yaml ;;
      pathfinder) continue ;;  # a GNSS reference of metres: no slide labels
      *) continue ;;
    esac
    pipeline "$rfile" "$tmp/$name.yaml"
    for run_dir in "$robot_dir"*/; do
      [ -f "$run_dir/imu.csv" ] || continue
      run=$(basename "$run_dir") d="$tmp/real.$name.$run"; mkdir -p "$d"
      $bin import --quiet --dir "$run_dir" --robot "$rfile" --out "$d/x.rawlog"
      $bin replay --quiet --no-map --rawlog "$d/x.rawlog" --config "$tmp/$name.yaml" \
        --out "$d/out" > /dev/null 2>&1
      if [ -f "$d/x.gt.tum" ]; then
        $bin label-slides --quiet --gt "$d/x.gt.tum" --rawlog "$d/x.rawlog" --robot "$rfile" \
          --out "$d/x.slides.json"
        # what the run's IMU says of the labelled lateral velocity changes
        python3 scripts/slide_observability.py "$run_dir/imu.csv" "$d/x.gt.tum" \
          "$d/x.slides.json" --name "$name/$run" >> "$tmp/observability.jsonl" ||
          echo "slide_alert_eval.sh: $name/$run: no observability row (see the line above)" >&2
        $bin eval --json --gt "$d/x.gt.tum" --est "$d/out/trajectory.tum" \
          --slides "$d/x.slides.json" --alerts "$d/out/alerts.jsonl" > "$d/eval.json"
        echo "real $name $run 0 $d/eval.json" >> "$tmp/runs.txt"
      else
        echo "real_unlabelled $name $run 0 $d/out/summary.json" >> "$tmp/runs.txt"
      fi
    done
  done
elif [ "$real" = 1 ]; then
  echo "slide_alert_eval.sh: no real data at '$data': real runs skipped" >&2
fi

python3 - "$tmp/runs.txt" <<'PY'
import collections, json, os, sys

def quantile(v, q):
    v = sorted(v)
    if not v:
        return None
    x = q * (len(v) - 1)
    i = int(x)
    return v[i] if i + 1 >= len(v) else v[i] + (x - i) * (v[i + 1] - v[i])

groups = collections.OrderedDict()
quiet = collections.OrderedDict()
agree = collections.OrderedDict()
visible = {}
def overlap(a, b):
    return a["start"] <= b["end"] and b["start"] <= a["end"]
for line in open(sys.argv[1]):
    fam, robot, sc, seed, path, *labels = line.split()
    if labels:
        truth = json.load(open(labels[0]))["intervals"]
        lab = json.load(open(labels[1]))["intervals"]
        a = agree.setdefault((fam, robot), [0, 0, 0, 0])
        a[0] += len(truth); a[1] += sum(any(overlap(t, l) for l in lab) for t in truth)
        a[2] += len(lab); a[3] += sum(any(overlap(l, t) for t in truth) for l in lab)
    j = json.load(open(path))
    if fam == "real_unlabelled":
        n = j.get("alerts_by_kind", {}).get("slide", 0)
        quiet.setdefault(robot, []).append((n, j.get("duration", 0.0)))
        continue
    groups.setdefault((fam, robot), []).append((sc, seed, j))
    if labels:
        # The true slides the body shows (a label of the reference's motion overlaps them),
        # and which of those an alert of each kind overlaps: a detector that watches the
        # body's motion can only find these.
        events = [json.loads(l) for l in open(os.path.join(os.path.dirname(path), "out",
                                                            "alerts.jsonl"))]
        # as eval reads them: the ended events, and one that never ended ends at its start
        alerts = [a for a in events if a["event"] == "end"]
        ended = {(a["cause"], a["start"]) for a in alerts}
        alerts += [dict(a, end=a["start"]) for a in events
                   if a["event"] == "start" and (a["cause"], a["start"]) not in ended]
        shown = [t for t in truth if any(overlap(t, l) for l in lab)]
        for key in ("slide", "all"):
            v = visible.setdefault((fam, robot, key), [0, 0])
            v[0] += len(shown)
            v[1] += sum(any(overlap(t, a) for a in alerts if key == "all" or a.get("kind") == key)
                        for t in shown)

def pooled(runs, key):
    t = d = a = m = 0
    lat, fa_alerts, quiet_min = [], 0, 0.0
    for sc, seed, j in runs:
        s = j["slides_by_kind"][key] if key != "all" else j["slides"]
        t += s["true_slides"]; d += s["detected"]; a += s["alerts"]
        m += round(s["precision"] * s["alerts"]) if s["alerts"] else 0
        lat += s["latencies"]
        if s["false_alarms_per_minute"] > 0:
            fa = s["alerts"] - round(s["precision"] * s["alerts"])
            fa_alerts += fa
            quiet_min += fa / s["false_alarms_per_minute"]
        else:
            quiet_min += 0  # a run without false alarms adds its quiet time below
    return t, d, a, m, lat, fa_alerts

print("| family | robot | kind | runs | slides | precision | recall | recall of the slides the body shows | latency median / p90 [s] | false alarms / min |")
print("|---|---|---|---|---|---|---|---|---|---|")
for (fam, robot), runs in groups.items():
    for key in ("slide", "all"):
        t, d, a, m, lat, _ = pooled(runs, key)
        fam_minutes = 0.0
        fa = 0
        for sc, seed, j in runs:
            s = j["slides_by_kind"][key] if key != "all" else j["slides"]
            f = s["alerts"] - round(s["precision"] * s["alerts"])
            fa += f
            fam_minutes += (f / s["false_alarms_per_minute"]) if s["false_alarms_per_minute"] > 0 else 0.0
        rate = [s["false_alarms_per_minute"] for s in ((j["slides_by_kind"][key] if key != "all" else j["slides"]) for _, _, j in runs)]
        v = visible.get((fam, robot, key))
        print("| %s | %s | %s | %d | %d | %s | %s | %s | %s / %s | %.2f (median %.2f) |" % (
            fam, robot, key, len(runs), t,
            "%.2f" % (m / a) if a else "—", "%.2f" % (d / t) if t else "—",
            "%.2f (%d of %d)" % (v[1] / v[0], v[1], v[0]) if v and v[0] else "—",
            "%.2f" % quantile(lat, 0.5) if lat else "—", "%.2f" % quantile(lat, 0.9) if lat else "—",
            sum(rate) / len(rate), quantile(rate, 0.5)))
for robot, v in quiet.items():
    n = sum(x for x, _ in v); minutes = sum(dd for _, dd in v) / 60
    print("| real, no reference | %s | slide | %d | — | — | — | — | — | %.2f (%d alerts in %.1f min) |" % (
        robot, len(v), n / minutes if minutes else 0, n, minutes))
print()
print("Labeller (`skidloc label-slides`) against the simulator's true slides:")
print()
print("| family | robot | true slides | found by a label | labels | on a true slide |")
print("|---|---|---|---|---|---|")
for (fam, robot), a in agree.items():
    print("| %s | %s | %d | %d (%.2f) | %d | %d (%.2f) |" % (fam, robot, a[0], a[1],
          a[1] / a[0] if a[0] else 1, a[2], a[3], a[3] / a[2] if a[2] else 1))
print()
PY

if [ -s "$tmp/observability.jsonl" ]; then
  python3 - "$tmp/observability.jsonl" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
print("What the IMU says of the reference's lateral velocity changes over %.1f s"
      " (scripts/slide_observability.py):" % rows[0]["window_s"])
print()
print("| run | IMU [Hz] | reference stamps moved by [s] | windows | corr | IMU integral std [m/s] | reference dv std [m/s] | dv in slides, median [m/s] |")
print("|---|---|---|---|---|---|---|---|")
for r in rows:
    print("| %s | %.0f | %+.2f | %d | %.2f | %.3f | %.3f | %s |" % (r["run"], r["imu_hz"], r.get("time_offset", 0.0), r["windows"], r["corr"],
          r["imu_std"], r["ref_std"], "%.3f" % r["slide_dv_median"] if r["slide_dv_median"] is not None else "—"))
print()
PY
fi
