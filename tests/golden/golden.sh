# Golden runs (docs/validation.md "Golden runs"): the short runs of tests/data/golden/sweep.yaml
# (each contact law of the registry with each integrator: 60 runs) are computed and the digest of every dataset
# and attribute of their run files (all but /provenance; tests/golden/run_digest.cpp) is compared
# with tests/data/golden/digests.txt, which pins the bits across commits.
# Usage: golden.sh STUDY RUN_DIGEST SRC OUT [--regenerate]
#   --regenerate: write the digests of this build to tests/data/golden/digests.txt instead (after
#   a deliberate model change that also bumps GS_MODEL_VERSION; see docs/validation.md).
set -u
STUDY=$1
DIGEST=$2
SRC=$3
OUT=$4
MODE=${5:-check}
GOLDEN=$SRC/tests/data/golden/digests.txt
rm -rf "$OUT"
mkdir -p "$OUT"
fail() {
    echo "FAIL: $*" >&2
    exit 1
}
# The sweep's number of runs (one row per run after the header of `study design`).
N=$("$STUDY" design "$SRC/tests/data/golden/sweep.yaml" | tail -n +2 | wc -l)
[ "$N" -gt 0 ] || fail "study design listed no golden runs"
"$STUDY" run "$SRC/tests/data/golden/sweep.yaml" --out "$OUT/r" --jobs 2 --quiet >"$OUT/run.log" 2>&1 ||
    { cat "$OUT/run.log"; fail "the golden sweep did not complete"; }
grep -qF "golden: $N of $N runs done, 0 failed" "$OUT/run.log" || { cat "$OUT/run.log"; fail "not $N runs"; }
"$DIGEST" "$OUT/r" >"$OUT/digests.body" || fail "run_digest failed"
# Every law and integrator gives its own trajectory: N different /particles digests.
[ "$(grep -c ' group /particles$' "$OUT/digests.body")" = "$N" ] || fail "not $N runs digested"
[ "$(grep ' group /particles$' "$OUT/digests.body" | cut -d' ' -f2 | sort -u | wc -l)" = "$N" ] ||
    fail "two of the $N runs have the same final particles: a law or integrator choice has no effect"
model=$("$DIGEST" --model-version) || fail "run_digest --model-version failed"
{
    echo "# Golden digests (tests/golden/golden.sh; docs/validation.md \"Golden runs\"): per run of"
    echo "# tests/data/golden/sweep.yaml and top-level group, the hash of its datasets and attributes."
    echo "model_version $model"
    cat "$OUT/digests.body"
} >"$OUT/digests.txt"
if [ "$MODE" = --regenerate ]; then
    cp "$OUT/digests.txt" "$GOLDEN"
    echo "wrote $GOLDEN ($(wc -l <"$OUT/digests.body") digests, model version $model)"
    exit 0
fi
[ -f "$GOLDEN" ] || fail "no $GOLDEN: run golden.sh with --regenerate"
want=$(sed -n 's/^model_version //p' "$GOLDEN")
if [ "$want" != "$model" ]; then
    fail "the golden digests are of model version $want, this build is version $model: regenerate them in the commit that bumped it (golden.sh ... --regenerate)"
fi
if ! diff <(grep -v '^#' "$GOLDEN") <(grep -v '^#' "$OUT/digests.txt") >"$OUT/diff.txt"; then
    head -40 "$OUT/diff.txt"
    echo "$(grep -c '^>' "$OUT/diff.txt") of $(wc -l <"$OUT/digests.body") digests differ"
    fail "the runs' bits differ from the golden digests at the same model version $model: a change altered the numbers a scene produces. If deliberate, bump GS_MODEL_VERSION (CMakeLists.txt) and regenerate the digests in the same commit (docs/validation.md)"
fi
echo "$(wc -l <"$OUT/digests.body") group digests of $N runs match the golden ones (model version $model)"
echo PASS
