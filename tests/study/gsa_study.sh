# The study analysis kind sensitivity-global end to end (docs/analysis.md, "Global sensitivity
# of a study"): a Morris screening on the tiny scene at two gamma_n, `study analyze` from the
# sweep's analysis block, every file it writes, `study gsa` on the exported CSVs reproducing
# gsa.csv byte for byte, the flags, and a run missing from the folder.
source "$(dirname "$0")/lib.sh" "$@"
R=$OUT/morris
expect_rc 0 "$OUT/run.log" "$STUDY" run "$SWEEPS/gsa_morris.yaml" --out "$R" --jobs 2 --quiet
[ -f "$R/design.csv" ] || fail "no design.csv"
expect_rc 0 "$OUT/analyze.log" "$STUDY" analyze "$R"
A=$R/analysis
for f in responses.csv gsa.csv classes.csv report.md scatter.dat; do
    [ -s "$A/$f" ] || fail "no $A/$f"
done
ids=$(tail -n +2 "$R/design.csv" | cut -d, -f1 | sort -u | wc -l)
[ "$(tail -n +2 "$A/responses.csv" | wc -l)" = "$ids" ] || fail "responses.csv: not one row per design id ($ids)"
[ "$(head -1 "$A/responses.csv")" = 'id,S,D,uy_wall,surface,regime,diss_normal,/provenance@wall_seconds,/observables/energy/residual[-1]' ] ||
    fail "responses.csv header: $(head -1 "$A/responses.csv")"
# Every response of every run has a value (the tiny scene has the ledger on).
if tail -n +2 "$A/responses.csv" | grep -q ',,\|,$'; then fail "an empty response cell"; fi
[ "$(head -1 "$A/gsa.csv")" = "response,factor,index,estimate,lo,hi,grid" ] || fail "gsa.csv header"
for resp in S D uy_wall surface diss_normal /provenance@wall_seconds '/observables/energy/residual\[-1\]'; do
    for f in material.mu material.gamma_s material.tangential; do
        # The tangential law is nominal: mu* and eta2, no signed or rank-coded index.
        idx="mu mu_star sigma spearman prcc"
        [ "$f" = material.tangential ] && idx="mu_star eta2"
        for i in $idx; do
            for g in 1000 100; do
                grep -q "^$resp,$f,$i,.*,material.gamma_n=$g\$" "$A/gsa.csv" ||
                    fail "gsa.csv lacks $resp $f $i at gamma_n = $g"
            done
        done
    done
done
grep -q '^[^,]*,material.tangential,\(mu\|sigma\|spearman\|prcc\),' "$A/gsa.csv" &&
    fail "the nominal tangential law has a signed or rank-coded index in gsa.csv"
grep -q '^regime,' "$A/gsa.csv" && fail "the categorical regime has indices in gsa.csv"
grep -q '^regime,material.tangential,cundall_strack,,,[0-9]*,[a-z ]*,[0-9]*,[0-9.]*,material.gamma_n=1000$' "$A/classes.csv" ||
    fail "classes.csv lacks the class fractions of the regime per tangential law"
n=$(grep -c '^regime,material.mu,' "$A/classes.csv")
[ "$n" -ge 2 ] || fail "classes.csv: $n regime rows for material.mu"
expect_in "$A/report.md" "## Categorical responses: class fractions"
expect_in "$A/report.md" "### regime at material.gamma_n=1000"
expect_in "$A/report.md" "Factors ranked by mu_star of uy_wall"
expect_in "$A/report.md" "### uy_wall at material.gamma_n=100"
expect_in "$A/report.md" "bootstrap.count=200 (${R}/sweep.yaml:"
expect_in "$A/report.md" "responses=S,D,uy_wall,surface,regime,diss_normal,/provenance@wall_seconds,/observables/energy/residual[-1] ("
expect_in "$A/report.md" "26 distinct runs: 26 complete, 0 failed, 0 missing"
if command -v gnuplot >/dev/null && [ -z "${GS_NO_GNUPLOT:-}" ]; then
    for r in S D uy_wall surface diss_normal provenance_wall_seconds observables_energy_residual_1; do
        [ -s "$A/fig_scatter_$r.png" ] || fail "no fig_scatter_$r.png"
        [ -s "$A/fig_scatter_$r.gp" ] || fail "no fig_scatter_$r.gp"
    done
    [ -s "$A/fig_classes_regime.png" ] || fail "no fig_classes_regime.png"
fi
[ -s "$A/fig_classes_regime.dat" ] || fail "no fig_classes_regime.dat"

# `study gsa` on the exported CSVs: the command the report records, byte for byte.
cmd=$(grep '^study gsa ' "$A/report.md") || fail "no study gsa command in report.md"
G=$OUT/gsa
args=${cmd#study gsa }
args=${args% -o DIR}
# shellcheck disable=SC2086
expect_rc 0 "$OUT/gsa.log" "$STUDY" gsa $args -o "$G"
cmp "$G/gsa.csv" "$A/gsa.csv" || fail "study gsa does not reproduce gsa.csv"

# Flags over the block, --no-figures, and a run missing from the folder.
victim=$(sed -n 2p "$R/design.csv" | cut -d, -f1)
mv "$R/runs/$victim" "$OUT/moved"
B=$OUT/flags
expect_rc 0 "$OUT/analyze2.log" "$STUDY" analyze "$R" --kind sensitivity-global \
    --responses uy_wall,regime --bootstrap 100 --no-figures --out "$B" --quiet
grep -q "^$victim,,\$" "$B/responses.csv" || fail "the missing run $victim has cells in responses.csv"
[ "$(head -1 "$B/responses.csv")" = "id,uy_wall,regime" ] || fail "--responses not applied"
expect_in "$B/report.md" "26 distinct runs: 25 complete, 0 failed, 1 missing"
expect_in "$B/report.md" "Morris trajectories left out"
expect_in "$B/report.md" "- run $victim: missing (no run file in $R/runs/$victim)"
ls "$B"/*.png >/dev/null 2>&1 && fail "--no-figures wrote PNGs"
args2=$(grep '^study gsa ' "$B/report.md")
args2=${args2#study gsa }
args2=${args2% -o DIR}
# shellcheck disable=SC2086
expect_rc 0 "$OUT/gsa2.log" "$STUDY" gsa $args2 -o "$OUT/gsa2"
cmp "$OUT/gsa2/gsa.csv" "$B/gsa.csv" || fail "study gsa does not reproduce the second gsa.csv"
mv "$OUT/moved" "$R/runs/$victim"

# Bad input: an unknown response, a folder without design.csv.
expect_rc 2 "$OUT/bad.log" "$STUDY" analyze "$R" --kind sensitivity-global --responses S,speed
expect_in "$OUT/bad.log" "response 'speed': expected one of S, R, D"
# A target sequence (docs/analysis.md, "Target sequence") from the sweep's analysis block: one
# row per sample point (the Morris points that differ only in gamma_n), each point's classes
# those of its runs in responses.csv, and its distance recomputed here from the classes.
cp "$R/sweep.yaml" "$OUT/sweep.yaml.orig"
cat >>"$R/sweep.yaml" <<'SEQ'
  sequence:
    values: [1000, 100]
    classes: [bulk rolls only, surface rolls only]
SEQ
Q=$OUT/sequence
expect_rc 0 "$OUT/analyze-seq.log" "$STUDY" analyze "$R" --no-figures --out "$Q" --quiet
[ -s "$Q/sequence.csv" ] || fail "no sequence.csv"
[ "$(head -1 "$Q/sequence.csv")" = "rank,point,material.mu,material.gamma_s,material.tangential,class@1000,class@100,matches,distance,missing,ids" ] ||
    fail "sequence.csv header: $(head -1 "$Q/sequence.csv")"
points=$(tail -n +2 "$R/design.csv" | awk -F, '{print $6","$7","$8}' | sort -u | wc -l)
[ "$(tail -n +2 "$Q/sequence.csv" | wc -l)" = "$points" ] || fail "sequence.csv: not one row per sample point ($points)"
awk -F, 'NR == FNR { if (FNR > 1) regime[$1] = $6; next }
    FNR > 1 {
        split($11, ids, ";")
        if (regime[ids[1]] != $6 || regime[ids[2]] != $7) { print "classes of point " $2 " differ from responses.csv"; exit 1 }
        rank["bulk rolls only"] = 0; rank["coexisting"] = 1; rank["surface rolls only"] = 2
        d = 0; m = 0; n = split("bulk rolls only,surface rolls only", t, ",")
        for (k = 1; k <= n; ++k) {
            c = $(5 + k)
            if (c == t[k]) { ++m; continue }
            if (c == "") d += 2; else if ((c in rank) && (t[k] in rank)) d += (rank[c] > rank[t[k]] ? rank[c] - rank[t[k]] : rank[t[k]] - rank[c]); else d += 1
        }
        if (d != $9 || m != $8) { print "point " $2 ": distance " $9 " matches " $8 ", recomputed " d " " m; exit 1 }
        if (FNR > 2 && (d < last || (d == last && m > lastm))) { print "sequence.csv is not ranked at row " FNR; exit 1 }
        last = d; lastm = m
    }' "$A/responses.csv" "$Q/sequence.csv" || fail "sequence.csv inconsistent with responses.csv"
expect_in "$Q/report.md" "## Target sequence"
expect_in "$Q/report.md" "sequence.values=[1000, 100] ("
# Bad sequences: lengths that differ, a response not analysed.
cp "$OUT/sweep.yaml.orig" "$R/sweep.yaml"
printf '  sequence: {values: [1000, 100], classes: [coexisting]}\n' >>"$R/sweep.yaml"
expect_rc 2 "$OUT/seq-bad1.log" "$STUDY" analyze "$R" --no-figures --out "$OUT/seq-bad1" --quiet
expect_in "$OUT/seq-bad1.log" "sequence.values and sequence.classes: expected lists of the same length, got 2 values and 1 classes"
cp "$OUT/sweep.yaml.orig" "$R/sweep.yaml"
printf '  sequence: {response: regime_topology, values: [1000], classes: [none]}\n' >>"$R/sweep.yaml"
expect_rc 2 "$OUT/seq-bad2.log" "$STUDY" analyze "$R" --no-figures --out "$OUT/seq-bad2" --quiet
expect_in "$OUT/seq-bad2.log" "sequence.response: 'regime_topology' is not one of the analysed responses"
cp "$OUT/sweep.yaml.orig" "$R/sweep.yaml"

# A rank design (lhs) crossed with gamma_n: the sweep's factors are the factors, gamma_n the grid
# (before, every column after `block` was taken for a factor), and the recorded `study gsa`
# command, which names them with --factors, reproduces gsa.csv.
L=$OUT/lhs
expect_rc 0 "$OUT/lhs-run.log" "$STUDY" run "$SWEEPS/gsa_lhs.yaml" --out "$L" --jobs 2 --quiet
expect_rc 0 "$OUT/lhs-analyze.log" "$STUDY" analyze "$L" --quiet
grep -q '^uy_wall,material.mu,prcc,.*,material.gamma_n=1000$' "$L/analysis/gsa.csv" ||
    fail "lhs: no prcc of material.mu at the grid point gamma_n = 1000"
grep -q '^uy_wall,material.gamma_n,' "$L/analysis/gsa.csv" && fail "lhs: gamma_n taken for a factor"
cmd=$(grep '^study gsa ' "$L/analysis/report.md") || fail "lhs: no study gsa command"
case "$cmd" in *"--factors material.mu,material.gamma_s"*) ;; *) fail "lhs: the command does not name the factors: $cmd" ;; esac
args=${cmd#study gsa }
args=${args% -o DIR}
# shellcheck disable=SC2086
expect_rc 0 "$OUT/lhs-gsa.log" "$STUDY" gsa $args -o "$OUT/lhs-gsa"
cmp "$OUT/lhs-gsa/gsa.csv" "$L/analysis/gsa.csv" || fail "lhs: study gsa does not reproduce gsa.csv"

rm "$R/design.csv"
expect_rc 2 "$OUT/nodesign.log" "$STUDY" analyze "$R" --out "$OUT/never"
expect_in "$OUT/nodesign.log" "no design.csv"
echo "gsa_study: ok"

