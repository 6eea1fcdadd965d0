#!/usr/bin/env python3
"""The delay of one probed signal against another (e.g. a smoothed swivel against the
unsmoothed one): the shift s (frames, 0.1 steps, 0..MAX) minimising the RMS of
b(t) - a(t - s), a linearly interpolated.

Usage: tools/probe_lag.py A.csv B.csv COLUMN [--max 10]
(A and B from `kinegraph-cli run ... --probe-out`, same frames.)
"""
import argparse, csv

ap = argparse.ArgumentParser()
ap.add_argument("a")
ap.add_argument("b")
ap.add_argument("column")
ap.add_argument("--max", type=float, default=10.0)
o = ap.parse_args()
x = [float(r[o.column]) for r in csv.DictReader(open(o.a))]
y = [float(r[o.column]) for r in csv.DictReader(open(o.b))]
n = min(len(x), len(y))
start = int(o.max) + 1
best = None
for k in range(int(o.max * 10) + 1):
    s = k / 10.0
    err = 0.0
    for t in range(start, n):
        i = int(t - s)
        f = (t - s) - i
        err += (y[t] - (x[i] * (1 - f) + x[min(i + 1, n - 1)] * f)) ** 2
    rms = (err / (n - start)) ** 0.5
    if best is None or rms < best[1]:
        best = (s, rms)
print(f"{o.column}: lag {best[0]:.1f} frames (residual RMS {best[1]:.3f}); "
      f"RMS difference unshifted {(sum((y[t] - x[t]) ** 2 for t in range(n)) / n) ** 0.5:.3f}")
