# Checkpoint and resume after a real SIGKILL (schedule.checkpoint_every, docs/studies.md
# "Checkpoints"): a single scene, a local sweep and a --shard of it are each SIGKILLed once a
# checkpoint is on disk, run again, and must say they resumed, leave no checkpoint behind and
# write run files equal to those of an uninterrupted run in everything but /provenance (h5diff).
source "$(dirname "$0")/lib.sh" "$@"
command -v h5diff >/dev/null || fail "h5diff not found (Debian package hdf5-tools, .ci/install-deps)"
SCENE=$SWEEPS/tiny_scene.yaml
SETS=(--set schedule.transient_cycles=2 --set schedule.averaged_cycles=40
      --set schedule.checkpoint_every=1)

# same_runs A B: every run.h5 below A has its twin below B, equal but for /provenance.
same_runs() {
    local n=0 f
    while read -r f; do
        h5diff --exclude-path /provenance "$1/$f" "$2/$f" >"$OUT/h5diff.log" 2>&1 ||
            { cat "$OUT/h5diff.log"; fail "$2/$f differs from the uninterrupted $1/$f"; }
        n=$((n + 1))
    done < <(cd "$1" && find . -name run.h5 | sort)
    [ "$n" -gt 0 ] || fail "no run files under $1"
    echo "$n run files identical to the uninterrupted ones"
}

has_checkpoint() {
    [ -n "$(find "$1" -name 'run.h5.ckpt' 2>/dev/null | head -n 1)" ]
}

# kill_at_checkpoint LOG CMD...: starts CMD, SIGKILLs it once a checkpoint exists below $KDIR.
kill_at_checkpoint() {
    local log=$1
    shift
    "$@" >"$log" 2>&1 &
    local pid=$!
    wait_until 120 "a checkpoint under $KDIR" has_checkpoint "$KDIR"
    kill -KILL $pid
    wait $pid
    local rc=$?
    [ "$rc" = 137 ] || { cat "$log"; fail "exit status $rc after SIGKILL"; }
    no_runner_left "$KDIR"
    has_checkpoint "$KDIR" || fail "no checkpoint left by the killed run"
}

# 1. A single scene.
expect_rc 0 "$OUT/ref.log" "$STUDY" run "$SCENE" "${SETS[@]}" --out "$OUT/ref" --quiet
[ -e "$OUT/ref/run.h5.ckpt" ] && fail "the uninterrupted run left its checkpoint"
KDIR=$OUT/scene
kill_at_checkpoint "$OUT/scene1.log" "$STUDY" run "$SCENE" "${SETS[@]}" --out "$KDIR" --quiet
[ -e "$KDIR/run.h5" ] && fail "killed too late: the run was already complete"
expect_rc 0 "$OUT/scene2.log" "$STUDY" run "$SCENE" "${SETS[@]}" --out "$KDIR" --quiet
expect_in "$OUT/scene2.log" "resumed from the checkpoint $KDIR/run.h5.ckpt after cycle"
[ -e "$KDIR/run.h5.ckpt" ] && fail "the checkpoint is left after the run completed"
same_runs "$OUT/ref" "$KDIR"

# 2. A sweep, run locally (two at a time), killed and rerun.
expect_rc 0 "$OUT/sref.log" "$STUDY" run "$SWEEPS/checkpoint_slow.yaml" --out "$OUT/sref" --jobs 2
KDIR=$OUT/sweep
kill_at_checkpoint "$OUT/sweep1.log" "$STUDY" run "$SWEEPS/checkpoint_slow.yaml" --out "$KDIR" --jobs 2
expect_rc 0 "$OUT/sweep2.log" "$STUDY" run "$SWEEPS/checkpoint_slow.yaml" --out "$KDIR" --jobs 2
expect_in "$OUT/sweep2.log" "checkpoint-slow: 4 of 4 runs done, 0 failed"
grep -q "resumed from its checkpoint after cycle" "$KDIR"/runs/*/run.log ||
    fail "no run of the sweep resumed from its checkpoint"
has_checkpoint "$KDIR" && fail "checkpoints left after the sweep completed"
same_runs "$OUT/sref" "$KDIR"

# 3. The same sweep in two shards, each killed once and rerun.
KDIR=$OUT/shard
for k in 0 1; do
    kill_at_checkpoint "$OUT/shard$k-1.log" "$STUDY" run "$SWEEPS/checkpoint_slow.yaml" --out "$KDIR" \
        --shard "$k/2" --jobs 1
    expect_rc 0 "$OUT/shard$k-2.log" "$STUDY" run "$SWEEPS/checkpoint_slow.yaml" --out "$KDIR" \
        --shard "$k/2" --jobs 1
done
grep -q "resumed from its checkpoint after cycle" "$KDIR"/runs/*/run.log ||
    fail "no run of the shards resumed from its checkpoint"
has_checkpoint "$KDIR" && fail "checkpoints left after the shards completed"
same_runs "$OUT/sref" "$KDIR"
echo "ok"
