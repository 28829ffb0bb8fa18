# A full disk, without root: each limited command runs under a file size limit (ulimit -f) with
# SIGXFSZ ignored, so that a write past the limit fails with EFBIG as a write to a full disk fails
# with ENOSPC. The tiny scene's run file (~100 kB) and checkpoints (~110 kB) are both larger than
# the 90 kB limit; index.csv, failure.yaml, scene.yaml and run.log are far below it.
# - A single run: exit 1 (never a crash), a message naming the run file and the cause, nothing
#   left under run.h5 or as a tmp file; a complete run.h5 already there is left as it was; a
#   checkpoint left by an earlier killed attempt stays, and the next run resumes from it; the
#   results equal those of an unlimited run.
# - A sweep: the runs that cannot be written are recorded as failed with that message, those
#   done before are untouched, and a rerun with --retry-failed computes them, equal to the
#   unlimited sweep's.
source "$(dirname "$0")/lib.sh" "$@"
command -v h5diff >/dev/null || fail "h5diff not found (Debian package hdf5-tools, .ci/install-deps)"
SCENE=$SWEEPS/tiny_scene.yaml
SETS=(--set schedule.transient_cycles=2 --set schedule.averaged_cycles=4
      --set schedule.checkpoint_every=1)
LIMIT_KB=90

# limited CMD...: CMD under the file size limit.
limited() {
    (
        trap '' XFSZ
        ulimit -f "$LIMIT_KB"
        exec "$@"
    )
}

same_run() {
    h5diff --exclude-path /provenance "$1" "$2" >"$OUT/h5diff.log" 2>&1 ||
        { cat "$OUT/h5diff.log"; fail "$2 differs from $1"; }
}

# no_partial DIR: no tmp file of a run file or checkpoint below DIR.
no_partial() {
    local left
    left=$(find "$1" -name '*.tmp' -o -name '*.tmp.*')
    [ -z "$left" ] || fail "partial files left: $left"
}

# 1. A single run.
expect_rc 0 "$OUT/ref.log" "$STUDY" run "$SCENE" "${SETS[@]}" --out "$OUT/ref" --quiet
D=$OUT/single
expect_rc 1 "$OUT/single1.log" limited "$STUDY" run "$SCENE" "${SETS[@]}" --out "$D" --quiet
expect_in "$OUT/single1.log" "study run: error: run file '$D/run.h5.tmp': cannot write dataset"
expect_in "$OUT/single1.log" "File too large"
grep -q "Segmentation\|signal" "$OUT/single1.log" && fail "a crash instead of an error"
[ -e "$D/run.h5" ] && fail "a run.h5 after the failed write"
[ -e "$D/run.failed.h5" ] && fail "a run.failed.h5 after a write failure (nothing to keep)"
no_partial "$D"
# Space again: the run is computed, equal to the unlimited one.
expect_rc 0 "$OUT/single2.log" "$STUDY" run "$SCENE" "${SETS[@]}" --out "$D" --quiet
same_run "$OUT/ref/run.h5" "$D/run.h5"
# A complete run.h5 is not touched by a rerun that cannot write.
stamp=$(stat -c %Y.%y "$D/run.h5")
expect_rc 1 "$OUT/single3.log" limited "$STUDY" run "$SCENE" "${SETS[@]}" --out "$D" --quiet
expect_in "$OUT/single3.log" "File too large"
[ "$(stat -c %Y.%y "$D/run.h5")" = "$stamp" ] || fail "the complete run.h5 was changed"
same_run "$OUT/ref/run.h5" "$D/run.h5"
no_partial "$D"

# 2. A checkpoint of a killed attempt survives a run that cannot write, and is resumed from.
K=$OUT/killed
has_checkpoint() { [ -e "$K/run.h5.ckpt" ]; }
"$STUDY" run "$SCENE" "${SETS[@]}" --out "$K" --quiet >"$OUT/k1.log" 2>&1 &
pid=$!
wait_until 120 "a checkpoint in $K" has_checkpoint
kill -KILL $pid
wait $pid
[ -e "$K/run.h5" ] && fail "killed too late: the run was already complete"
expect_rc 1 "$OUT/k2.log" limited "$STUDY" run "$SCENE" "${SETS[@]}" --out "$K" --quiet
expect_in "$OUT/k2.log" "File too large"
has_checkpoint || fail "the checkpoint was lost by the failed run"
no_partial "$K"
expect_rc 0 "$OUT/k3.log" "$STUDY" run "$SCENE" "${SETS[@]}" --out "$K" --quiet
expect_in "$OUT/k3.log" "resumed from the checkpoint $K/run.h5.ckpt after cycle"
same_run "$OUT/ref/run.h5" "$K/run.h5"

# 3. A sweep: shard 0 done first, then the whole sweep under the limit.
expect_rc 0 "$OUT/sref.log" "$STUDY" run "$SWEEPS/checkpoint.yaml" --out "$OUT/sref" --jobs 2
W=$OUT/sweep
expect_rc 0 "$OUT/w0.log" "$STUDY" run "$SWEEPS/checkpoint.yaml" --out "$W" --shard 0/2 --jobs 2
before=$(mtimes "$W")
expect_rc 1 "$OUT/w1.log" limited "$STUDY" run "$SWEEPS/checkpoint.yaml" --out "$W" --jobs 2
expect_in "$OUT/w1.log" "checkpoint: 2 of 4 runs done, 2 failed"
grep -q "killed by signal" "$OUT/w1.log" && fail "a run process crashed instead of failing"
[ "$(grep -c ',failed,.*run.h5.tmp.*File too large' "$W/index.csv")" = 2 ] ||
    { cat "$W/index.csv"; fail "index.csv does not give both failures with the run file and cause"; }
[ "$(mtimes "$W")" = "$before" ] || fail "the runs done before were changed"
no_partial "$W"
expect_rc 0 "$OUT/status.log" "$STUDY" status "$W"
expect_in "$OUT/status.log" "done 2, failed 2, running 0, pending 0"
# Space again: the failed runs are kept until --retry-failed, which computes them.
expect_rc 1 "$OUT/w2.log" "$STUDY" run "$SWEEPS/checkpoint.yaml" --out "$W" --jobs 2
expect_in "$OUT/w2.log" "failed in an earlier invocation; --retry-failed reruns them"
expect_rc 0 "$OUT/w3.log" "$STUDY" run "$SWEEPS/checkpoint.yaml" --out "$W" --jobs 2 --retry-failed
expect_in "$OUT/w3.log" "checkpoint: 4 of 4 runs done, 0 failed (2 computed now, 2 already done)"
while read -r f; do
    same_run "$OUT/sref/$f" "$W/$f"
done < <(cd "$OUT/sref" && find . -name run.h5 | sort)
[ "$(find "$W" -name run.h5 | wc -l)" = 4 ] || fail "not 4 run files"
echo "ok"
