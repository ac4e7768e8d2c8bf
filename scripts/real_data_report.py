#!/usr/bin/env python3
"""The tables of scripts/real_data_eval.sh from its output folder (standard library only).

Per run: SE(2)-aligned ATE RMSE of the default filter, ConventionalEKF, WheelOdometry and the
calibrated configuration (default and WheelOdometry with the robot file `skidloc calibrate`
wrote from another run), RPE over 1 m and 10 m and the final drift of the default, the ratio of
the default's ATE to ConventionalEKF's, the effective track width learned online (its final
value, and how long it took to come within 10 % of it), written by calibrate, and implied by
the gyro and by the reference. Then the medians per robot. Writes OUT/real_data.json.
"""
import csv
import json
import os
import statistics
import sys

VARIANTS = ["default", "conventional", "wheel_odometry", "calibrated_default",
            "calibrated_wheel_odometry"]


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def median(values):
    v = [x for x in values if x is not None]
    return statistics.median(v) if v else None


def weak_reference(run_dir_meta, run):
    """A run the data's README calls no accuracy reference (GNSS that is not RTK)."""
    meta = load(run_dir_meta) or {}
    return any(c.startswith(run + ":") and "not RTK" in c for c in meta.get("caveats", []))


def online_track_width(states_csv, min_yaw_rate=0.3, band=0.10):
    """Final online W_e, the W_e after 60 s of turning, and the turning time [s] after which it
    stays within `band` of its final value."""
    try:
        rows = list(csv.DictReader(open(states_csv)))
    except OSError:
        return None
    if not rows or "effective_track_width" not in rows[0]:
        return None
    t = [float(r["t"]) for r in rows]
    w = [float(r["effective_track_width"]) for r in rows]
    yr = [float(r["yaw_rate"]) for r in rows]
    final = w[-1]
    if final != final:  # NaN: not learned
        return None
    turning, at60, settled = 0.0, None, 0.0
    for i in range(1, len(rows)):
        if abs(yr[i]) >= min_yaw_rate:
            turning += t[i] - t[i - 1]
        if at60 is None and turning >= 60:
            at60 = w[i]
        if abs(w[i] - final) > band * abs(final):
            settled = turning
    return {"final": final, "at_60s_turning": at60, "turning_s": turning,
            "within_10pct_after_turning_s": settled}


def run_metrics(robot, run, d, data_dir):
    r = {"robot": robot, "run": run}
    imp = load(os.path.join(d, "import.json")) or {}
    r["imu_hz"] = imp.get("imu", {}).get("rate_hz")
    r["wheel_hz"] = imp.get("wheels", {}).get("rate_hz")
    r["sample_and_hold_dropped"] = sum(imp.get(s, {}).get("dropped", {}).get("repeats", 0)
                                       for s in ("imu", "wheels"))
    geo = load(os.path.join(d, "geometry.json")) or {}
    gyro = geo.get("effective_track_width_gyro", {})
    # a run that turns for fewer than 5 one-second windows tells no W_e
    r["track_width_gyro"] = gyro.get("value") if gyro.get("windows", 0) >= 5 else None
    r["track_width_reference"] = geo.get("effective_track_width_reference", {}).get("value")
    r["wheel_radius_reference"] = geo.get("effective_wheel_radius_reference", {}).get("value")
    r["online"] = online_track_width(os.path.join(d, "default", "states.csv"))
    r["has_reference"] = os.path.exists(os.path.join(d, "x.gt.tum"))
    r["weak_reference"] = weak_reference(os.path.join(data_dir, robot, run, "robot.json"), run)
    for v in VARIANTS:
        e1 = load(os.path.join(d, v, "eval_1.json"))
        e10 = load(os.path.join(d, v, "eval_10.json"))
        if not e1:
            continue
        e = e1["estimates"][0]
        r[v] = {"ate": e["ate"]["rmse"], "rpe_1m": e["rpe"]["rmse"],
                "rpe_10m": e10["estimates"][0]["rpe"]["rmse"] if e10 else None,
                "drift_percent": e["final_drift_percent"], "path_m": e["path_length"]}
    if "default" in r and "conventional" in r:
        r["ratio_to_conventional"] = r["default"]["ate"] / r["conventional"]["ate"]
    return r


def fmt(x, f="%.2f"):
    return "—" if x is None else f % x


def main(out, data_dir):
    rows = []
    for line in open(os.path.join(out, "runs.txt")):
        robot, run, d, _ = line.split()
        rows.append(run_metrics(robot, run, d, data_dir))
    calib = {}
    for robot in sorted({r["robot"] for r in rows}):
        c = load(os.path.join(out, robot, "calibrate.json")) or {}
        on = open(os.path.join(out, robot, "calibrated_on.txt")).read().strip() \
            if os.path.exists(os.path.join(out, robot, "calibrated_on.txt")) else None
        calib[robot] = {"calibrated_on": on, "result": c}

    print("| robot | run | ATE default [m] | ConventionalEKF | WheelOdometry | calibrated default "
          "| calibrated WheelOdometry | default/Conv. | RPE 1 m | RPE 10 m | drift % | W_e online "
          "(10 % after s of turning) | W_e gyro | W_e reference | r_e reference |")
    print("|" + "---|" * 15)
    for r in rows:
        if not r["has_reference"]:
            continue
        g = lambda v, k="ate": r.get(v, {}).get(k)
        on = r["online"] or {}
        print("| %s | %s%s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s (%s) | %s | %s | %s |" % (
            r["robot"], r["run"], " (weak reference)" if r["weak_reference"] else "",
            fmt(g("default")), fmt(g("conventional")), fmt(g("wheel_odometry")),
            fmt(g("calibrated_default")), fmt(g("calibrated_wheel_odometry")),
            fmt(r.get("ratio_to_conventional")), fmt(g("default", "rpe_1m")),
            fmt(g("default", "rpe_10m")), fmt(g("default", "drift_percent")),
            fmt(on.get("final")), fmt(on.get("within_10pct_after_turning_s"), "%.0f"),
            fmt(r["track_width_gyro"]), fmt(r["track_width_reference"]),
            fmt(r["wheel_radius_reference"], "%.3f")))

    summary = {}
    print("\nMedians over the runs with an accuracy reference (weak references left out):\n")
    print("| robot | runs | ATE default | ConventionalEKF | WheelOdometry | calibrated default | "
          "calibrated WheelOdometry | default/Conv. | default <= 0.5 Conv. | RPE 1 m | RPE 10 m "
          "| drift % | W_e calibrated | W_e gyro | W_e online |")
    print("|" + "---|" * 15)
    for robot in sorted({r["robot"] for r in rows}):
        rs = [r for r in rows if r["robot"] == robot and r["has_reference"]
              and not r["weak_reference"] and "default" in r]
        cal = calib[robot]["result"].get("effective_track_width", {})
        s = {"runs": len(rs)}
        for v in VARIANTS:
            s[v] = {k: median([r.get(v, {}).get(k) for r in rs])
                    for k in ("ate", "rpe_1m", "rpe_10m", "drift_percent")}
        s["ratio_to_conventional"] = median([r.get("ratio_to_conventional") for r in rs])
        s["share_at_most_half_conventional"] = (
            sum(1 for r in rs if r.get("ratio_to_conventional", 9) <= 0.5) / len(rs)) if rs else None
        s["track_width_gyro"] = median([r["track_width_gyro"] for r in rows if r["robot"] == robot])
        s["track_width_online"] = median([(r["online"] or {}).get("final") for r in rows
                                          if r["robot"] == robot])
        s["track_width_calibrated"] = cal.get("value") if cal.get("observable") else None
        # the calibrated W_e against what each other run's gyro and wheels give
        others = [r["track_width_gyro"] for r in rows if r["robot"] == robot
                  and r["run"] != calib[robot]["calibrated_on"] and r["track_width_gyro"]]
        s["calibrated_vs_gyro_percent"] = (
            [100 * (s["track_width_calibrated"] / w - 1) for w in others]
            if s["track_width_calibrated"] else [])
        s["calibrated_on"] = calib[robot]["calibrated_on"]
        s["calibration"] = calib[robot]["result"]
        summary[robot] = s
        if not rs:
            print("| %s | 0 (no reference) | | | | | | | | | | | %s | %s | %s |" % (
                robot, fmt(s["track_width_calibrated"]), fmt(s["track_width_gyro"]),
                fmt(s["track_width_online"])))
            continue
        print("| %s | %d | %s | %s | %s | %s | %s | %s | %.0f %% | %s | %s | %s | %s | %s | %s |" % (
            robot, len(rs), fmt(s["default"]["ate"]), fmt(s["conventional"]["ate"]),
            fmt(s["wheel_odometry"]["ate"]), fmt(s["calibrated_default"]["ate"]),
            fmt(s["calibrated_wheel_odometry"]["ate"]), fmt(s["ratio_to_conventional"]),
            100 * s["share_at_most_half_conventional"], fmt(s["default"]["rpe_1m"]),
            fmt(s["default"]["rpe_10m"]), fmt(s["default"]["drift_percent"]),
            fmt(s["track_width_calibrated"]), fmt(s["track_width_gyro"]),
            fmt(s["track_width_online"])))
    print("\nCalibration (skidloc calibrate on one run per robot):\n")
    for robot, s in summary.items():
        c = s["calibration"]
        parts = []
        for k in ("effective_track_width", "wheel_scale", "s0", "s1"):
            if k in c:
                parts.append("%s %.4g (sigma %.2g, %s)" % (
                    k, c[k]["value"], c[k]["std"],
                    "observable" if c[k]["observable"] else "kept: not observable"))
        errs = s["calibrated_vs_gyro_percent"]
        print("- %s, on %s: %s; W_e against the other runs' gyro: %s" % (
            robot, s["calibrated_on"], "; ".join(parts),
            ", ".join("%+.1f %%" % e for e in errs) if errs else
            ("no other run turns enough to tell" if s["track_width_calibrated"] else
             "no W_e written")))
    with open(os.path.join(out, "real_data.json"), "w") as f:
        json.dump({"runs": rows, "robots": summary}, f, indent=2)
    print("\n(written to %s)" % os.path.join(out, "real_data.json"))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
