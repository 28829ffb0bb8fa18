# LAMMPS reads a frame of `study export --format lammps-dump` in 2D with the deck of
# docs/viewing.md#lammps (tests/clients/lammps_2d.lmp and lammps_columns.awk, which the page
# quotes verbatim: checked here too): positions, velocities, radii, masses and the grain/wall
# types of every particle are the run file's, exactly (compared with h5py), for the first and the
# last frame.
#
# Run with Debian's python3 (python3-h5py) and lammps (lmp):
#   /usr/bin/python3 tests/clients/lammps_2d.py build/study DIR
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

study, work = sys.argv[1], sys.argv[2]
here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
scene = os.path.join(root, "studies", "scenes", "small.yaml")
lmp = shutil.which("lmp")
if lmp is None:
    sys.exit("lmp (Debian's lammps) not found")
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


# The page quotes the deck and the awk script as they are tested.
doc = open(os.path.join(root, "docs", "viewing.md")).read()
for name in ("lammps_2d.lmp", "lammps_columns.awk"):
    check(open(os.path.join(here, name)).read() in doc, f"docs/viewing.md does not quote {name}")

shutil.rmtree(work, ignore_errors=True)
subprocess.run([study, "run", scene, "--out", work, "--quiet", "--set", "output.snapshot_every=1",
                "--set", "schedule.transient_cycles=1", "--set", "schedule.averaged_cycles=2"],
               check=True)
h5 = os.path.join(work, "run.h5")
subprocess.run([study, "export", h5, "--format", "lammps-dump", "-o",
                os.path.join(work, "run.dump")], check=True)
shutil.copy(os.path.join(here, "lammps_2d.lmp"), work)
with open(os.path.join(work, "check.lmp"), "w") as f:
    f.write("include lammps_2d.lmp\nwrite_dump all custom check.dump id type x y vx vy radius "
            "mass modify format float %.17g sort id\n")

with h5py.File(h5, "r") as h:
    pos = h["particles/grains/position/value"][()]
    vel = h["particles/grains/velocity/value"][()]
    steps = h["particles/grains/position/step"][()]
    radius = h["particles/grains/radius"][()]
    mass = h["particles/grains/mass"][()]
    wx, wy, wr = (h["particles/walls/" + k][()] for k in ("x0", "y", "radius"))
ng, nw = len(radius), len(wx)
for k in (0, len(steps) - 1):
    step = int(steps[k])
    subprocess.run(["awk", "-v", f"step={step}", "-f", os.path.join(here, "lammps_columns.awk"),
                    "run.dump"], cwd=work, check=True)
    subprocess.run([lmp, "-in", "check.lmp", "-var", "step", str(step), "-log", "none",
                    "-echo", "none", "-screen", "none"], cwd=work, check=True)
    lines = open(os.path.join(work, "check.dump")).read().splitlines()
    at = lines.index("ITEM: ATOMS id type x y vx vy radius mass")
    rows = np.array([[float(x) for x in l.split()] for l in lines[at + 1:]])
    lab = f"frame {k} (step {step})"
    check(rows.shape == (ng + nw, 8), f"{lab}: {rows.shape[0]} atoms, expected {ng} + {nw}")
    if rows.shape != (ng + nw, 8):
        continue
    g, w = rows[:ng], rows[ng:]
    check(np.array_equal(rows[:, 0], np.arange(1, ng + nw + 1)), f"{lab}: ids")
    check(bool((g[:, 1] == 1).all() and (w[:, 1] == 2).all()), f"{lab}: types 1 and 2")
    check(np.array_equal(g[:, 2:4], pos[k]), f"{lab}: grain positions")
    check(np.array_equal(g[:, 4:6], vel[k]), f"{lab}: grain velocities")
    check(np.array_equal(g[:, 6], radius), f"{lab}: grain radii")
    check(np.array_equal(g[:, 7], mass), f"{lab}: grain masses")
    check(np.array_equal(w[:, 2], wx) and np.array_equal(w[:, 3], wy), f"{lab}: wall positions")
    check(not w[:, 4:6].any(), f"{lab}: wall velocities")
    check(np.array_equal(w[:, 6], wr), f"{lab}: wall radii")

if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print(f"LAMMPS: 2 frames of {ng} grains and {nw} wall particles read in 2D as the run file's")
