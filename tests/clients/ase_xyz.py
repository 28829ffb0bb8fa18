# ASE reads the extended XYZ of `study export --format xyz` as intended (docs/viewing.md): every
# frame (ase.io.read(..., index=':')), the grains' and wall particles' positions, species, masses
# (ASE's `masses` array, so Atoms.get_masses() is the run file's), velocities through ASE's own
# fields (Atoms.get_velocities() = momenta / masses for the grains; `velo` for every particle),
# radius, spin, the Time and Timestep of each frame, and a cell (Lattice and Origin) that holds
# every disc. Compared with the run file read by h5py.
#
# Run with Debian's python3 (python3-ase, python3-h5py):
#   /usr/bin/python3 tests/clients/ase_xyz.py build/study DIR
import os
import shutil
import subprocess
import sys
import warnings

import ase.io
import h5py
import numpy as np

study, work = sys.argv[1], sys.argv[2]
root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
scene = os.path.join(root, "studies", "scenes", "small.yaml")
shutil.rmtree(work, ignore_errors=True)
subprocess.run([study, "run", scene, "--out", work, "--quiet", "--set", "output.snapshot_every=1",
                "--set", "schedule.transient_cycles=1", "--set", "schedule.averaged_cycles=2"],
               check=True)
h5 = os.path.join(work, "run.h5")
xyz = os.path.join(work, "run.xyz")
subprocess.run([study, "export", h5, "--format", "xyz", "-o", xyz], check=True)

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


frames = ase.io.read(xyz, index=":")
with h5py.File(h5, "r") as h:
    pos = h["particles/grains/position/value"][()]
    vel = h["particles/grains/velocity/value"][()]
    omega = h["particles/grains/omega/value"][()]
    times = h["particles/grains/position/time"][()]
    steps = h["particles/grains/position/step"][()]
    radius = h["particles/grains/radius"][()]
    mass = h["particles/grains/mass"][()]
    wx, wy, wr = (h["particles/walls/" + k][()] for k in ("x0", "y", "radius"))
nf, ng, _ = pos.shape
nw = len(wx)
check(len(frames) == nf, f"{len(frames)} frames read, the run file has {nf}")
for k, a in enumerate(frames):
    lab = f"frame {k}"
    check(len(a) == ng + nw, f"{lab}: {len(a)} atoms, expected {ng} + {nw}")
    if len(a) != ng + nw:
        continue
    g, w = slice(0, ng), slice(ng, ng + nw)
    check(a.get_chemical_symbols() == ["Si"] * ng + ["Fe"] * nw, f"{lab}: species")
    check(list(a.arrays["wall"]) == [0] * ng + [1] * nw, f"{lab}: wall flags")
    p = a.get_positions()
    check(np.array_equal(p[g, :2], pos[k]) and not p[:, 2].any(), f"{lab}: grain positions")
    check(np.array_equal(p[w, 0], wx) and np.array_equal(p[w, 1], wy), f"{lab}: wall positions")
    check(np.array_equal(a.get_masses()[g], mass) and not a.get_masses()[w].any(),
          f"{lab}: masses")
    # get_velocities() divides the momenta m v (printed exactly) by m: within 1 ulp of v
    # (one rounding of the division; the product's rounding is undone to <= 1 ulp as well), so
    # 4 ulp relative is a safe bound. Wall particles have mass 0: 0/0, not used.
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        v = a.get_velocities()
    check(np.allclose(v[g, :2], vel[k], rtol=4 * np.finfo(float).eps, atol=0)
          and not v[g, 2].any(), f"{lab}: get_velocities() of the grains")
    velo = a.arrays["velo"]
    check(np.array_equal(velo[g, :2], vel[k]) and not velo[w].any() and not velo[:, 2].any(),
          f"{lab}: velo")
    check(np.array_equal(a.arrays["radius"], np.concatenate([radius, wr])), f"{lab}: radius")
    check(np.array_equal(a.arrays["omega"][g], omega[k]), f"{lab}: omega")
    check(a.info.get("Time") == times[k], f"{lab}: Time {a.info.get('Time')} vs {times[k]}")
    check(a.info.get("Timestep") == steps[k], f"{lab}: Timestep")
    check(not a.pbc.any(), f"{lab}: pbc")
    # The cell: Lattice along the axes from Origin (a numeric array in atoms.info); every disc
    # inside it.
    o = np.asarray(a.info.get("Origin"), dtype=float)
    c = np.diag(a.cell.array)
    check(o.shape == (3,) and np.allclose(a.cell.array, np.diag(c)), f"{lab}: cell and Origin")
    r = a.arrays["radius"]
    inside = ((p[:, 0] - r >= o[0]) & (p[:, 0] + r <= o[0] + c[0]) &
              (p[:, 1] - r >= o[1]) & (p[:, 1] + r <= o[1] + c[1]))
    check(bool(inside.all()), f"{lab}: {int((~inside).sum())} discs outside the cell")

if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print(f"ASE {ase.__version__}: {nf} frames of {ng} grains and {nw} wall particles read as the "
      "run file's")
