#!/usr/bin/env bash
# Interleaved speed comparison on the paper scene: `study bench` (Verlet and Gear-6 at dt = 2e-5,
# for one or more study binaries, e.g. before/after a change) against LAMMPS running the same
# scene from ../shared/peers/lammps (its README's command), round after round, so that the load
# of a shared machine hits every contender alike. Prints medians (min-max) of wall-clock and CPU
# microseconds per step, of the per-round ratio LAMMPS / contender, and of each contender's CPU
# and wall time over the first contender's (same integrator; CPU n/a for a binary whose
# `study bench` does not report it). Not part of ctest.
#
# usage: tests/bench/vs_lammps.sh [-r ROUNDS] [-n STEPS] [-o DIR] [--no-lammps] [LABEL=STUDY ...]
#   default contender: this=build/study; run from the repository root.
#   LAMMPS_DIR (default ../shared/peers/lammps) and LMP (default lmp) override the peer.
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
    -h | --help) sed -n '2,12p' "$0"; exit 0 ;;
    *=*) bins+=("$1"); shift ;;
    *) echo "vs_lammps.sh: unexpected argument '$1' (see --help)" >&2; exit 2 ;;
    esac
done
[[ ${#bins[@]} -gt 0 ]] || bins=("this=build/study")
scene=studies/scenes/paper.yaml
[[ -f $scene ]] || { echo "vs_lammps.sh: run from the repository root ($scene not found)" >&2; exit 2; }
ldir="${LAMMPS_DIR:-../shared/peers/lammps}"
lmp="${LMP:-lmp}"
if [[ $lammps == 1 ]]; then
    [[ -f $ldir/shaker.in ]] || { echo "vs_lammps.sh: no $ldir/shaker.in (set LAMMPS_DIR)" >&2; exit 2; }
    command -v "$lmp" >/dev/null || { echo "vs_lammps.sh: '$lmp' not found (set LMP)" >&2; exit 2; }
    ldir="$(cd "$ldir" && pwd)"
fi
[[ -n $out ]] || out="$(mktemp -d /tmp/vs_lammps.XXXXXX)"
mkdir -p "$out"
rows="$out/rounds.tsv"
printf 'round\tcontender\twall_us\tcpu_us\trebuilds\tcontacts\n' >"$rows"
echo "load at start: $(uptime)" | tee "$out/load.txt"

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
        (cd "$out" && "$lmp" -in "$ldir/shaker.in" -var datafile "$ldir/bed_N1000.data" \
            -var gamman 1e3 -var nsettle 0 -var nwarm 10000 -var nshake "$steps" \
            -log "$log" -screen none)
        python3 - "$r" "$log" >>"$rows" <<'EOF'
import re, sys
t = open(sys.argv[2]).read().split("TIMED_RUN_BEGIN")[-1]
m = re.search(r"Loop time of ([\d.eE+-]+) on \d+ procs for (\d+) steps", t)
us = float(m.group(1)) / int(m.group(2)) * 1e6
c = re.search(r"([\d.]+)% CPU use", t)
cpu = us * float(c.group(1)) / 100 if c else us
b = re.search(r"Neighbor list builds = (\d+)", t)
print(f"{sys.argv[1]}\tlammps\t{us}\t{cpu}\t{b.group(1) if b else 0}\tnan")
EOF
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
