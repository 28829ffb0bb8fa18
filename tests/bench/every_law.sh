#!/usr/bin/env bash
# Refactor check over the whole registry: one short run of every contact law the registry builds
# (engine/contact/registry.hpp: damping none / viscoelastic x clamp zero / none (one law without
# damping) x the five tangential choices x rolling none / constant_torque = 30 laws), with two
# `study` binaries, every run file compared with h5diff outside /provenance (exact). The scene is
# studies/scenes/small.yaml cut to 60 grains and 1 + 2 cycles. Each run's law name is checked to
# be the one asked for, so that every law is covered. Exit 1 on any difference. Not part of ctest.
#
# usage: tests/bench/every_law.sh BASE_STUDY NEW_STUDY [WORKDIR]   (from the repository root)
set -euo pipefail
base="${1:?usage: every_law.sh BASE_STUDY NEW_STUDY [WORKDIR]}"
new="${2:?usage: every_law.sh BASE_STUDY NEW_STUDY [WORKDIR]}"
work="${3:-$(mktemp -d /tmp/gs_everylaw.XXXXXX)}"
command -v h5diff >/dev/null || { echo "every_law.sh: h5diff not found (hdf5-tools)" >&2; exit 2; }
command -v h5dump >/dev/null || { echo "every_law.sh: h5dump not found (hdf5-tools)" >&2; exit 2; }
small=studies/scenes/small.yaml
[[ -f $small ]] || { echo "every_law.sh: run from the repository root" >&2; exit 2; }
mkdir -p "$work"
short='s/^  count: 150/  count: 60/; s/^  transient_cycles: .*/  transient_cycles: 1/; s/^  averaged_cycles: .*/  averaged_cycles: 2/; s/^  block_cycles: .*/  block_cycles: 1/'
fail=0
laws=0
for damping in elastic visco_clamp0 visco_noclamp; do
    case $damping in
    elastic) d='s/^  gamma_n: 1.0e3/  gamma_n: 0/'; dn="hertz" ;;
    visco_clamp0) d=''; dn="hertz+viscoelastic+clamp0" ;;
    visco_noclamp) d='s/^  clamp: zero/  clamp: none/'; dn="hertz+viscoelastic" ;;
    esac
    for tangential in none haff_werner haff_werner_paper cundall_strack haff_werner_paper_slip; do
        t="s/^  tangential: haff_werner\$/  tangential: $tangential/"
        tn=$tangential; [[ $tangential == none ]] && tn=""
        for rolling in none constant_torque; do
            r=''; rn=''
            if [[ $rolling == constant_torque ]]; then
                r='s/^  tangential: \(.*\)$/  tangential: \1\n  rolling: constant_torque\n  mu_roll: 0.1/'
                rn=constant_torque
            fi
            name="law_${damping}_${tangential}_${rolling}"
            want=$dn
            [[ -n $tn ]] && want="$want+$tn"
            [[ -n $rn ]] && want="$want+$rn"
            # The paper's torque signs gain energy: at mu = 0.5 the bed never settles (of any
            # damping); at mu = 0.1 it settles and the guard stops it while shaking.
            m=''
            [[ $tangential == haff_werner_paper ]] && m='s/^  mu: 0.5/  mu: 0.1/'
            sed -e "$short" -e "$d" -e "$t" -e "$m" "$small" | sed -e "$r" |
                sed -e "s/^name: .*/name: $name/" >"$work/$name.yaml"
            for side in base new; do
                bin=$base; [[ $side == new ]] && bin=$new
                rm -rf "$work/$side/$name"
                "$bin" run "$work/$name.yaml" --out "$work/$side/$name" --quiet \
                    >"$work/$side-$name.log" 2>&1 || true
            done
            f=run.h5
            [[ -f $work/base/$name/$f ]] || f=run.failed.h5
            if [[ ! -f $work/base/$name/$f || ! -f $work/new/$name/$f ]]; then
                echo "DIFFERENT $name: $f missing on one side (logs in $work)"; fail=1; continue
            fi
            got=$(h5dump -a /parameters/contact_law "$work/new/$name/$f" 2>/dev/null | grep -o '"[^"]*"' | tail -n 1 | tr -d '"' || true)
            if [[ $f == run.failed.h5 ]]; then
                # A failed file names the settling law; the run must have reached the shaking
                # (a guard stop after a cycle), so that the law asked for has run.
                if grep -q 'stopped the run after cycle' "$work/new-$name.log"; then
                    got="$want, stopped by the guard while shaking"
                else
                    echo "NOT RUN $name: failed before shaking (log $work/new-$name.log)"; fail=1
                fi
            elif [[ $got != "$want" ]]; then
                echo "WRONG LAW $name: asked for $want, the run file says '$got'"; fail=1
            fi
            laws=$((laws + 1))
            if h5diff --exclude-path /provenance "$work/base/$name/$f" "$work/new/$name/$f" >"$work/$name.diff" 2>&1; then
                echo "identical $name ($f, $got)"
            else
                echo "DIFFERENT $name ($f): $(tail -n 2 "$work/$name.diff" | tr '\n' ' ')"; fail=1
            fi
        done
    done
done
echo "$laws laws compared"
exit $fail
