# Every SIMD clone of the hot loops gives the same bits (on demand, not in ctest: three builds).
# The engine's hot loops are compiled for AVX-512F, AVX2 and the baseline and one is picked at
# load time (engine/core/simd.hpp); this script builds `study` once per clone with that clone
# pinned (CMake GS_SIMD_ISA, no dispatch), in build-simd-<isa>/ beside the source with ccache,
# and runs the golden check (golden.sh) with each: all must match tests/data/golden/digests.txt.
# Clones the CPU lacks (/proc/cpuinfo flags) are skipped and said so.
# Usage: tests/golden/simd_clones.sh [SRC]   (SRC: the source tree, default the current folder)
# Cost: one engine build per clone, about 5 min each on two cores (ccache does not share them).
set -u
SRC=$(cd "${1:-.}" && pwd)
status=0
for isa in default avx2 avx512f; do
    if [ "$isa" != default ] && ! grep -qw "$isa" /proc/cpuinfo; then
        echo "SKIP $isa: this CPU lacks it"
        continue
    fi
    B=$SRC/build-simd-$isa
    mkdir -p "$B" # the logs go inside it (build*/ is ignored by git, files beside it are not)
    cmake -S "$SRC" -B "$B" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
        -DGS_SIMD_ISA=$isa -DGS_BUILD_BENCH=OFF >"$B/simd-cmake.log" 2>&1 || { cat "$B/simd-cmake.log"; exit 1; }
    make -C "$B" -j2 study run_digest >"$B/simd-make.log" 2>&1 || { tail -30 "$B/simd-make.log"; exit 1; }
    # Pinned: no load-time dispatch left in the binary.
    n=$(nm "$B/study" | grep -c '\.resolver$')
    if [ "$n" != 0 ]; then
        echo "FAIL $isa: $n dispatchers in a pinned build"
        status=1
        continue
    fi
    if bash "$SRC/tests/golden/golden.sh" "$B/study" "$B/tests/golden/run_digest" "$SRC" \
        "$B/golden-scratch" >"$B/simd-golden.log" 2>&1; then
        echo "ok   $isa: $(grep 'digests of' "$B/simd-golden.log")"
    else
        tail -20 "$B/simd-golden.log"
        echo "FAIL $isa: bits differ from the golden digests"
        status=1
    fi
done
exit $status
