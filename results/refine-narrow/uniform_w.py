#!/usr/bin/env python3
"""W (the wall column's mean u_y over the bed) per gamma_n of the committed uniform study
results/damping-narrow, from its seed-mean wall-column profile (analysis/fig2_uy_bulk.dat, cells
above bottom = 6 cm and below the mean column surface h_bulk_col of analysis/runs.csv), and the
sign change by linear interpolation in ln gamma_n. An approximation of the analysis's W (which
averages per run before the seeds); the committed report predates the wall_flow transition.
Usage: python3 results/refine-narrow/uniform_w.py [results/damping-narrow]"""
import collections, csv, math, sys

d = sys.argv[1] if len(sys.argv) > 1 else "results/damping-narrow"
hs = collections.defaultdict(list)
with open(f"{d}/analysis/runs.csv") as f:
    for r in csv.DictReader(l for l in f if not l.startswith("#")):
        hs[float(r["gamma_n"])].append(float(r["h_bulk_col"]))
prof = collections.defaultdict(list)
with open(f"{d}/analysis/fig2_uy_bulk.dat") as f:
    for l in f:
        if l.startswith("#") or not l.strip():
            continue
        c = l.split()
        prof[float(c[5])].append((float(c[6]), float(c[4])))
w = {}
for g in sorted(prof):
    h = next(sum(v) / len(v) for k, v in hs.items() if abs(k - g) < 1e-6 * g)
    vals = [v for y, v in prof[g] if 6 < y < h]
    w[g] = sum(vals) / len(vals)
    print(f"{g:10.4g}  W = {w[g]:+.4f}")
gs = sorted(w)
for a, b in zip(gs, gs[1:]):
    if (w[a] > 0) != (w[b] > 0):
        la, lb = math.log(a), math.log(b)
        x = la + w[a] / (w[a] - w[b]) * (lb - la)
        print(f"sign change in [{a:.4g}, {b:.4g}]: {math.exp(x):.4g} (half-spacing {0.5 * (lb - la):.3f} in ln: "
              f"[{math.exp(x - 0.5 * (lb - la)):.4g}, {math.exp(x + 0.5 * (lb - la)):.4g}])")
