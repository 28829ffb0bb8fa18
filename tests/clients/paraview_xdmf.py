# ParaView reads run.xdmf (docs/run-file.md#xdmf-sidecar) with both of its XDMF readers, the
# Xdmf3 reader ("Xdmf3 Reader", Xdmf3ReaderS) and the legacy "XDMF Reader": on every timestep
# the grains, walls and field it gives back are the run file's, value for value (read here with
# h5py): point and cell counts, every array with its components, positions in the z = 0 plane,
# and the field's cells on the grains' x-y plane (origin, spacing, extent).
#
# Run with pvpython (needs python3-paraview and python3-h5py):
#   pvpython tests/clients/paraview_xdmf.py build/study DIR
# DIR is emptied; two short runs of studies/scenes/small.yaml are made in it: one with a frame
# after every cycle, one without frames (the final state).
import math
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np
from paraview import servermanager as sm
from paraview import simple

study, work = sys.argv[1], sys.argv[2]
root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
scene = os.path.join(root, "studies", "scenes", "small.yaml")
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def same(a, b):
    """Equal arrays, NaN equal to NaN (the readers pass the file's doubles through unchanged)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and bool(np.all((a == b) | (np.isnan(a) & np.isnan(b))))


def run(out, every):
    shutil.rmtree(out, ignore_errors=True)
    subprocess.run([study, "run", scene, "--out", out, "--quiet",
                    "--set", f"output.snapshot_every={every}",
                    "--set", "schedule.transient_cycles=1", "--set", "schedule.averaged_cycles=2",
                    "--set", "output.block_cycles=1"], check=True)
    return os.path.join(out, "run.h5"), os.path.join(out, "run.xdmf")


def blocks(d):
    """The leaves of a multiblock, in order, with the reader's name for each."""
    out = []
    it = d.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        out.append(it.GetCurrentDataObject())
        it.GoToNextItem()
    return out


def array(fd, name):
    a = fd.GetArray(name)
    if a is None:
        return None
    n, c = a.GetNumberOfTuples(), a.GetNumberOfComponents()
    return np.array([a.GetTuple(i) for i in range(n)]).reshape(n, c)


def points(b):
    return np.array([b.GetPoint(i) for i in range(b.GetNumberOfPoints())])


def vector(got, want, what):
    """A 2D vector array: the Xdmf3 reader keeps 2 components, the legacy one pads a zero z."""
    check(got is not None, what + ": missing")
    if got is None:
        return
    check(got.shape[1] in (2, 3), f"{what}: {got.shape[1]} components")
    check(same(got[:, :2], want), what + ": values differ from the run file")
    if got.shape[1] == 3:
        check(bool(np.all(got[:, 2] == 0)), what + ": z component not 0")


def scalar(got, want, what):
    check(got is not None and got.shape[1] == 1, what + ": missing or not a scalar")
    if got is not None:
        check(same(got[:, 0], want), what + ": values differ from the run file")


def check_step(h, bs, k, label):
    """bs: the leaves at frame k (None: the final state): grains, walls, field."""
    check(len(bs) == 3, f"{label}: {len(bs)} blocks, expected grains, walls, field")
    if len(bs) != 3:
        return
    g, w, f = bs
    if k is None:
        xy = h["particles/grains/final/position"][()]
        v = h["particles/grains/final/velocity"][()]
        spin = h["particles/grains/final/omega"][()]
    else:
        xy = h["particles/grains/position/value"][k]
        v = h["particles/grains/velocity/value"][k]
        spin = h["particles/grains/omega/value"][k]
    n = xy.shape[0]
    check(g.GetNumberOfPoints() == n and g.GetNumberOfCells() == n,
          f"{label} grains: {g.GetNumberOfPoints()} points, {g.GetNumberOfCells()} cells, "
          f"expected {n}")
    p = points(g)
    check(same(p[:, :2], xy) and bool(np.all(p[:, 2] == 0)), f"{label} grains: positions")
    vector(array(g.GetPointData(), "velocity"), v, f"{label} grains velocity")
    scalar(array(g.GetPointData(), "spin"), spin, f"{label} grains spin")
    scalar(array(g.GetPointData(), "radius"), h["particles/grains/radius"][()],
           f"{label} grains radius")
    wxy = np.stack([h["particles/walls/x0"][()], h["particles/walls/y"][()]], axis=1)
    check(w.GetNumberOfPoints() == len(wxy) and w.GetNumberOfCells() == len(wxy),
          f"{label} walls: {w.GetNumberOfPoints()} points")
    pw = points(w)
    check(same(pw[:, :2], wxy), f"{label} walls: positions")
    scalar(array(w.GetPointData(), "radius"), h["particles/walls/radius"][()],
           f"{label} walls radius")
    # The field: ny x nx cells of side c from (x0, y0) in x-y, one cell thick in z.
    fd = h["fields/displacement"]
    ny, nx = fd["ux"].shape
    c = float(fd.attrs["cell_size"])
    x0 = float(fd.attrs["x0"]) if "x0" in fd.attrs else 0.0
    y0 = float(fd.attrs["y0"]) if "y0" in fd.attrs else 0.0
    check(tuple(f.GetDimensions()) == (nx + 1, ny + 1, 2),
          f"{label} field: dimensions {f.GetDimensions()}, expected {(nx + 1, ny + 1, 2)}")
    check(f.GetNumberOfCells() == nx * ny, f"{label} field: {f.GetNumberOfCells()} cells")
    b = f.GetBounds()
    want = (x0, x0 + nx * c, y0, y0 + ny * c, -c, 0.0)
    check(all(math.isclose(b[i], want[i], abs_tol=1e-9) for i in range(6)),
          f"{label} field: bounds {b}, expected {want} (the grains' x-y plane)")
    # VTK's cell order is x fastest, then y: the file's [iy][ix] flattened.
    cd = f.GetCellData()
    vector(array(cd, "u"), np.stack([fd["ux"][()].ravel(), fd["uy"][()].ravel()], axis=1),
           f"{label} field u")
    for name in ("ux", "uy", "ux_se", "uy_se", "area_fraction", "jx", "jy", "samples"):
        scalar(array(cd, name), fd[name][()].ravel(), f"{label} field {name}")
    # The orientation: the file's cell (iy = 1, ix = 2), number iy nx + ix in VTK's order, spans
    # x in [x0 + 2c, x0 + 3c] and y in [y0 + c, y0 + 2c].
    cb = f.GetCell(1 * nx + 2).GetBounds()
    want = (x0 + 2 * c, x0 + 3 * c, y0 + c, y0 + 2 * c, -c, 0.0)
    check(all(math.isclose(cb[i], want[i], abs_tol=1e-9) for i in range(6)),
          f"{label} field: cell (iy 1, ix 2) spans {cb}, expected {want}")


def read(reader, xdmf, h, frames):
    label0 = reader
    if reader == "Xdmf3":
        r = simple.Xdmf3ReaderS(FileName=[xdmf])
    else:
        r = simple.XDMFReader(FileNames=[xdmf])
    r.UpdatePipelineInformation()
    tv = r.TimestepValues
    times = [] if tv is None else ([tv] if isinstance(tv, float) else list(tv))
    if frames:
        ft = h["particles/grains/position/time"][()]
        check(same(times, ft), f"{label0}: timesteps {times}, expected {list(ft)}")
        for k, t in enumerate(times):
            r.UpdatePipeline(t)
            check_step(h, blocks(sm.Fetch(r)), k, f"{label0} frame {k}")
        print(f"{label0}: {len(times)} timesteps checked")
    else:
        check(len(times) == 0, f"{label0}: timesteps {times} for a run without frames")
        r.UpdatePipeline()
        check_step(h, blocks(sm.Fetch(r)), None, f"{label0} final state")
        print(f"{label0}: the final state checked")
    simple.Delete(r)


for every, frames in ((1, True), (0, False)):
    h5, xdmf = run(os.path.join(work, f"every{every}"), every)
    with h5py.File(h5, "r") as h:
        if frames:
            check(h["particles/grains/position/value"].shape[0] == 3, "expected 3 frames")
        for reader in ("Xdmf3", "XDMF"):
            read(reader, xdmf, h, frames)

if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("ParaView: both readers give the run file's values")
