#!/usr/bin/env python3
"""How much a run's IMU says about the lateral slides its reference shows (issue 33).

A slide labelled by `skidloc label-slides` is a change of the body's lateral velocity v_y
that the kinematics do not explain. The only sensor that sees v_y change is the
accelerometer: over a window T, the integral of a_y - yaw_rate * v_x is the change of v_y
(v_y' = a_y - yaw_rate * v_x in the turning body frame, docs/equations.md). This script
compares that integral, with the reference's own forward speed (the best case: a filter only
has its estimate), against the change of v_y the reference shows over the same windows:

  - corr: their correlation over every window while the robot moves (1: the IMU sees every
    change; 0: it sees none);
  - imu_std: the spread of the integral, i.e. the accelerometer's noise over T [m/s];
  - ref_std: the spread of the reference's v_y changes [m/s];
  - slide_dv_median: the median |change of v_y| over windows that end in a labelled slide.

A detector cannot find slides whose v_y change is below imu_std when corr is near 0,
whatever its thresholds. A slowly varying part of a_y (gravity through roll on a slope, a
mounting tilt) is taken out with a centred 5 s mean first.

Usage: slide_observability.py IMU.csv X.gt.tum X.slides.json [--window S] [--name NAME]
  IMU.csv in the columns of ../shared/realdata/README.md (t, gx, gy, gz, ax, ay, az; s, rad/s,
  m/s^2, FLU). The reference's stamps are moved by the slides file's `time_offset` (the
  labeller's estimate of its latency) first. Prints one JSON line. Pure Python, no numpy.
"""
import argparse
import bisect
import csv
import json
import math
import statistics
import sys


def fail(msg):
    sys.exit(f"slide_observability.py: {msg}")


def read_imu(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        fail(f"{path}: no IMU rows")
    try:
        return ([float(r["t"]) for r in rows], [float(r["gz"]) for r in rows],
                [float(r["ay"]) for r in rows])
    except (KeyError, ValueError, TypeError) as e:
        fail(f"{path}: column t, gz or ay missing or not a number ({e!r})")


def read_tum(path):
    t, x, y, yaw = [], [], [], []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            if not line.strip() or line.startswith("#"):
                continue
            v = line.split()
            try:
                tt, px, py, _pz, qx, qy, qz, qw = map(float, v)
            except ValueError:
                fail(f"{path}:{n}: a TUM line has 8 numbers")
            t.append(tt), x.append(px), y.append(py)
            yaw.append(math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz)))
    if len(t) < 4:
        fail(f"{path}: fewer than 4 poses")
    for i in range(1, len(yaw)):  # unwrap
        while yaw[i] - yaw[i - 1] > math.pi:
            yaw[i] -= 2 * math.pi
        while yaw[i] - yaw[i - 1] < -math.pi:
            yaw[i] += 2 * math.pi
    return t, x, y, yaw


def moving_mean(v, k):
    """Centred mean over k samples (fewer at the ends)."""
    h = k // 2
    pre = [0.0]
    for a in v:
        pre.append(pre[-1] + a)
    out = []
    for i in range(len(v)):
        lo, hi = max(0, i - h), min(len(v), i + h + 1)
        out.append((pre[hi] - pre[lo]) / (hi - lo))
    return out


def gradient(v, t):
    n = len(v)
    g = [0.0] * n
    for i in range(n):
        lo, hi = max(0, i - 1), min(n - 1, i + 1)
        g[i] = (v[hi] - v[lo]) / (t[hi] - t[lo]) if t[hi] > t[lo] else 0.0
    return g


def interp(tq, t, v):
    out = []
    for q in tq:
        j = bisect.bisect_left(t, q)
        if j <= 0:
            out.append(v[0])
        elif j >= len(t):
            out.append(v[-1])
        else:
            a = (q - t[j - 1]) / (t[j] - t[j - 1])
            out.append(v[j - 1] + a * (v[j] - v[j - 1]))
    return out


def corr(a, b):
    ma, mb = statistics.fmean(a), statistics.fmean(b)
    sab = sum((x - ma) * (y - mb) for x, y in zip(a, b))
    saa = sum((x - ma) ** 2 for x in a)
    sbb = sum((y - mb) ** 2 for y in b)
    return sab / math.sqrt(saa * sbb) if saa > 0 and sbb > 0 else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("imu")
    ap.add_argument("gt")
    ap.add_argument("slides")
    ap.add_argument("--window", type=float, default=0.5, help="integration window T [s]")
    ap.add_argument("--name", default="")
    a = ap.parse_args()
    if not a.window > 0:
        fail(f"--window {a.window}: must be > 0")
    t, gz, ay = read_imu(a.imu)
    gt, gx, gy, gyaw = read_tum(a.gt)
    try:
        with open(a.slides) as f:
            labels = json.load(f)
        intervals = [(float(iv["start"]), float(iv["end"])) for iv in labels.get("intervals", [])]
        offset = float(labels.get("time_offset") or 0.0)
    except (ValueError, KeyError, TypeError, AttributeError) as e:
        fail(f"{a.slides}: not a slides file of skidloc label-slides ({e!r})")
    # The reference on the IMU's clock, as the labeller put it (its latency taken out).
    gt = [q + offset for q in gt]
    # The reference's body velocities (3-sample smoothing, central differences).
    sx, sy, syaw = moving_mean(gx, 3), moving_mean(gy, 3), moving_mean(gyaw, 3)
    vx_w, vy_w = gradient(sx, gt), gradient(sy, gt)
    u_ref = [math.cos(p) * a_ + math.sin(p) * b for p, a_, b in zip(gyaw, vx_w, vy_w)]
    v_ref = [-math.sin(p) * a_ + math.cos(p) * b for p, a_, b in zip(gyaw, vx_w, vy_w)]
    inside = [gt[0] <= q <= gt[-1] for q in t]
    t = [q for q, k in zip(t, inside) if k]
    gz = [q for q, k in zip(gz, inside) if k]
    ay = [q for q, k in zip(ay, inside) if k]
    if len(t) < 3:
        fail(f"{a.imu}: fewer than 3 IMU samples inside the reference's time span ({a.gt})")
    u, v = interp(t, gt, u_ref), interp(t, gt, v_ref)
    dt = statistics.median(b - a_ for a_, b in zip(t, t[1:]))
    if not dt > 0:
        fail(f"{a.imu}: the IMU's median sample interval is {dt} s (repeated times?)")
    lat = [a_ - w * s for a_, w, s in zip(ay, gz, u)]
    slow = moving_mean(lat, max(1, round(5.0 / dt)))
    lat = [a_ - b for a_, b in zip(lat, slow)]
    W = max(1, round(a.window / dt))
    pre = [0.0]
    for x in lat:
        pre.append(pre[-1] + x * dt)
    sliding = [False] * len(t)
    for start, end in intervals:
        lo, hi = bisect.bisect_left(t, start), bisect.bisect_right(t, end)
        for i in range(lo, hi):
            sliding[i] = True
    imu_dv, ref_dv, slide_dv = [], [], []
    for i in range(len(t) - W):
        if abs(u[i]) < 0.1 or abs(u[i + W]) < 0.1:
            continue
        imu_dv.append(pre[i + W] - pre[i])
        ref_dv.append(v[i + W] - v[i])
        if sliding[i + W]:
            slide_dv.append(abs(v[i + W] - v[i]))
    if len(imu_dv) < 10:
        fail(f"{a.imu}: fewer than 10 windows in motion")
    c = corr(imu_dv, ref_dv)
    print(json.dumps({
        "run": a.name or a.imu, "window_s": a.window, "imu_hz": round(1 / dt, 1),
        "time_offset": round(offset, 3),
        "windows": len(imu_dv), "corr": round(c, 3) if math.isfinite(c) else None,
        "imu_std": round(statistics.pstdev(imu_dv), 4),
        "ref_std": round(statistics.pstdev(ref_dv), 4),
        "slide_windows": len(slide_dv),
        "slide_dv_median": round(statistics.median(slide_dv), 4) if slide_dv else None}))


if __name__ == "__main__":
    try:
        main()
    except OSError as e:
        fail(f"{e.filename}: {e.strerror}")
