#!/usr/bin/env bash
# `study design --csv` on a write that fails (tests/cli/sweep_inputs.cmake): exit 1 naming the
# path and the system's reason, and nothing left behind, neither the file nor its temporary.
# Usage: design_write.sh STUDY SWEEP SCRATCH, SWEEP with a design of more than 1 kB. The disk is
# filled by a file-size limit (ulimit -f, EFBIG; SIGXFSZ ignored so the write fails instead of
# killing the process), and by /dev/full (ENOSPC) where it exists.
study=$1 sweep=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch" || exit 2
fail() { echo "FAIL: $*"; exit 1; }
out="$scratch/design.csv"
(trap '' XFSZ; ulimit -f 1; "$study" design "$sweep" --csv "$out") >"$scratch/log" 2>&1
rc=$?
cat "$scratch/log"
[ "$rc" -eq 1 ] || fail "exit $rc under a 1 kB file-size limit, expected 1"
grep -q "$out: cannot write the design: File too large" "$scratch/log" || fail "no path and reason"
grep -q "wrote\|distinct runs" "$scratch/log" && fail "reported success"
[ -z "$(ls -A "$scratch" | grep -v '^log$')" ] || fail "left behind: $(ls -A "$scratch")"
# An earlier design stays as it was when the new one cannot be written.
echo "earlier" >"$out"
(trap '' XFSZ; ulimit -f 1; "$study" design "$sweep" --csv "$out") >/dev/null 2>&1
[ "$(cat "$out")" = "earlier" ] || fail "the earlier file was changed"
rm -f "$out"
if [ -w /dev/full ]; then
    "$study" design "$sweep" --csv /dev/full >"$scratch/log" 2>&1
    rc=$?
    cat "$scratch/log"
    [ "$rc" -eq 1 ] || fail "exit $rc writing to /dev/full, expected 1"
    grep -q "/dev/full: cannot write the design: No space left on device" "$scratch/log" ||
        fail "no path and reason for /dev/full"
    "$study" design "$sweep" >/dev/full 2>"$scratch/log"
    rc=$?
    cat "$scratch/log"
    [ "$rc" -eq 1 ] || fail "exit $rc writing standard output to /dev/full, expected 1"
    grep -q "cannot write the design to standard output: No space left on device" "$scratch/log" ||
        fail "no reason for standard output"
fi
# A folder that is not there: an input error (exit 2) naming the path.
"$study" design "$sweep" --csv "$scratch/no/such/dir/d.csv" >"$scratch/log" 2>&1
rc=$?
cat "$scratch/log"
[ "$rc" -eq 2 ] || fail "exit $rc for a missing folder, expected 2"
grep -q "$scratch/no/such/dir/d.csv: cannot write the design: No such file or directory" \
    "$scratch/log" || fail "no path for a missing folder"
# And a good write still writes the whole design.
"$study" design "$sweep" --csv "$out" >"$scratch/log" 2>&1 || fail "a good write failed"
[ -s "$out" ] && [ -z "$(ls -A "$scratch" | grep '\.tmp\.')" ] || fail "good write incomplete"
echo "design writes: all or nothing"
