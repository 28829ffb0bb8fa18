#!/usr/bin/env bash
# The wall columns of a run file's field (docs/analysis.md "Wall-gap cells"): per row, the
# time-averaged area fraction, the binned u_x (each displacement credited to its start cell) and
# the face-flux u_x (mean flux of the cell's two vertical faces / (cell * mass per cell area)),
# cm per snapshot interval, in the left wall column, the column OFFSET cells in (default 2) and
# the right wall column (signs flipped, so that both walls read alike for a mirror-symmetric
# flow). Last, the closure of psi from the face fluxes (analysis/transitions/stream.hpp,
# stream_from_faces, recomputed here): max |psi| inside, the residual on the right wall and the
# top, and its parts (boundary flux, storage term), g per interval, beside the top value of the
# former psi (the integral of the binned j_x from the bottom). On demand, not in ctest;
# needs h5dump (Debian hdf5-tools) and a run file with face fluxes.
# usage: tests/study/wall_columns.sh RUN.h5 [OFFSET]
set -euo pipefail
run="${1:?usage: wall_columns.sh RUN.h5 [OFFSET]}"
off="${2:-2}"
command -v h5dump >/dev/null || { echo "wall_columns.sh: h5dump not found (hdf5-tools)" >&2; exit 2; }
g=/fields/displacement
tmp=$(mktemp -d /tmp/gs_wall_columns.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
h5dump -H -d "$g/face_flux_x" "$run" >/dev/null 2>&1 ||
    { echo "wall_columns.sh: $run has no $g/face_flux_x (written before face fluxes)" >&2; exit 2; }
for d in ux jx area_fraction face_flux_x face_flux_y mass_mean mass_start mass_end; do
    h5dump -y -w 0 -m %.9g -d "$g/$d" -o "$tmp/raw" "$run" >/dev/null
    tr -s ', \n\t' '\n' <"$tmp/raw" | grep -v '^$' | sed "s/^/$d /" >>"$tmp/all"
done
attr() { h5dump -a "$g/$1" "$run" | awk '/\(0\)/ {print $2}'; }
awk -v cell="$(attr cell_size)" -v nx="$(attr nx)" -v ny="$(attr ny)" -v off="$off" -v intervals="$(attr intervals)" '
    { v[$1, n[$1]++] = $2 }
    function uf(i, iy,   m) {
        m = v["mass_mean", iy * nx + i]
        if (!(m > 0)) return "nan"
        return 0.5 * (v["face_flux_x", iy * (nx + 1) + i] + v["face_flux_x", iy * (nx + 1) + i + 1]) * cell / m
    }
    function neg(s) { return s == "nan" ? s : -s }
    END {
        if (n["ux"] != nx * ny || n["face_flux_x"] != (nx + 1) * ny) { print "wall_columns.sh: unexpected sizes" > "/dev/stderr"; exit 2 }
        printf "%6s | %6s %8s %8s | %6s %8s %8s | %6s %8s %8s\n", "y", "phi_L", "ux_bin", "ux_face",
            "phi_" off, "ux_bin", "ux_face", "phi_R", "-ux_bin", "-ux_face"
        for (iy = 0; iy < ny; ++iy) {
            r = nx - 1; o = iy * nx
            printf "%6.1f | %6.3f %8.3f %8.3f | %6.3f %8.3f %8.3f | %6.3f %8.3f %8.3f\n", (iy + 0.5) * cell,
                v["area_fraction", o], v["ux", o], uf(0, iy),
                v["area_fraction", o + off], v["ux", o + off], uf(off, iy),
                v["area_fraction", o + r], neg(v["ux", o + r]), neg(uf(r, iy))
        }
        # psi(0, 0) = 0, along the bottom (psi(i + 1, 0) = psi(i, 0) - fy(i, 0)), up each line.
        for (i = 0; i < nx; ++i) p[i + 1, 0] = p[i, 0] - v["face_flux_y", i]
        pmax = 0; res = 0
        for (i = 0; i <= nx; ++i)
            for (j = 0; j < ny; ++j) {
                p[i, j + 1] = p[i, j] + v["face_flux_x", j * (nx + 1) + i]
                a = p[i, j + 1] < 0 ? -p[i, j + 1] : p[i, j + 1]
                if (a > pmax) pmax = a
            }
        for (j = 0; j <= ny; ++j) { a = p[nx, j] < 0 ? -p[nx, j] : p[nx, j]; if (a > res) res = a; if (a > bmax) bmax = a }
        b = 0; for (j = 0; j < ny; ++j) b += v["face_flux_x", j * (nx + 1)]
        st = 0; smax = 0
        for (i = 0; i <= nx; ++i) {
            if (i > 0) {
                b -= v["face_flux_y", ny * nx + i - 1]
                for (j = 0; j < ny; ++j) st += (v["mass_start", j * nx + i - 1] - v["mass_end", j * nx + i - 1]) / intervals
            }
            a = p[i, ny] < 0 ? -p[i, ny] : p[i, ny]; if (a > res) res = a
            a = b < 0 ? -b : b; if (a > bmax) bmax = a
            a = st < 0 ? -st : st; if (a > smax) smax = a
        }
        # The former psi, the integral of the binned j_x from the bottom: its value at the top.
        old = 0
        for (i = 0; i < nx; ++i) {
            t = 0; for (j = 0; j < ny; ++j) if (v["jx", j * nx + i] == v["jx", j * nx + i] + 0) t += v["jx", j * nx + i] * cell
            a = t < 0 ? -t : t; if (a > old) old = a
        }
        printf "binned psi = int j_x dy from the bottom: max |psi| at the top of a column %.4g g per interval\n", old
        printf "closure: max |psi| %.4g, residual (right wall, top) %.4g = boundary flux up to %.4g + storage up to %.4g (g per interval, %d intervals)\n", pmax, res, bmax, smax, intervals
    }' "$tmp/all"
