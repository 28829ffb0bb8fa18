#!/usr/bin/env bash
# Writes the LAMMPS data file of the paper scene's unsettled bed (atom_style sphere, 2D): wall
# particles (type 2) in touching rows along the floor and up both side walls, and the grains
# (type 1) at rest on a hexagonal lattice above the floor; shaker.in settles it.
#
# usage: tests/bench/lammps/make_bed.sh [GRAINS] [WIDTH] [WALL_HEIGHT] [SEED] > bed.data
#   defaults 1000 grains, width 100 cm, walls 300 cm high (LAMMPS has no flat wall above the
#   particles, so the lining goes up as far as the shaken grains fly), seed 2004.
# Radii are uniform in [0.6, 1.4] cm, density 2 g/cm^3 (read_data gives spheres: m = rho 4/3 pi r^3).
# Random numbers: the Park-Miller generator (16807 x mod 2^31 - 1, exact in awk's doubles), so
# mawk and gawk write the same file.
set -euo pipefail
grains="${1:-1000}"
width="${2:-100}"
height="${3:-300}"
seed="${4:-2004}"

awk -v n="$grains" -v L="$width" -v H="$height" -v seed="$seed" '
function uniform() { state = (16807 * state) % 2147483647; return state / 2147483647 }
function radius() { return rmin + (rmax - rmin) * uniform() }
function put(type, x, y, r) { ++count; line[count] = sprintf("%d %d %.6f %g %.6f %.6f 0", count, type, 2 * r, rho, x, y) }
BEGIN {
    rmin = 0.6; rmax = 1.4; rho = 2.0
    state = seed % 2147483646 + 1
    # Grains: rows 2.07 rmax apart horizontally (the engine start lattice), every other row
    # shifted by half a spacing, from one lattice spacing above the floor.
    d = 2.07 * rmax; dy = d * sqrt(3) / 2; placed = 0
    for (row = 0; placed < n; ++row) {
        y = d + row * dy
        for (x = d + (row % 2) * d / 2; x < L - d && placed < n; x += d) { put(1, x, y, radius()); ++placed }
    }
    if (y > H) { print "make_bed.sh: the lattice is higher than the walls" > "/dev/stderr"; exit 1 }
    # Floor: a chain of touching particles from the left corner (x = 0) to the right wall.
    r = radius(); x = 0
    while (x <= L) { put(2, x, 0, r); r2 = radius(); x += r + r2; r = r2 }
    # Side walls: a column of touching particles above a corner particle at each wall.
    for (side = 0; side < 2; ++side) {
        xw = side * L; r = radius(); y = 0
        if (side == 1) put(2, xw, 0, r)
        for (;;) { r2 = radius(); y += r + r2; r = r2; if (y > H) break; put(2, xw, y, r) }
    }
    printf "grainshake paper scene for LAMMPS: %d grains, %d wall particles, width %g, walls %g high\n\n", n, count - n, L, H
    printf "%d atoms\n2 atom types\n\n", count
    printf "%g %g xlo xhi\n%g %g ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n", -3 * rmax - 8, L + 3 * rmax + 8, -2 * rmax, H + 50
    for (i = 1; i <= count; ++i) print line[i]
}'
