#!/usr/bin/env bash
# Scaling of the time loop with the number of grains: the paper scene with N grains in a box
# widened in proportion (width = 100 cm * N / 1000, so the bed depth and the wall height stay
# the paper's), settled to 10 cm/s instead of 1 cm/s (a few rattling grains keep a large bed
# above 1 cm/s for seconds), `study bench` for Verlet and Gear-6 at dt = 2e-5. Prints cost per
# step, per particle-step and per contact, and memory per particle: the engine's own count of
# the bytes its state holds (state_bytes: particle columns, grid and lists, integrator columns)
# and the process's peak RSS (GNU time) minus the same for a run of N = 250. With gnuplot, also
# DIR/scaling.png: ns per particle-step and per contact against N. Not in ctest.
#
# usage: tests/bench/scaling.sh [-b STUDY] [-o DIR] [N ...]   (default N: 1000 4000 16000 64000)
#   timed steps: 20000 at N = 1000, scaled as 20000 * 1000 / N (at least 500).
#   Run from the repository root.
set -euo pipefail

study=build/study
out=""
ns=()
while [[ $# -gt 0 ]]; do
    case "$1" in
    -b) study="$2"; shift 2 ;;
    -o) out="$2"; shift 2 ;;
    -h | --help) sed -n '2,13p' "$0"; exit 0 ;;
    *) ns+=("$1"); shift ;;
    esac
done
[[ ${#ns[@]} -gt 0 ]] || ns=(1000 4000 16000 64000)
scene=studies/scenes/paper.yaml
[[ -f $scene ]] || { echo "scaling.sh: run from the repository root ($scene not found)" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "scaling.sh: needs GNU time (/usr/bin/time)" >&2; exit 2; }
[[ -n $out ]] || out="$(mktemp -d /tmp/gs_scaling.XXXXXX)"
mkdir -p "$out"
rows="$out/scaling.tsv"
printf 'N\tintegrator\tsteps\tjson\tmax_rss_kb\n' >"$rows"
echo "load at start: $(uptime)" | tee "$out/load.txt"

make_scene() { # N -> scene file
    local n=$1 f="$out/paper_N$1.yaml"
    python3 - "$scene" "$n" "$f" <<'EOF'
import re, sys
src, n, dst = sys.argv[1], int(sys.argv[2]), sys.argv[3]
s = open(src).read()
s = re.sub(r"(?m)^name: .*$", f"name: paper_N{n}", s)
s = re.sub(r"(?m)^(  width: ).*$", lambda m: m.group(1) + repr(100.0 * n / 1000), s)
s = re.sub(r"(?m)^(  count: ).*$", lambda m: m.group(1) + str(n), s)
s, k = re.subn(r"v_rest: [0-9.eE+-]+", "v_rest: 10.0", s)
assert k == 1, "paper.yaml: schedule.settle.v_rest not found"
open(dst, "w").write(s)
EOF
    echo "$f"
}

run() { # N integrator steps
    local f j rss
    f="$(make_scene "$1")"
    j="$(/usr/bin/time -f '%M' -o "$out/rss.txt" "$study" bench "$f" --integrator "$2" --dt 2e-5 \
        -n "$3" --json)"
    rss="$(tail -1 "$out/rss.txt")"
    printf '%s\t%s\t%s\t%s\t%s\n' "$1" "$2" "$3" "$j" "$rss" >>"$rows"
    echo "N = $1, $2: $j (max RSS $rss kB)"
}

run 250 verlet 500 # RSS baseline
for n in "${ns[@]}"; do
    steps=$((20000 * 1000 / n))
    ((steps >= 500)) || steps=500
    for integ in verlet gear6; do
        run "$n" "$integ" "$steps"
    done
done
echo "load at end: $(uptime)" | tee -a "$out/load.txt"

python3 - "$rows" <<'EOF'
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1]), delimiter="\t"))
base = next(r for r in rows if r["N"] == "250")
b = json.loads(base["json"])
b_rss, b_part = float(base["max_rss_kb"]) * 1024, b["particles"]
print("\n| N | particles | integrator | steps | CPU us/step | ns/particle-step | contacts/step "
      "| ns/contact | pairs/step | rebuild every | state B/particle | peak RSS MB | RSS B/particle |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for r in rows:
    if r is base:
        continue
    d = json.loads(r["json"])
    cpu = d.get("cpu_us_per_step", d["us_per_step"])
    rss = float(r["max_rss_kb"]) * 1024
    drss = (rss - b_rss) / (d["particles"] - b_part)
    every = d["steps"] / d["rebuilds"] if d["rebuilds"] else float("inf")
    print(f"| {r['N']} | {d['particles']} | {d['integrator']} | {d['steps']} | {cpu:.1f} "
          f"| {1e3 * cpu / d['particles']:.2f} | {d['contacts_per_step']:.0f} "
          f"| {1e3 * cpu / d['contacts_per_step']:.1f} | {d.get('pairs_per_step', float('nan')):.0f} "
          f"| {every:.0f} | {d.get('state_bytes', 0) / d['particles']:.0f} | {rss / 2**20:.1f} "
          f"| {drss:.0f} |")
with open(sys.argv[1].rsplit("/", 1)[0] + "/scaling.dat", "w") as f:
    f.write("# N integrator ns_per_particle_step ns_per_contact\n")
    for integ in ("verlet", "gear6"):
        for r in rows:
            d = json.loads(r["json"])
            if r is base or d["integrator"] != integ:
                continue
            cpu = d.get("cpu_us_per_step", d["us_per_step"])
            f.write(f"{r['N']} {integ} {1e3 * cpu / d['particles']:.4f} "
                    f"{1e3 * cpu / d['contacts_per_step']:.4f}\n")
        f.write("\n\n")
EOF
if command -v gnuplot >/dev/null; then
    gnuplot <<EOF
set terminal pngcairo size 900,420 font ",10"
set output "$out/scaling.png"
set multiplot layout 1,2 title "grainshake study bench: paper scene widened with N, dt = 2e-5 s, one core, CPU time"
set logscale x
set xlabel "grains N"
set key bottom right
set grid
set yrange [0:*]
set ylabel "ns per particle-step"
plot "$out/scaling.dat" index 0 using 1:3 with linespoints title "velocity Verlet", \\
     "" index 1 using 1:3 with linespoints title "Gear-6"
set ylabel "ns per contact"
plot "$out/scaling.dat" index 0 using 1:4 with linespoints title "velocity Verlet", \\
     "" index 1 using 1:4 with linespoints title "Gear-6"
unset multiplot
EOF
    echo "figure: $out/scaling.png"
fi
echo "rows: $rows"
