# Refinement under MPI (docs/studies.md, "Refining a boundary", Executors): a refined sweep on
# the tiny scene (5-point logspace grid, 2 replicas, response R, one bisection round to width 0.6
# and a top-up of the undecided bracket ends to 3 replicas) run by `mpirun -n 3` (rank 0
# dispatches, ranks 1-2 run), rerun until the refinement has ended as a job script would, reaches
# the rounds of a local run: the same refine.csv (points, classes, top-ups), the same runs (ids,
# seeds) and the same datasets.
source "$(dirname "$0")/lib.sh" "$@"
MPIRUN="mpirun --allow-run-as-root --oversubscribe -n 3"
cat >"$OUT/t.yaml" <<EOT
name: tiny-refine-mpi
scene: $SWEEPS/tiny_scene.yaml
seed: 42
replicas: 2
vary:
  material.gamma_n: {logspace: [100, 10000, 5]}
refine:
  axis: material.gamma_n
  response: R
  width: 0.6
  max_runs: 20
  replicas: 3
EOT
ended() { grep -q '^# state: \(converged\|budget\|stuck\)' "$1/refine.csv" 2>/dev/null; }
expect_rc 0 "$OUT/local.log" "$STUDY" run "$OUT/t.yaml" --out "$OUT/local" --jobs 2 --quiet
ended "$OUT/local" || fail "the local refinement did not end"
rounds=$(awk -F, 'NR > 4 {m = $1 > m ? $1 : m; if ($9 != "" && $9 > m) m = $9} END {print m + 0}' \
    "$OUT/local/refine.csv")
[ "$rounds" -ge 1 ] || fail "no refinement round (the premise: R is + - + + + on this grid)"
passes=0
until ended "$OUT/mpi"; do
    passes=$((passes + 1))
    [ "$passes" -le $((rounds + 2)) ] || fail "the MPI refinement did not end in $passes passes"
    expect_rc 0 "$OUT/mpi$passes.log" $MPIRUN --enable-recovery "$STUDY" run "$OUT/t.yaml" \
        --out "$OUT/mpi"
done
echo "local: $((rounds + 1)) rounds; mpirun: $passes passes"
expect_in "$OUT/mpi1.log" "with 2 MPI workers"
cmp "$OUT/local/refine.csv" "$OUT/mpi/refine.csv" || fail "MPI reached other points or classes"
cmp <(tail -n +2 "$OUT/local/index.csv" | cut -d, -f1-5 | sort) \
    <(tail -n +2 "$OUT/mpi/index.csv" | cut -d, -f1-5 | sort) || fail "MPI ran other runs"
"$CHECK" compare "$OUT/local" "$OUT/mpi" || fail "local and MPI run files differ"
f=$(ls "$OUT"/mpi/runs/*/run.h5 | head -1)
[ "$("$CHECK" attr "$f" executor)" = mpi ] || fail "executor provenance"
echo "ok"
