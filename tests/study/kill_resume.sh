# Kill and resume: SIGKILL the runner mid-study (its forked runs die with it), plant a partial
# run.h5 without the completion marker, rerun: the partial file is not taken as done, finished
# runs are neither recomputed nor touched, stale tmp files are removed and the set is complete.
source "$(dirname "$0")/lib.sh" "$@"
R=$OUT/r
"$STUDY" run "$SWEEPS/kill.yaml" --out "$R" --jobs 2 >"$OUT/1.log" 2>&1 &
pid=$!
wait_until 300 "two complete runs" at_least 2 complete_count "$R"
kill -KILL $pid
wait $pid
rc=$?
cat "$OUT/1.log"
[ "$rc" = 137 ] || fail "runner exit status $rc after SIGKILL"
no_runner_left "$R"
done_before=$(complete_count "$R")
echo "complete runs at the kill: $done_before of 12"
[ "$done_before" -ge 2 ] && [ "$done_before" -lt 12 ] || fail "not killed mid-study"
"$CHECK" files "$R" --allow-tmp || fail "a run.h5 without the completion marker after the kill"
mtimes "$R" >"$OUT/before"

# A partial file under the final name (e.g. copied by hand) must not count as a result.
victim=$(for d in "$R"/runs/*/; do
    [ -e "$d/run.h5" ] || [ -e "$d/failure.yaml" ] || { basename "$d"; break; }
done)
[ -n "$victim" ] || fail "no unfinished run folder"
echo "not an HDF5 file" >"$R/runs/$victim/run.h5"
expect_rc 0 "$OUT/dry.log" "$STUDY" run "$SWEEPS/kill.yaml" --out "$R" --dry-run
grep -q "$victim *pending" "$OUT/dry.log" || fail "the partial file was taken as done"

expect_rc 0 "$OUT/2.log" "$STUDY" run "$SWEEPS/kill.yaml" --out "$R" --jobs 2
expect_in "$OUT/2.log" "kill: 12 of 12 runs done, 0 failed ($((12 - done_before)) computed now, $done_before already done)"
while read -r path _; do
    id=$(basename "$(dirname "$path")")
    ! grep -q "done    $id" "$OUT/2.log" || fail "finished run $id was recomputed"
done <"$OUT/before"
mtimes "$R" | grep -F -f <(cut -d' ' -f1 "$OUT/before") >"$OUT/after"
cmp "$OUT/before" "$OUT/after" || fail "finished runs were touched"
grep -q "done    $victim" "$OUT/2.log" || fail "the run with the partial file was not run"
"$CHECK" files "$R" || fail "run files after the resume"
"$CHECK" provenance "$R" || fail "provenance"
[ "$(grep -c ',done,' "$R/index.csv")" = 12 ] || fail "index.csv: 12 done rows"
echo "ok"
