#!/usr/bin/env python3
"""Replays the sign rule of schedule.stop (docs/studies.md, "Stopping the averaging early") on the
block means that a finished study's run files keep (/fields/displacement/block_means), and measures
what the rule assumes: the lag-1 autocorrelation of the block means of its indicator.

usage: replay.py STUDY_DIR [alpha] [min_blocks] [x_min x_max y_min y_max]
       (defaults: 0.01, 5 blocks, the wall column x in [0.1 L - 1, 0.1 L + 1] cm and its mirror,
       y in [6, 40] cm)

The indicator per block is the sample-weighted mean of u_y over the cells whose centres lie in the
region and in its mirror image about the box centre (u_y keeps its sign there), from the stored
per-block cell means and sample counts: the engine's own rule uses the same cells' running sums.
Reads the datasets with h5dump (hdf5-tools), prints one line per run and a summary.
"""
import glob, math, os, subprocess, sys


def h5(path, ds):
    r = subprocess.run(["h5dump", "-d", ds, "-y", "-w", "0", "-O", "/dev/null", "-o", "/dev/stdout",
                        path], capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(path + ": " + ds + ": " + r.stderr.strip())
    out = r.stdout.split('"')[0]  # the data; the dataset's attributes follow in quotes
    return [float(v) for v in out.replace(",", " ").split() if v.strip()]


def attr(path, obj, name):
    out = subprocess.run(["h5dump", "-a", obj + "/" + name, path], capture_output=True, text=True).stdout
    vals = out.split("(0):")[-1].split("}")[0].replace('"', "").strip()
    return vals


def betacf(a, b, x):
    # Continued fraction of the incomplete beta function (modified Lentz).
    qab, qap, qam = a + b, a + 1, a - 1
    c, d = 1.0, 1 - qab * x / qap
    d = 1 / (d if abs(d) > 1e-300 else 1e-300)
    h = d
    for m in range(1, 300):
        m2 = 2 * m
        aa = m * (b - m) * x / ((qam + m2) * (a + m2))
        d = 1 + aa * d; d = 1 / (d if abs(d) > 1e-300 else 1e-300)
        c = 1 + aa / c if abs(c) > 1e-300 else 1e300
        h *= d * c
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))
        d = 1 + aa * d; d = 1 / (d if abs(d) > 1e-300 else 1e-300)
        c = 1 + aa / c if abs(c) > 1e-300 else 1e300
        de = d * c
        h *= de
        if abs(de - 1) < 1e-14:
            break
    return h


def ibeta(a, b, x):
    if x <= 0: return 0.0
    if x >= 1: return 1.0
    lb = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log(1 - x)
    if x < (a + 1) / (a + b + 2):
        return math.exp(lb) * betacf(a, b, x) / a
    return 1 - math.exp(lb) * betacf(b, a, 1 - x) / b


def t_upper(t, nu):  # P(T > t), t >= 0
    return 0.5 * ibeta(nu / 2, 0.5, nu / (nu + t * t))


def t_quantile(p, nu):  # the t with P(T > t) = p
    lo, hi = 0.0, 1e3
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if t_upper(mid, nu) > p: lo = mid
        else: hi = mid
    return 0.5 * (lo + hi)


def main():
    d = sys.argv[1]
    alpha = float(sys.argv[2]) if len(sys.argv) > 2 else 0.01
    kmin = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    runs = sorted(glob.glob(os.path.join(d, "runs", "*", "run.h5")))
    rows, rho = [], []
    for p in runs:
        dims = subprocess.run(["h5ls", p + "/fields/displacement/block_means/uy"], capture_output=True,
                              text=True).stdout
        if "{" not in dims: continue
        nb, ny, nx = [int(v) for v in dims.split("{")[1].split("}")[0].split(",")]
        uy = h5(p, "/fields/displacement/block_means/uy")
        n = h5(p, "/fields/displacement/block_means/samples")
        cell = float(attr(p, "/fields/displacement", "cell_size"))
        x0 = float(attr(p, "/fields/displacement", "x0"))
        y0 = float(attr(p, "/fields/displacement", "y0"))
        L = float(attr(p, "/parameters", "width"))
        g = float(attr(p, "/parameters", "gamma_n"))
        if len(sys.argv) > 7:
            xa, xb, ya, yb = [float(v) for v in sys.argv[4:8]]
        else:
            xa, xb, ya, yb = 0.1 * L - 1, 0.1 * L + 1, 6.0, 40.0
        cells = []
        for j in range(ny):
            yc = y0 + (j + 0.5) * cell
            if not (ya <= yc <= yb): continue
            for i in range(nx):
                xc = x0 + (i + 0.5) * cell
                if xa <= xc <= xb or xa <= L - xc <= xb:
                    cells.append(j * nx + i)
        m = []
        for b in range(nb):
            s = sum(uy[b * ny * nx + c] * n[b * ny * nx + c] for c in cells if n[b * ny * nx + c] > 0)
            w = sum(n[b * ny * nx + c] for c in cells)
            m.append(s / w if w > 0 else float("nan"))
        if any(math.isnan(v) for v in m): continue
        mean = sum(m) / nb
        var = sum((v - mean) ** 2 for v in m) / (nb - 1)
        r1 = sum((m[k] - mean) * (m[k + 1] - mean) for k in range(nb - 1)) / ((nb - 1) * var) if var > 0 else 0
        rho.append(r1)
        looks = nb - kmin + 1
        stop, sign = None, 0
        for K in range(kmin, nb + 1):
            mk = sum(m[:K]) / K
            sk = math.sqrt(sum((v - mk) ** 2 for v in m[:K]) / (K - 1) / K)
            if sk > 0 and abs(mk) / sk > t_quantile(alpha / (2 * looks), K - 1):
                stop, sign = K, (1 if mk > 0 else -1)
                break
        full = 1 if mean > 0 else -1
        rows.append((g, os.path.basename(os.path.dirname(p)), mean, r1, stop, sign, full, nb))
        print(f"{g:10.4g} {rows[-1][1]} full mean {mean:+.4f} rho1 {r1:+.3f} stop "
              f"{stop if stop else '-'} sign {sign:+d} full sign {full:+d}", flush=True)
    stopped = [r for r in rows if r[4]]
    wrong = [r for r in stopped if r[5] != r[6]]
    rho.sort()
    nb_all = sum(r[7] for r in rows) / len(rows)
    print(f"runs {len(rows)}; lag-1 autocorrelation of the block means: median {rho[len(rho)//2]:+.3f}, "
          f"mean {sum(rho)/len(rho):+.3f}, 10-90 % [{rho[len(rho)//10]:+.3f}, {rho[(9*len(rho))//10]:+.3f}]"
          f" (independent blocks of {nb_all:.3g}: mean -1/(n-1) = {-1/(nb_all-1):+.3f})")
    cyc = sum((r[4] if r[4] else r[7]) for r in rows) / len(rows)
    print(f"sign rule alpha {alpha}, looks from {kmin} blocks: {len(stopped)} of {len(rows)} runs decide; "
          f"{len(wrong)} of them against their own full average; mean blocks averaged {cyc:.2f} of {nb_all:.3g}")


main()
