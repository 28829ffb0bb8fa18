# From a grainshake LAMMPS dump (study export --format lammps-dump), the frame whose TIMESTEP is
# `step`: radius.txt and mass.txt in LAMMPS' atomfile layout (the count, then "id value" per
# particle; the values copied as printed, so exactly the run file's). docs/viewing.md#lammps.
# Usage: awk -v step=STEP -f lammps_columns.awk run.dump
/^ITEM: TIMESTEP/ { getline t; on = 0; keep = (t == step); next }
/^ITEM: ATOMS/ { on = keep; next }
/^ITEM:/ { on = 0 }
on { n++; r[n] = $1 " " $9; m[n] = $1 " " $10 }
END {
    if (n == 0) { print "lammps_columns.awk: no frame with TIMESTEP " step > "/dev/stderr"; exit 1 }
    print n > "radius.txt"; print n > "mass.txt"
    for (i = 1; i <= n; i++) { print r[i] > "radius.txt"; print m[i] > "mass.txt" }
}
