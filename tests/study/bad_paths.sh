# Paths that are not what they should be (docs/studies.md "Checkpoints", "Results folder"):
# - a run's checkpoint path that is a directory, a FIFO or a link to /dev/zero: exit 2 with the
#   path and what it is, at once (nothing blocks, nothing reads without end), nothing written;
#   in a sweep that run is failed with that message, the others done, and after the path is
#   cleared --retry-failed computes it;
# - an output folder that cannot be created or written: exit 2 naming the folder and the
#   reason, for a single scene and for a sweep (as root, which may write anywhere, through a
#   path below a regular file and below /sys; as another user also a folder without write
#   permission).
source "$(dirname "$0")/lib.sh" "$@"
SCENE=$SWEEPS/tiny_scene.yaml
SETS=(--set schedule.transient_cycles=1 --set schedule.averaged_cycles=2
      --set schedule.checkpoint_every=1)

# refused WHAT MAKE: a single run whose checkpoint path MAKE made is refused, naming it as WHAT.
refused() {
    local what=$1 make=$2 d=$OUT/ckpt-$3
    mkdir -p "$d"
    $make "$d/run.h5.ckpt"
    expect_rc 2 "$OUT/$3.log" timeout 60 "$STUDY" run "$SCENE" "${SETS[@]}" --out "$d" --quiet
    expect_in "$OUT/$3.log" "$d/run.h5.ckpt: the checkpoint path is $what, not a regular file"
    [ -e "$d/run.h5" ] || [ -e "$d/run.h5.tmp" ] && fail "a run file was written"
    return 0
}
link_zero() { ln -s /dev/zero "$1"; }
refused "a directory" mkdir dir
refused "a FIFO (named pipe)" mkfifo fifo
refused "a character device" link_zero zero

# A sweep with one run's checkpoint path a directory.
S=$OUT/sweep
expect_rc 0 "$OUT/dry.log" "$STUDY" run "$SWEEPS/checkpoint.yaml" --out "$S" --dry-run
id=$(awk '$1 == "0" {print $2}' "$OUT/dry.log")
[ -n "$id" ] || fail "no id for run 0"
# The folder adopted by one run of another shard first (a foreign folder would be refused).
expect_rc 0 "$OUT/s0.log" "$STUDY" run "$SWEEPS/checkpoint.yaml" --out "$S" --shard 3/4
mkdir -p "$S/runs/$id/run.h5.ckpt"
expect_rc 1 "$OUT/s1.log" "$STUDY" run "$SWEEPS/checkpoint.yaml" --out "$S" --jobs 2
expect_in "$OUT/s1.log" "checkpoint: 3 of 4 runs done, 1 failed"
grep -q "^$id,.*,failed,.*bad input: .*runs/$id/run.h5.ckpt: the checkpoint path is a directory" \
    "$S/index.csv" || { cat "$S/index.csv"; fail "index.csv lacks the refusal of run $id"; }
rmdir "$S/runs/$id/run.h5.ckpt"
expect_rc 0 "$OUT/s2.log" "$STUDY" run "$SWEEPS/checkpoint.yaml" --out "$S" --retry-failed
expect_in "$OUT/s2.log" "checkpoint: 4 of 4 runs done, 0 failed (1 computed now, 3 already done)"
"$CHECK" files "$S" || fail "run files"

# Output folders that cannot be made or written.
touch "$OUT/plain"
expect_rc 2 "$OUT/o1.log" "$STUDY" run "$SCENE" --out "$OUT/plain/sub" --quiet
expect_in "$OUT/o1.log" "--out $OUT/plain/sub: cannot create the output folder '$OUT/plain/sub': Not a directory"
expect_rc 2 "$OUT/o2.log" "$STUDY" run "$SCENE" --out "$OUT/plain" --quiet
expect_in "$OUT/o2.log" "--out $OUT/plain: output folder '$OUT/plain' exists and is not a folder"
expect_rc 2 "$OUT/o3.log" "$STUDY" run "$SCENE" --out /sys/gs-not-writable --quiet
expect_in "$OUT/o3.log" "--out /sys/gs-not-writable: cannot create the output folder '/sys/gs-not-writable': "
expect_rc 2 "$OUT/o4.log" "$STUDY" run "$SWEEPS/checkpoint.yaml" --out "$OUT/plain/sub"
expect_in "$OUT/o4.log" "--out $OUT/plain/sub: cannot create the output folder '$OUT/plain/sub': Not a directory"
expect_rc 2 "$OUT/o5.log" "$STUDY" run "$SWEEPS/checkpoint.yaml" --out /sys/gs-not-writable
expect_in "$OUT/o5.log" "cannot create the output folder '/sys/gs-not-writable'"
grep -q "filesystem error" "$OUT"/o*.log && fail "a raw filesystem error"
if [ "$(id -u)" != 0 ]; then
    mkdir -p "$OUT/readonly"
    chmod 555 "$OUT/readonly"
    expect_rc 2 "$OUT/o6.log" "$STUDY" run "$SCENE" --out "$OUT/readonly" --quiet
    expect_in "$OUT/o6.log" "output folder '$OUT/readonly' is not writable: Permission denied"
    expect_rc 2 "$OUT/o7.log" "$STUDY" run "$SCENE" --out "$OUT/readonly/sub" --quiet
    expect_in "$OUT/o7.log" "cannot create the output folder '$OUT/readonly/sub': Permission denied"
    chmod 755 "$OUT/readonly"
fi
echo "ok"
