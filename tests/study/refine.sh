# Refinement (docs/studies.md, "Refining a boundary"): a refined sweep on the tiny scene (5-point
# logspace grid, 2 replicas, response R, whose classes on this grid are + - + + +, so it refines
# two brackets) runs round after round locally; every refined point's runs have the id and seed of
# the finer uniform grid they belong to; a rerun computes nothing; status and --dry-run show the
# rounds; two shards run alternately until the refinement ends reach the same points and runs; a
# top-up (refine.replicas) adds only the third replicas of undecided bracket ends, with a grid's
# ids and seeds, and two shards reach the same top-up; a bad refine block is refused with its
# line.
source "$(dirname "$0")/lib.sh" "$@"
cat >"$OUT/t.yaml" <<EOF
name: tiny-refine
scene: $SWEEPS/tiny_scene.yaml
seed: 42
replicas: 2
vary:
  material.gamma_n: {logspace: [100, 10000, 5]}
refine:
  axis: material.gamma_n
  response: R
  width: 0.5
  max_runs: 20
EOF
R=$OUT/r
expect_rc 0 "$OUT/1.log" "$STUDY" run "$OUT/t.yaml" --out "$R" --jobs 2 --quiet
state=$(sed -n 's/^# state: \([a-z]*\):.*/\1/p' "$R/refine.csv")
case $state in converged | budget | stuck) ;; *) fail "refinement not finished: '$state'" ;; esac
rounds=$(awk -F, 'NR > 4 && $1 > m {m = $1} END {print m + 0}' "$R/refine.csv")
[ "$rounds" -ge 1 ] || fail "no refinement round (the premise of this test: R is + - + + + on the grid)"
rows=$(awk -F, 'NR > 4' "$R/refine.csv" | wc -l)
[ "$(tail -n +2 "$R/index.csv" | wc -l)" = $((2 * rows)) ] || fail "index.csv: 2 runs per point"
[ "$(grep -c ',done,' "$R/index.csv")" = $((2 * rows)) ] || fail "every run done"

# Each point (depth d, index i) is point i of logspace [100, 10000, 4 * 2^d + 1]: same id, seed.
awk -F, 'NR > 4 {print $2, $3, $4}' "$R/refine.csv" | while read -r value depth index; do
    count=$((4 * (1 << depth) + 1))
    sed -e "s/\[100, 10000, 5\]/[100, 10000, $count]/" -e '/^refine:/,$d' "$OUT/t.yaml" \
        >"$OUT/grid$count.yaml"
    "$STUDY" run "$OUT/grid$count.yaml" --dry-run --out "$OUT/never-$count" >"$OUT/grid$count.log" ||
        fail "dry run of the $count-point grid"
    for rep in 0 1; do
        want=$(awk -v i=$((2 * index + rep)) '$1 == i && length($2) == 16 {print $2 "," $5}' \
            "$OUT/grid$count.log")
        got=$(awk -F, -v v="$value" -v r=$rep '$2 == v && $3 == r {print $1 "," $4}' "$R/index.csv")
        [ -n "$want" ] && [ "$want" = "$got" ] ||
            fail "point $value (depth $depth, index $index) replica $rep: id,seed '$got', grid has '$want'"
    done
done || exit 1

# A rerun computes nothing and changes no run file.
mtimes "$R" >"$OUT/before"
cp "$R/refine.csv" "$OUT/refine-before.csv"
expect_rc 0 "$OUT/2.log" "$STUDY" run "$OUT/t.yaml" --out "$R"
expect_in "$OUT/2.log" "(0 computed now, $((2 * rows)) already done)"
expect_in "$OUT/2.log" "refinement $state"
mtimes "$R" >"$OUT/after"
cmp "$OUT/before" "$OUT/after" || fail "a rerun touched finished runs"
cmp "$R/refine.csv" "$OUT/refine-before.csv" || fail "a rerun changed refine.csv"
expect_rc 0 "$OUT/status.log" "$STUDY" status "$R"
expect_in "$OUT/status.log" "state: $state"
expect_in "$OUT/status.log" "round 0: 5 points"
expect_in "$OUT/status.log" "round 1: "
expect_rc 0 "$OUT/dry.log" "$STUDY" run "$OUT/t.yaml" --out "$R" --dry-run
expect_in "$OUT/dry.log" "refinement of material.gamma_n by R: $((rounds + 1)) rounds so far, $state"

# Two shards, alternately, each rerun until the refinement has ended: the same points and runs.
S=$OUT/s
for pass in 1 2 3 4 5 6 7 8; do
    for k in 0 1; do
        "$STUDY" run "$OUT/t.yaml" --out "$S" --shard $k/2 >"$OUT/shard$pass-$k.log" 2>&1 ||
            fail "shard $k/2, pass $pass"
    done
    grep -q '^# state: \(converged\|budget\|stuck\)' "$S/refine.csv" && break
done
cmp "$R/refine.csv" "$S/refine.csv" || fail "shards reached other points than the local run"
cmp <(cut -d, -f1 "$R/index.csv" | sort) <(cut -d, -f1 "$S/index.csv" | sort) ||
    fail "shards ran other runs"
grep -q "runs of other shards or runners" "$OUT"/shard*-0.log ||
    fail "shard 0 never reported waiting for shard 1's runs"

# Top-up (refine.replicas: 3) of the finished folder: the undecided bracket ends get a third
# replica, each the run of replica 2 in the 3-replica grid the point belongs to; nothing else is
# recomputed; refine.csv, index.csv and status show it.
sed 's/^  max_runs: 20$/  max_runs: 26\n  replicas: 3/' "$OUT/t.yaml" >"$OUT/t3.yaml"
grep -q '^  replicas: 3$' "$OUT/t3.yaml" || fail "t3.yaml: no replicas key"
expect_rc 0 "$OUT/3.log" "$STUDY" run "$OUT/t3.yaml" --out "$R" --jobs 2
expect_in "$R/refine.csv" "(bracket ends topped up to 3)"
expect_in "$R/refine.csv" "round,value,depth,index,class,runs,done,failed,topup_round"
topped=$(awk -F, 'NR > 4 && $9 != ""' "$R/refine.csv" | wc -l)
[ "$topped" -ge 1 ] || fail "no bracket end topped up (with 2 seeds a t-test at 1 dof rarely decides)"
awk -F, 'NR > 4 && $9 != "" && $6 != 3 {exit 1}' "$R/refine.csv" || fail "a topped-up point without 3 runs"
awk -F, 'NR > 4 && $9 == "" && $6 != 2 {exit 1}' "$R/refine.csv" || fail "a point not topped up without 2 runs"
total=$(awk -F, 'NR > 4 {n += $6} END {print n}' "$R/refine.csv")
[ "$(tail -n +2 "$R/index.csv" | wc -l)" = "$total" ] || fail "index.csv: not the runs of refine.csv"
expect_in "$OUT/3.log" "computed now, $((2 * rows)) already done)"
mtimes "$R" >"$OUT/after3"
[ -z "$(comm -23 "$OUT/before" "$OUT/after3")" ] || fail "the top-up touched finished runs"
[ "$(wc -l <"$OUT/after3")" = "$total" ] || fail "run files: not the $total of refine.csv"
awk -F, 'NR > 4 && $9 != "" {print $2, $3, $4}' "$R/refine.csv" | while read -r value depth index; do
    count=$((4 * (1 << depth) + 1))
    sed -e "s/\[100, 10000, 5\]/[100, 10000, $count]/" -e 's/^replicas: 2$/replicas: 3/' \
        -e '/^refine:/,$d' "$OUT/t.yaml" >"$OUT/grid3-$count.yaml"
    "$STUDY" run "$OUT/grid3-$count.yaml" --dry-run --out "$OUT/never3-$count" >"$OUT/grid3-$count.log" ||
        fail "dry run of the 3-replica $count-point grid"
    want=$(awk -v i=$((3 * index + 2)) '$1 == i && length($2) == 16 {print $2 "," $5}' \
        "$OUT/grid3-$count.log")
    got=$(awk -F, -v v="$value" '$2 == v && $3 == 2 {print $1 "," $4}' "$R/index.csv")
    [ -n "$want" ] && [ "$want" = "$got" ] ||
        fail "point $value replica 2: id,seed '$got', the 3-replica grid has '$want'"
done || exit 1
expect_rc 0 "$OUT/status3.log" "$STUDY" status "$R"
expect_in "$OUT/status3.log" ": topped up "
# The same sweep with its top-up from an empty folder by two shards, alternately: the same rounds.
S3=$OUT/s3
for pass in 1 2 3 4 5 6 7 8 9 10; do
    for k in 0 1; do
        "$STUDY" run "$OUT/t3.yaml" --out "$S3" --shard $k/2 >"$OUT/shard3-$pass-$k.log" 2>&1 ||
            fail "top-up sweep: shard $k/2, pass $pass"
    done
    grep -q '^# state: \(converged\|budget\|stuck\)' "$S3/refine.csv" && break
done
cmp "$R/refine.csv" "$S3/refine.csv" || fail "shards reached another top-up than the local run"
cmp <(cut -d, -f1 "$R/index.csv" | sort) <(cut -d, -f1 "$S3/index.csv" | sort) ||
    fail "shards ran other runs with the top-up"
# A bad value names its line and key.
sed 's/^  replicas: 3$/  replicas: 2/' "$OUT/t3.yaml" >"$OUT/bad3.yaml"
expect_rc 2 "$OUT/bad3.log" "$STUDY" run "$OUT/bad3.yaml" --out "$R"
expect_in "$OUT/bad3.log" "bad3.yaml:12: refine key 'replicas': expected an integer > the sweep's 2 replicas"

# A bad refine block: refused with its file and line, nothing written.
sed 's/  axis: material.gamma_n/  axis: material.mu/' "$OUT/t.yaml" >"$OUT/bad.yaml"
expect_rc 2 "$OUT/bad.log" "$STUDY" run "$OUT/bad.yaml" --out "$OUT/bad"
expect_in "$OUT/bad.log" "bad.yaml:8: refine key 'axis': 'material.mu' is not an axis of 'vary'"
[ ! -e "$OUT/bad" ] || fail "a refused sweep wrote its folder"
echo "ok"
