# Two runners on one folder at once: they share the work (each run is claimed by a lock), every
# run is computed exactly once, both end with the complete set and the folder is consistent.
source "$(dirname "$0")/lib.sh" "$@"
R=$OUT/r
"$STUDY" run "$SWEEPS/kill.yaml" --out "$R" --jobs 1 >"$OUT/a.log" 2>&1 &
a=$!
"$STUDY" run "$SWEEPS/kill.yaml" --out "$R" --jobs 1 >"$OUT/b.log" 2>&1 &
b=$!
wait $a
ra=$?
wait $b
rb=$?
cat "$OUT/a.log" "$OUT/b.log"
[ "$ra" = 0 ] && [ "$rb" = 0 ] || fail "exit statuses $ra and $rb"
for l in a b; do expect_in "$OUT/$l.log" "kill: 12 of 12 runs done, 0 failed"; done
na=$(sed -n 's/.*(\([0-9]*\) computed now.*/\1/p' "$OUT/a.log")
nb=$(sed -n 's/.*(\([0-9]*\) computed now.*/\1/p' "$OUT/b.log")
echo "computed: $na + $nb"
[ $((na + nb)) = 12 ] || fail "runs computed $na + $nb times, expected 12 in all"
# Both took part (each run takes ~1 s, so neither can finish all 12 before the other starts).
[ "$na" -ge 1 ] && [ "$nb" -ge 1 ] || fail "one runner computed nothing: $na + $nb"
"$CHECK" files "$R" || fail "run files"
"$CHECK" provenance "$R" || fail "provenance"
[ "$(grep -c ',done,' "$R/index.csv")" = 12 ] || fail "index.csv: 12 done rows"
echo "ok"
