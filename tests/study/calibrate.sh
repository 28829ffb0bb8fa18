# The calibrate study kind (docs/calibration.md, "The calibrate study kind"): a tiny calibration
# on studies/scenes/small.yaml (150 grains, 1 + 2 cycles) over the box width (uniform) and the
# time step as a two-level choice whose second level trips the stability guard in every run, one
# target (the surface height at gamma_n 5000), 2 replicas, 2 waves of 6 and 3 points per level.
# --dry-run and `study design` show wave 1 and write nothing; the run makes both waves (36 runs),
# writes waves/wave_1.csv, wave_2.csv and summary.csv, records the failed level's runs without
# emulating them; a second `study run` computes nothing and writes identical waves files; a run
# of wave 2 deleted is recomputed alone with the same result (resume); bad calibrate blocks are
# refused with file:line and the key. Then the figures' data (nroy.csv, map_K_L.csv, loo_K.csv
# against summary.csv and wave_1.csv), integer and coupled factors (the runs' scenes), a
# transition target on a gamma_n grid, and the dry run of studies/sweeps/calibrate-fig2.yaml.
source "$(dirname "$0")/lib.sh" "$@"
cat >"$OUT/c.yaml" <<END_OF_SWEEP
name: tiny-calibrate
scene: $SRC/studies/scenes/small.yaml
seed: 7
set:
  schedule.transient_cycles: 1
  schedule.averaged_cycles: 2
  output.block_cycles: 1
calibrate:
  factors:
    container.width: {uniform: [24, 40]}
    integrator.dt: {choice: [2.0e-5, 4.0e-4]}
  targets:
    - {response: surface, gamma_n: 5000, value: 30, sd: 1}
  replicas: 2
  waves: {first: 6, per_wave: 3, candidates: 500, max: 2}
END_OF_SWEEP
R=$OUT/r

# What wave 1 runs: 6 points x 2 levels x 1 gamma_n x 2 replicas; nothing written.
expect_rc 0 "$OUT/dry.log" "$STUDY" run "$OUT/c.yaml" --out "$R" --dry-run
expect_in "$OUT/dry.log" "calibration: 1 wave planned so far (running: wave 1 has runs not finished)"
expect_in "$OUT/dry.log" "24 runs (calibration, 1 wave so far, 2 replicas per point and gamma_n), scene"
expect_in "$OUT/dry.log" "24 runs: 0 done, 0 failed, 0 running elsewhere, 24 to run"
[ ! -e "$R" ] || fail "--dry-run wrote $R"
"$STUDY" design "$OUT/c.yaml" >"$OUT/design.csv" || fail "study design"
head -1 "$OUT/design.csv" |
    grep -qx 'id,seed,replica,block,container.width,integrator.dt,material.gamma_n' ||
    fail "design header: $(head -1 "$OUT/design.csv")"
[ "$(tail -n +2 "$OUT/design.csv" | wc -l)" = 24 ] || fail "design: 24 rows of wave 1"
[ "$(grep -c ',5000$' "$OUT/design.csv")" = 24 ] || fail "design: every run at the target's gamma_n"

# The run: exit 1 (the second level's runs fail), both waves.
expect_rc 1 "$OUT/1.log" "$STUDY" run "$OUT/c.yaml" --out "$R" --jobs 2 --quiet
for f in wave_1.csv wave_2.csv summary.csv; do
    [ -s "$R/waves/$f" ] || fail "waves/$f missing"
done
[ "$(tail -n +2 "$R/index.csv" | wc -l)" = 36 ] || fail "index.csv: 36 runs"
[ "$(grep -c ',done,' "$R/index.csv")" = 18 ] || fail "18 runs done (the 2e-5 level)"
[ "$(grep -c ',failed,' "$R/index.csv")" = 18 ] || fail "18 runs failed (the 4e-4 level)"
# wave_K.csv: one row per point; a failed point has no responses and is not emulated.
[ "$(grep -c '^1,' "$R/waves/wave_1.csv")" = 12 ] || fail "wave 1: 12 points"
[ "$(grep -c '^2,' "$R/waves/wave_2.csv")" = 6 ] || fail "wave 2: 6 points"
awk -F, '$1 == 1 && $4 == "4.0e-4" && !($6 == 2 && $7 == "no" && $8 == "")' \
    "$R/waves/wave_1.csv" | grep -q . && fail "a 4e-4 point is not recorded as failed"
awk -F, '$1 == 1 && $4 == "2.0e-5" && !($6 == 0 && $7 == "yes" && $8 != "" && $10 != "")' \
    "$R/waves/wave_1.csv" | grep -q . && fail "a 2e-5 point lacks its response or implausibility"
# Wave 2's design lies in wave 1's space not ruled out: wave 1's emulator calls it plausible,
# so its implausibility after wave 1 was <= 3; after wave 2 it is recomputed, at least present.
awk -F, '$1 == 2 && $4 == "2.0e-5" && $10 == ""' "$R/waves/wave_2.csv" | grep -q . &&
    fail "a wave-2 point lacks its implausibility"
# summary.csv: runs and failures per wave, NROY per level, LOO verdicts, the nroy line.
grep -q '^1,24,12,' "$R/waves/summary.csv" || fail "summary: wave 1 24 runs, 12 failed"
grep -q '^2,12,6,' "$R/waves/summary.csv" || fail "summary: wave 2 12 runs, 6 failed"
grep -q 'loo_2.0e-5_surface@5000' "$R/waves/summary.csv" || fail "summary: LOO column"
# run_seconds: the wall seconds of the wave's runs, those index.csv lists (wave 1: its first 24
# rows), within index.csv's rounding (3 decimals a run: 24 x 0.0005 s) and summary.csv's (6
# significant digits).
w1=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "wall_seconds") c = i }
              NR > 1 && NR <= 25 { s += $c } END { printf "%.6g", s }' "$R/index.csv")
awk -F, -v w="$w1" '$1 == 1 && $4 + 0 > 0 && ($4 - w) ^ 2 <= (0.012 + 1e-5 * w) ^ 2 { ok = 1 }
                    END { exit !ok }' \
    "$R/waves/summary.csv" || fail "summary: wave 1's run_seconds is not index.csv's $w1"
grep -q '^# nroy: ' "$R/waves/summary.csv" || fail "summary: nroy line"
# best.csv: per level the least implausible run point (a design point of some wave, no more
# implausible after wave 2 than any wave-2 point, which wave_2.csv judges by the same emulators)
# and emulated candidate; the failed level has no run point and no emulator (implausibility 0).
grep -qx 'wave,level,kind,container.width,integrator.dt,implausibility,I_surface@5000,E_surface@5000,sd_surface@5000' \
    "$R/waves/best.csv" || fail "best.csv: header"
[ "$(grep -c '^2,2.0e-5,run,' "$R/waves/best.csv")" = 1 ] || fail "best.csv: the run point"
[ "$(grep -c '^2,2.0e-5,emulated,' "$R/waves/best.csv")" = 1 ] || fail "best.csv: emulated"
grep -q '^2,4.0e-4,run,' "$R/waves/best.csv" && fail "best.csv: a failed level has a run point"
grep -q '^2,4.0e-4,emulated,[0-9.]*,4.0e-4,0,,,$' "$R/waves/best.csv" ||
    fail "best.csv: the failed level's candidate is not judged"
awk -F, 'FILENAME ~ /best/ { if ($3 == "run") { w = $4; I = $6 } next }
    /^#/ || $1 == "wave" || $7 != "yes" { next }
    $3 == w { seen = 1 }
    $1 == 2 && $4 == "2.0e-5" && $10 + 0 < I - 1e-6 { bad = 1 }
    END { exit !(seen && !bad) }' "$R/waves/best.csv" "$R/waves/wave_1.csv" "$R/waves/wave_2.csv" ||
    fail "best.csv: the run point is not the least implausible design point"
grep -q '^# state: finished after wave 2' "$R/waves/summary.csv" || fail "summary: state line"
# The figures' data: nroy.csv repeats summary.csv's shares; each map is made from its wave's
# NROY candidates, so its cells' candidates x optical depth add up to the level's share (500
# candidates: the share is a multiple of 1/500, the depths written to 6 digits); the LOO file
# has a row per training point of a fitted emulator, its run values those of wave_1.csv.
awk -F, 'FNR == 1 || /^#/ || $1 == "wave" { next }
    FILENAME ~ /summary/ { s[$1] = $5 "," $6 "," $7; next }
    { n++; if (s[$1] != $2 "," $3 "," $4) bad = 1 }
    END { exit !(n == 2 && !bad) }' "$R/waves/summary.csv" "$R/waves/nroy.csv" ||
    fail "nroy.csv differs from summary.csv"
for w in 1 2; do
    share=$(awk -F, -v w=$w '$1 == w { print $6 }' "$R/waves/summary.csv")
    awk -F, -v share="$share" '/^#/ || $1 == "x" { next }
        { n += $3; if ($3 > 0) k += $3 * $5 }
        END { d = k / n - share; exit !(n == 500 && d < 0.002 && -d < 0.002) }' \
        "$R/waves/map_${w}_1.csv" || fail "map_${w}_1.csv: optical depth does not add up to $share"
done
[ "$(grep -c '^1,2.0e-5,surface@5000,' "$R/waves/loo_1.csv")" = 6 ] ||
    fail "loo_1.csv: 6 training points (the 2e-5 level's 6 points of wave 1)"
# (wave_K.csv has 6 significant digits, loo_K.csv 10: equal to 1e-5 relative.)
awk -F, 'FILENAME ~ /wave_1/ { if ($1 == 1 && $7 == "yes") v[++m] = $8; next }
    /^#/ || $1 == "panel" { next }
    { n++; hit = 0; for (i = 1; i <= m; i++) { d = v[i] - $5; if (d * d <= 1e-10 * $5 * $5) hit = 1 }
      if (!hit) bad = 1 }
    END { exit !(n == 6 && !bad) }' "$R/waves/wave_1.csv" "$R/waves/loo_1.csv" ||
    fail "loo_1.csv: run values not those of wave_1.csv"
if command -v gnuplot >/dev/null && [ -z "${GS_NO_GNUPLOT:-}" ]; then
    for f in nroy map_1_1 map_2_1 loo_1 loo_2; do
        [ -s "$R/waves/figures/$f.png" ] || fail "waves/figures/$f.png missing"
    done
fi
cp -r "$R/waves" "$OUT/waves-1"

# A rerun computes nothing and writes the same waves.
mtimes "$R" >"$OUT/before"
expect_rc 1 "$OUT/2.log" "$STUDY" run "$OUT/c.yaml" --out "$R" --jobs 2
expect_in "$OUT/2.log" "(0 computed now, 18 already done)"
expect_in "$OUT/2.log" "calibration finished after wave 2: "
mtimes "$R" >"$OUT/after"
cmp "$OUT/before" "$OUT/after" || fail "a rerun touched finished runs"
diff -r "$OUT/waves-1" "$R/waves" || fail "a rerun changed the waves files"

# Resume: a wave-2 run lost is the only one computed again; the waves come out the same.
id=$(awk -F, 'NR > 1 && $0 ~ /,done,/ {last = $1} END {print last}' "$R/index.csv")
[ -n "$id" ] || fail "no done run in index.csv"
rm -rf "${R:?}/runs/${id:?}"
expect_rc 1 "$OUT/3.log" "$STUDY" run "$OUT/c.yaml" --out "$R" --jobs 2
expect_in "$OUT/3.log" "(1 computed now, 17 already done)"
# The waves are the same; only wave 2's run_seconds (summary.csv's 4th column) counts the run
# made again.
diff -r -x summary.csv "$OUT/waves-1" "$R/waves" || fail "the resumed waves differ"
diff <(cut -d, --complement -f4 "$OUT/waves-1/summary.csv") \
    <(cut -d, --complement -f4 "$R/waves/summary.csv") || fail "the resumed summary differs"
cmp -s "$OUT/waves-1/summary.csv" "$R/waves/summary.csv" &&
    fail "summary.csv's run_seconds does not count the run made again"

# Bad blocks: file:line: and the key.
bad() { # bad NAME SED-EXPRESSION EXPECTED-TEXT
    sed -e "$2" "$OUT/c.yaml" >"$OUT/$1.yaml"
    expect_rc 2 "$OUT/$1.log" "$STUDY" run "$OUT/$1.yaml" --dry-run --out "$OUT/never"
    expect_in "$OUT/$1.log" "$1.yaml:$3"
}
bad range 's/\[24, 40\]/[40, 24]/' "10: calibrate factor 'container.width' uniform: expected lo < hi"
bad response 's/response: surface/response: regime/' \
    "13: key 'calibrate.targets[1].response': 'regime' is a category"
bad wavekey 's/per_wave:/per_wav:/' "15: calibrate.waves: unknown key 'per_wav'"
bad gamma 's/integrator.dt: {choice/material.gamma_n: {choice/' \
    "11: calibrate factor 'material.gamma_n': gamma_n is the targets' axis"
bad first 's/first: 6/first: 3/' "15: key 'calibrate.waves.first': expected an integer in [4,"
bad replicas 's/replicas: 2/replicas: 1/' "14: key 'calibrate.replicas': expected an integer in [2,"
bad sd 's/sd: 1}/sd: 0}/' "13: key 'calibrate.targets[1].sd': expected a number > 0"
printf 'vary:\n  material.mu: [0.3, 0.5]\n' >>"$OUT/c.yaml"
expect_rc 2 "$OUT/vary.log" "$STUDY" design "$OUT/c.yaml"
expect_in "$OUT/vary.log" "c.yaml:8: key 'calibrate': a calibration designs its own runs"
[ ! -e "$OUT/never" ] || fail "a refused sweep wrote its folder"
# Integer and coupled factors: one wave of 6 points x 2 replicas on the small scene (12 runs of
# 1 + 2 cycles). Each run's scene has an integer grain count equal to index.csv's, and the keys
# the coupled factor sets equal times x^power of its index.csv value (0.6 x and 1.4 x; the
# reader rounds to 12 significant digits, so they agree to a relative 1e-11).
cat >"$OUT/f.yaml" <<END_OF_SWEEP
name: tiny-calibrate-factors
scene: $SRC/studies/scenes/small.yaml
seed: 7
set:
  schedule.transient_cycles: 1
  schedule.averaged_cycles: 2
  output.block_cycles: 1
calibrate:
  factors:
    grains.count: {integer: [120, 160]}
    wall_size:
      loguniform: [0.8, 1.2]
      set:
        container.wall_radii.min: {times: 0.6}
        container.wall_radii.max: {times: 1.4}
    container.width: {uniform: [28, 34]}
  targets:
    - {response: surface, gamma_n: 5000, value: 30, sd: 1}
  replicas: 2
  waves: {first: 6, per_wave: 3, candidates: 500, max: 1}
END_OF_SWEEP
F=$OUT/rf
expect_rc 0 "$OUT/f.log" "$STUDY" run "$OUT/f.yaml" --out "$F" --jobs 2 --quiet
head -1 "$F/index.csv" | grep -q ',grains.count,wall_size,container.width,material.gamma_n' ||
    fail "index.csv header: $(head -1 "$F/index.csv")"
[ "$(tail -n +2 "$F/index.csv" | wc -l)" = 12 ] || fail "factors: 12 runs"
# scene_value FILE SECTION KEY: the value of "  KEY:" under "SECTION:" (or "  SECTION:").
scene_value() {
    awk -v sec="$2" -v key="$3" '
        /^[^ ]/ { top = $1 }
        /^  [^ ]/ { sub2 = $1 }
        { line = $0; sub(/#.*/, "", line) }
        (top == sec ":" && line ~ "^  " key ":") ||
        (sub2 == sec ":" && line ~ "^    " key ":") { split(line, a, ": "); print a[2]; exit }' "$1"
}
col() { head -1 "$F/index.csv" | tr , '\n' | grep -nx "$1" | cut -d: -f1; }
cid=$(col id) ccount=$(col grains.count) csize=$(col wall_size)
checked=0
while IFS=, read -r -a row; do
    id=${row[$((cid - 1))]} n=${row[$((ccount - 1))]} x=${row[$((csize - 1))]}
    sc="$F/runs/$id/scene.yaml"
    [ -s "$sc" ] || fail "no scene.yaml for run $id"
    got=$(scene_value "$sc" grains count)
    [[ "$got" =~ ^[0-9]+$ ]] || fail "run $id: grains.count '$got' is not an integer"
    [ "$got" = "$n" ] || fail "run $id: grains.count $got, index.csv $n"
    rmin=$(scene_value "$sc" wall_radii min) rmax=$(scene_value "$sc" wall_radii max)
    awk -v x="$x" -v a="$rmin" -v b="$rmax" 'BEGIN {
        ea = a / (0.6 * x) - 1; eb = b / (1.4 * x) - 1
        exit !(ea < 1e-11 && -ea < 1e-11 && eb < 1e-11 && -eb < 1e-11) }' ||
        fail "run $id: wall_radii [$rmin, $rmax], expected 0.6 and 1.4 x $x"
    checked=$((checked + 1))
done < <(tail -n +2 "$F/index.csv")
[ "$checked" = 12 ] || fail "checked $checked runs' scenes, expected 12"
# A transition target: the surface height crossing 30 cm at gamma_n 5000 (ln_sd 0.26), emulated
# over (box width, ln gamma_n) on the grid 2000, 5000, 10000 with a value target at 5000 too:
# 4 points x 3 gamma_n x 2 replicas = 24 runs in one wave; wave_1.csv has the response at each
# grid gamma_n once (the value target's column is shared), summary.csv the transition's verdict.
cat >"$OUT/t.yaml" <<END_OF_SWEEP
name: tiny-calibrate-transition
scene: $SRC/studies/scenes/small.yaml
seed: 7
set:
  schedule.transient_cycles: 1
  schedule.averaged_cycles: 2
  output.block_cycles: 1
calibrate:
  factors:
    container.width: {uniform: [24, 40]}
  targets:
    - {response: surface, crosses: 30, at_gamma_n: 5000, ln_sd: 0.26}
    - {response: surface, gamma_n: 5000, value: 30, sd: 1}
  gamma_n: [2000, 5000, 10000]
  replicas: 2
  waves: {first: 4, per_wave: 2, candidates: 500, max: 1}
END_OF_SWEEP
T=$OUT/rt
expect_rc 0 "$OUT/t.log" "$STUDY" run "$OUT/t.yaml" --out "$T" --jobs 2 --quiet
[ "$(tail -n +2 "$T/index.csv" | wc -l)" = 24 ] || fail "transition: 24 runs"
for g in 2000 5000 10000; do
    [ "$(grep -c ",$g,[01],[0-9]*,done," "$T/index.csv")" = 8 ] ||
        fail "transition: 8 runs at gamma_n $g"
done
grep -q '^wave,level,container.width,runs,failed,ok,surface@2000_mean,surface@2000_sd,surface@5000_mean,surface@5000_sd,surface@10000_mean,surface@10000_sd,implausibility,nroy$' \
    "$T/waves/wave_1.csv" || fail "transition: wave_1.csv header: $(grep '^wave' "$T/waves/wave_1.csv")"
[ "$(grep -c '^1,all,.*,6,0,yes,' "$T/waves/wave_1.csv")" = 4 ] ||
    fail "transition: 4 points with 6 runs each"
head -2 "$T/waves/summary.csv" | tail -1 | grep -q ',loo_all_surface=30@5000,loo_all_surface@5000,' ||
    fail "transition: summary.csv's LOO columns"
grep -q '^1,24,0,' "$T/waves/summary.csv" || fail "transition: summary wave 1"
# The Fig. 2 calibration's draft (studies/sweeps/calibrate-fig2.yaml, not run here): its block
# reads and its dry run lists wave 1's 12 points x 3 levels x 5 gamma_n x 2 replicas = 360 runs,
# writing nothing (in a scratch output, whatever results/ holds).
expect_rc 0 "$OUT/fig2.log" "$STUDY" run sweeps/calibrate-fig2.yaml --out "$OUT/fig2" --dry-run
expect_in "$OUT/fig2.log" "360 runs: 0 done, 0 failed, 0 running elsewhere, 360 to run"
[ ! -e "$OUT/fig2" ] || fail "the draft's --dry-run wrote its folder"
echo "calibrate: ok"
