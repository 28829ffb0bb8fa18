# Local executor, cache and growth: a tiny sweep runs with --jobs 2; a rerun computes nothing and
# touches no file; dry-run and status report it; --shard selects every N-th run; a grown sweep
# (more points, a third replica) reuses the six runs, with unchanged ids and seeds; a different
# sweep is refused on the folder, which it leaves untouched.
source "$(dirname "$0")/lib.sh" "$@"
R=$OUT/r
expect_rc 0 "$OUT/1.log" "$STUDY" run "$SWEEPS/tiny.yaml" --out "$R" --jobs 2
expect_in "$OUT/1.log" "tiny: 6 of 6 runs done, 0 failed (6 computed now, 0 already done)"
"$CHECK" files "$R" || fail "run files"
"$CHECK" provenance "$R" || fail "provenance"
cmp "$R/sweep.yaml" "$SWEEPS/tiny.yaml" || fail "sweep.yaml is not the sweep file"
head -1 "$R/index.csv" | grep -qx "id,material.gamma_n,replica,seed,state,wall_seconds,error" ||
    fail "index.csv header"
[ "$(grep -c ',done,' "$R/index.csv")" = 6 ] || fail "index.csv: 6 done rows"
[ "$("$CHECK" attr "$R/runs/$(sed -n 2p "$R/index.csv" | cut -d, -f1)/run.h5" executor)" = local ] ||
    fail "executor provenance"
mtimes "$R" >"$OUT/before"

expect_rc 0 "$OUT/2.log" "$STUDY" run "$SWEEPS/tiny.yaml" --out "$R"
expect_in "$OUT/2.log" "(0 computed now, 6 already done)"
mtimes "$R" >"$OUT/after"
cmp "$OUT/before" "$OUT/after" || fail "a rerun touched finished runs"

expect_rc 0 "$OUT/status.log" "$STUDY" status "$R"
expect_in "$OUT/status.log" "done 6, failed 0, running 0, pending 0"
expect_in "$OUT/status.log" "wall time"
expect_rc 0 "$OUT/dry.log" "$STUDY" run "$SWEEPS/tiny.yaml" --out "$R" --dry-run
expect_in "$OUT/dry.log" "6 runs: 6 done, 0 failed, 0 running elsewhere, 0 to run"
expect_rc 0 "$OUT/shard.log" "$STUDY" run "$SWEEPS/tiny.yaml" --out "$R" --dry-run --shard 1/2
expect_in "$OUT/shard.log" "shard 1/2: 3 of the 6 runs"
[ "$(awk 'length($2) == 16 {print $1}' "$OUT/shard.log" | tr '\n' ' ')" = "1 3 5 " ] ||
    fail "--shard 1/2 lists runs 1 3 5"

# The sweep grows: 5 points including the old 3, and 3 replicas.
sed -e 's#scene: tiny_scene.yaml#scene: '"$SWEEPS"'/tiny_scene.yaml#' \
    -e 's/replicas: 2/replicas: 3/' -e 's/\[100, 10000, 3\]/[100, 10000, 5]/' \
    "$SWEEPS/tiny.yaml" >"$OUT/grown.yaml"
expect_rc 0 "$OUT/grown-dry.log" "$STUDY" run "$OUT/grown.yaml" --out "$R" --dry-run
expect_in "$OUT/grown-dry.log" "15 runs: 6 done, 0 failed, 0 running elsewhere, 9 to run"
for id in $(cut -d, -f1,4 "$R/index.csv" | tail -n +2); do # id,seed of the old runs
    grep -q "${id%,*} *done *[0-9] *${id#*,} " "$OUT/grown-dry.log" ||
        fail "run ${id%,*} lost its id or seed in the grown sweep"
done
expect_rc 0 "$OUT/grown.log" "$STUDY" run "$OUT/grown.yaml" --out "$R" --jobs 2 --quiet
expect_in "$OUT/grown.log" "tiny: 15 of 15 runs done, 0 failed (9 computed now, 6 already done)"
mtimes "$R" | grep -F -f <(cut -d' ' -f1 "$OUT/before") >"$OUT/after-grown"
cmp "$OUT/before" "$OUT/after-grown" || fail "growing the sweep touched finished runs"

# Another sweep on this folder: refused, nothing changed.
sed 's/^name: tiny/name: other/' "$OUT/grown.yaml" >"$OUT/other.yaml"
find "$R" -printf '%p %T@ %s\n' | sort >"$OUT/tree-before"
expect_rc 2 "$OUT/other.log" "$STUDY" run "$OUT/other.yaml" --out "$R"
expect_in "$OUT/other.log" "--out $R: output folder '$R' belongs to the sweep 'tiny'"
find "$R" -printf '%p %T@ %s\n' | sort >"$OUT/tree-after"
cmp "$OUT/tree-before" "$OUT/tree-after" || fail "a refused sweep changed the folder"
# A folder that is not a sweep's: refused too.
mkdir -p "$OUT/plain" && touch "$OUT/plain/run.h5"
expect_rc 2 "$OUT/plain.log" "$STUDY" run "$SWEEPS/tiny.yaml" --out "$OUT/plain"
expect_in "$OUT/plain.log" "is not empty and has no sweep.yaml"
echo "ok"
