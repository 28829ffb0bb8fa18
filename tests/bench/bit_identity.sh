#!/usr/bin/env bash
# Refactor check: runs the bit-identity scenes with two `study` binaries and compares every run
# file with h5diff, all but /provenance (exact: no tolerance). The scenes cover each kernel path:
# the blocked pass (Haff-Werner, frictionless), the scalar pass with history (Cundall-Strack),
# the paper's torque signs (a guard stop: the run.failed.h5 files are compared), the flat floor
# (container.bottom: flat) with and without history, both integrators, and the paper scene
# shortened. Exit 1 on any difference. Not part of ctest.
#
# usage: tests/bench/bit_identity.sh BASE_STUDY NEW_STUDY [WORKDIR]   (from the repository root)
set -euo pipefail
base="${1:?usage: bit_identity.sh BASE_STUDY NEW_STUDY [WORKDIR]}"
new="${2:?usage: bit_identity.sh BASE_STUDY NEW_STUDY [WORKDIR]}"
work="${3:-$(mktemp -d /tmp/gs_bitident.XXXXXX)}"
command -v h5diff >/dev/null || { echo "bit_identity.sh: h5diff not found (hdf5-tools)" >&2; exit 2; }
small=studies/scenes/small.yaml
paper=studies/scenes/paper.yaml
[[ -f $small ]] || { echo "bit_identity.sh: run from the repository root" >&2; exit 2; }
mkdir -p "$work"

gear='s/^  scheme: verlet/  scheme: gear6/; s/^  dt: [0-9.e+-]*$/  dt: 1.0e-5/'
cs='s/^  tangential: haff_werner$/  tangential: cundall_strack/'
hwp='s/^  tangential: haff_werner$/  tangential: haff_werner_paper/'
floor='s/^  wall_radii: {min: 0.6, max: 1.4}$/&\n  bottom: flat/'
short='s/^  transient_cycles: .*/  transient_cycles: 2/; s/^  averaged_cycles: .*/  averaged_cycles: 4/; s/^  block_cycles: .*/  block_cycles: 2/'
# name | source scene | sed program
cases=(
    "small|$small|"
    "small_gear6|$small|$gear"
    "small_cs|$small|$cs"
    "small_cs_gear6|$small|$cs; $gear"
    "small_mu0|$small|s/^  mu: 0.5/  mu: 0.0/"
    "small_floor|$small|$floor"
    "small_floor_cs_gear6|$small|$floor; $cs; $gear"
    "paper_short|$paper|$short"
    "paper_short_cs_gear6|$paper|$short; $cs; $gear"
    "paper_short_hwp_gear6|$paper|$short; $hwp; $gear"
)
fail=0
for c in "${cases[@]}"; do
    IFS='|' read -r name src prog <<<"$c"
    sed -e "$prog" "$src" | sed -e "s/^name: .*/name: $name/" >"$work/$name.yaml"
    for side in base new; do
        bin=$base; [[ $side == new ]] && bin=$new
        rm -rf "$work/$side/$name"
        "$bin" run "$work/$name.yaml" --out "$work/$side/$name" --quiet >"$work/$side-$name.log" 2>&1 || true
    done
    f=run.h5
    [[ -f $work/base/$name/$f ]] || f=run.failed.h5
    if [[ ! -f $work/base/$name/$f || ! -f $work/new/$name/$f ]]; then
        echo "DIFFERENT $name: $f missing on one side (logs in $work)"; fail=1; continue
    fi
    if h5diff --exclude-path /provenance "$work/base/$name/$f" "$work/new/$name/$f" >"$work/$name.diff" 2>&1; then
        echo "identical $name ($f)"
    else
        echo "DIFFERENT $name ($f): $(tail -n 2 "$work/$name.diff" | tr '\n' ' ')"; fail=1
    fi
done
exit $fail
