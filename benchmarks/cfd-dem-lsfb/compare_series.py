#!/usr/bin/env python3
"""Compare two coupled runs' time series (issue 19's fixed-seed check, never in ctest).

Usage: compare_series.py REFERENCE.csv OTHER.csv [WINDOW_START WINDOW_END]

For the bed's state columns (pressure drop, bed height, bed voidage, kinetic energy,
fluid-carried weight) it prints the largest relative difference over the rows both files
have and when it occurs, the values at a few times, and the relative difference of the
means over the window (default: the last quarter of the common time span). Two builds
whose arithmetic differs only in round-off agree to the last digit at first; the DEM's
collisions then amplify the difference (the bed is chaotic), so the instantaneous values
drift apart while the window means stay together: both levels are what to state.
"""
import csv
import math
import sys

COLUMNS = ["pressure_drop_Pa", "bed_height_m", "bed_voidage", "kinetic_energy_J",
           "fluid_carries_N"]


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def value(row, key):
    v = float(row[key])
    return v if math.isfinite(v) else None


def main():
    if len(sys.argv) not in (3, 5):
        sys.exit(__doc__)
    a, b = read(sys.argv[1]), read(sys.argv[2])
    n = min(len(a), len(b))
    if n < 2:
        sys.exit("compare_series.py: fewer than 2 common rows")
    times = [float(r["time"]) for r in a[:n]]
    if any(abs(float(r["time"]) - t) > 1e-9 for r, t in zip(b[:n], times)):
        sys.exit("compare_series.py: the two files' times differ")
    if len(sys.argv) == 5:
        t0, t1 = float(sys.argv[3]), float(sys.argv[4])
    else:
        t1 = times[-1]
        t0 = times[0] + 0.75 * (t1 - times[0])
    print(f"{n} common rows, t = {times[0]:g} to {times[-1]:g} s; means over "
          f"{t0:g} < t <= {t1:g} s")
    probes = [times[int(f * (n - 1))] for f in (0.05, 0.25, 0.5, 1.0)]
    for key in COLUMNS:
        if key not in a[0] or key not in b[0]:
            continue
        worst, when = 0.0, times[0]
        window = ([], [])
        for x, y, t in zip(a[:n], b[:n], times):
            u, v = value(x, key), value(y, key)
            if u is None or v is None:
                continue
            d = abs(u - v) / max(abs(u), 1e-300)
            if d > worst:
                worst, when = d, t
            if t0 < t <= t1 + 1e-12:
                window[0].append(u)
                window[1].append(v)
        ma = sum(window[0]) / max(1, len(window[0]))
        mb = sum(window[1]) / max(1, len(window[1]))
        print(f"{key:18s} largest relative difference {worst:.3g} at t = {when:.4g} s; "
              f"window means {ma:.8g} and {mb:.8g} ({(mb - ma) / ma:+.3g})")
        for t in probes:
            k = times.index(t)
            u, v = value(a[k], key), value(b[k], key)
            if u is not None and v is not None:
                print(f"    t = {t:.4g} s: {u:.10g} and {v:.10g} "
                      f"({abs(u - v) / max(abs(u), 1e-300):.3g})")


if __name__ == "__main__":
    main()
