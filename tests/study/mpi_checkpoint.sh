# Checkpoints under MPI: the whole `mpirun --enable-recovery` job (mpirun, its ranks and their
# runs) SIGKILLed once a run has written a checkpoint, as a batch system's time limit would; the
# rerun under mpirun resumes that run from its checkpoint, and every run file equals the local
# executor's in everything but /provenance (h5diff). The runs are checkpoint_slow.yaml's (about
# 1.5 s each): with checkpoint.yaml's 0.2 s runs a run seen with a checkpoint could finish and
# remove it before the kill lands, on a loaded machine.
source "$(dirname "$0")/lib.sh" "$@"
command -v h5diff >/dev/null || fail "h5diff not found (Debian package hdf5-tools, .ci/install-deps)"
MPIRUN="mpirun --allow-run-as-root --oversubscribe -n 3 --enable-recovery"
R=$OUT/r
expect_rc 0 "$OUT/local.log" "$STUDY" run "$SWEEPS/checkpoint_slow.yaml" --out "$OUT/local" --jobs 2

has_checkpoint() {
    [ -n "$(find "$R" -name 'run.h5.ckpt' 2>/dev/null | head -n 1)" ]
}
$MPIRUN "$STUDY" run "$SWEEPS/checkpoint_slow.yaml" --out "$R" >"$OUT/1.log" 2>&1 &
job=$!
wait_until 120 "a checkpoint under $R" has_checkpoint
kill -KILL $job $(pgrep -f -- "--out $R") 2>/dev/null
wait $job
no_runner_left "$R"
has_checkpoint || fail "no checkpoint left by the killed job"

expect_rc 0 "$OUT/2.log" $MPIRUN "$STUDY" run "$SWEEPS/checkpoint_slow.yaml" --out "$R"
expect_in "$OUT/2.log" "checkpoint-slow: 4 of 4 runs done, 0 failed"
grep -q "resumed from its checkpoint after cycle" "$R"/runs/*/run.log ||
    fail "no run resumed from its checkpoint under MPI"
has_checkpoint && fail "checkpoints left after the study completed"
n=0
while read -r f; do
    h5diff --exclude-path /provenance "$OUT/local/$f" "$R/$f" >"$OUT/h5diff.log" 2>&1 ||
        { cat "$OUT/h5diff.log"; fail "$f differs from the local run"; }
    n=$((n + 1))
done < <(cd "$OUT/local" && find . -name run.h5 | sort)
[ "$n" = 4 ] || fail "expected 4 run files, compared $n"
echo "ok"
