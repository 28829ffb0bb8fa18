// GS_SIMD_CLONES: marks a hot loop function to be compiled for AVX-512F, AVX2 and the baseline
// ISA, one of them picked at load time for the CPU (GCC/Clang function multiversioning on
// x86-64). The clones do the same IEEE operations in the same order on wider registers, and
// the engine is compiled with -ffp-contract=off (no fused multiply-add), so every clone gives
// the same bits as the baseline. Empty where the build already targets AVX2 (GS_NATIVE) or is
// not x86-64.
//
// A build configured with GS_SIMD_ISA=avx512f|avx2|default (CMake) compiles only that one of the
// clones, with no dispatch, so that each clone's bits can be compared with the golden digests
// (tests/golden/simd_clones.sh, docs/validation.md "Golden runs").
#pragma once

#if defined(GS_SIMD_ISA_avx512f)
#define GS_SIMD_CLONES __attribute__((target("avx512f")))
#elif defined(GS_SIMD_ISA_avx2)
#define GS_SIMD_CLONES __attribute__((target("avx2")))
#elif defined(GS_SIMD_ISA_default)
#define GS_SIMD_CLONES
#elif defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(__AVX2__)
#define GS_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define GS_SIMD_CLONES
#endif
