#!/usr/bin/env bash
# Interleaved speed comparison on the paper scene: `study bench` (Verlet and Gear-6 at dt = 2e-5,
# for one or more study binaries, e.g. before/after a change) against LAMMPS running the same
# scene from the deck in tests/bench/lammps/ (make_bed.sh writes the bed, shaker.in settles it
# once, untimed, then times 10000 warm-up + STEPS shaken steps per round on one core), round
# after round, so that the load of a shared machine hits every contender alike. Prints medians
# (min-max) of wall-clock and CPU microseconds per step, of the per-round ratio LAMMPS /
# contender, and of each contender's CPU and wall time over the first contender's (same
# integrator; CPU n/a for a binary whose `study bench` does not report it). Not part of ctest.
#
# usage: tests/bench/vs_lammps.sh [-r ROUNDS] [-n STEPS] [-o DIR] [--no-lammps] [LABEL=STUDY ...]
#   default contender: this=build/study; run from the repository root.
#   LAMMPS_DIR (default tests/bench/lammps: a folder with make_bed.sh and shaker.in of the same
#   interface) and LMP (default lmp) override the LAMMPS deck and binary.
set -euo pipefail

rounds=7
steps=20000
out=""
lammps=1
bins=()
while [[ $# -gt 0 ]]; do
    case "$1" in
    -r) rounds="$2"; shift 2 ;;
    -n) steps="$2"; shift 2 ;;
    -o) out="$2"; shift 2 ;;
    --no-lammps) lammps=0; shift ;;
    -h | --help) sed -n '2,14p' "$0"; exit 0 ;;
    *=*) bins+=("$1"); shift ;;
    *) echo "vs_lammps.sh: unexpected argument '$1' (see --help)" >&2; exit 2 ;;
    esac
done
[[ ${#bins[@]} -gt 0 ]] || bins=("this=build/study")
scene=studies/scenes/paper.yaml
[[ -f $scene ]] || { echo "vs_lammps.sh: run from the repository root ($scene not found)" >&2; exit 2; }
ldir="${LAMMPS_DIR:-tests/bench/lammps}"
lmp="${LMP:-lmp}"
if [[ $lammps == 1 ]]; then
    [[ -f $ldir/shaker.in && -x $ldir/make_bed.sh ]] ||
        { echo "vs_lammps.sh: no $ldir/shaker.in and make_bed.sh (set LAMMPS_DIR)" >&2; exit 2; }
    command -v "$lmp" >/dev/null || { echo "vs_lammps.sh: '$lmp' not found (set LMP)" >&2; exit 2; }
    ldir="$(cd "$ldir" && pwd)"
fi
[[ -n $out ]] || out="$(mktemp -d /tmp/vs_lammps.XXXXXX)"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
rows="$out/rounds.tsv"
printf 'round\tcontender\twall_us\tcpu_us\trebuilds\tcontacts\n' >"$rows"
echo "load at start: $(uptime)" | tee "$out/load.txt"
if [[ $lammps == 1 ]]; then
    echo "settling the LAMMPS bed (once, not timed)"
    "$ldir/make_bed.sh" >"$out/bed.data"
    (cd "$out" && "$lmp" -in "$ldir/shaker.in" -var stage settle -var bed bed.data \
        -var settled settled.data -log settle.log -screen none)
fi

for ((r = 1; r <= rounds; ++r)); do
    for b in "${bins[@]}"; do
        label="${b%%=*}"
        exe="${b#*=}"
        for integ in verlet gear6; do
            j="$("$exe" bench "$scene" --integrator "$integ" --dt 2e-5 -n "$steps" --json)"
            python3 - "$r" "$label/$integ" "$j" >>"$rows" <<'EOF'
import json, sys
d = json.loads(sys.argv[3])
print(f"{sys.argv[1]}\t{sys.argv[2]}\t{d['us_per_step']}\t{d.get('cpu_us_per_step', 'nan')}"
      f"\t{d['rebuilds']}\t{d['contacts_per_step']}")
EOF
        done
    done
    if [[ $lammps == 1 ]]; then
        log="$out/lammps_$r.log"
        (cd "$out" && "$lmp" -in "$ldir/shaker.in" -var stage time -var settled settled.data \
            -var gamma_n 1e3 -var nwarm 10000 -var ntimed "$steps" -log "$log" -screen none)
        # The timed run's "Loop time" (wall seconds), its CPU share and its list builds.
        awk -v round="$r" '
            /^TIMED_BEGIN/ { timed = 1 }
            timed && /^Loop time of/ { loop = $4; n = $9 }
            timed && /% CPU use/ { cpu = $1; sub(/%/, "", cpu) }
            timed && /^Neighbor list builds/ { builds = $5 }
            END {
                if (!n) { print "vs_lammps.sh: no timed run in the LAMMPS log" > "/dev/stderr"; exit 1 }
                us = loop / n * 1e6
                printf "%s\tlammps\t%.6g\t%.6g\t%d\tnan\n", round, us, cpu ? us * cpu / 100 : us, builds
            }' "$log" >>"$rows"
    fi
    echo "round $r/$rounds done ($(uptime | sed 's/.*load/load/'))"
done
echo "load at end: $(uptime)" | tee -a "$out/load.txt"

python3 - "$rows" <<'EOF'
import csv, statistics as st, sys
rows = list(csv.DictReader(open(sys.argv[1]), delimiter="\t"))
names = list(dict.fromkeys(r["contender"] for r in rows))
by = {(r["round"], r["contender"]): r for r in rows}
rounds = sorted({r["round"] for r in rows}, key=int)
def fmt(v):
    if not v or any(x != x for x in v):  # a binary without cpu_us_per_step
        return "n/a"
    return f"{st.median(v):.2f} ({min(v):.2f}-{max(v):.2f})"
print(f"\n{len(rounds)} rounds; medians (min-max); ratio = LAMMPS / contender, per round")
print(f"{'contender':<24} {'wall us/step':>22} {'CPU us/step':>22} {'ratio (wall)':>20} {'ratio (CPU)':>20}")
for n in names:
    w = [float(by[(r, n)]["wall_us"]) for r in rounds if (r, n) in by]
    c = [float(by[(r, n)]["cpu_us"]) for r in rounds if (r, n) in by]
    line = f"{n:<24} {fmt(w):>22} {fmt(c):>22}"
    if "lammps" in names:
        rw = [float(by[(r, "lammps")]["wall_us"]) / float(by[(r, n)]["wall_us"])
              for r in rounds if (r, n) in by and (r, "lammps") in by]
        rc = [float(by[(r, "lammps")]["cpu_us"]) / float(by[(r, n)]["cpu_us"])
              for r in rounds if (r, n) in by and (r, "lammps") in by]
        line += f" {fmt(rw):>20} {fmt(rc):>20}"
    base = names[0].split("/")[0] + "/" + n.split("/")[-1]
    if n != "lammps" and base != n and base in names:
        for col, what in (("cpu_us", "CPU"), ("wall_us", "wall")):
            rb = [float(by[(r, n)][col]) / float(by[(r, base)][col])
                  for r in rounds if (r, n) in by and (r, base) in by]
            line += f"   {what} / {base}: {fmt(rb)}"
    print(line)
EOF
echo "rows: $rows"
