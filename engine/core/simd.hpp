// GS_SIMD_CLONES: marks a hot loop function to be compiled for AVX-512F, AVX2 and the baseline
// ISA, one of them picked at load time for the CPU (GCC/Clang function multiversioning on
// x86-64). The clones do the same IEEE operations in the same order on wider registers, and
// the engine is compiled with -ffp-contract=off (no fused multiply-add), so every clone gives
// the same bits as the baseline. Empty where the build already targets AVX2 (GS_NATIVE) or is
// not x86-64.
#pragma once

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(__AVX2__)
#define GS_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define GS_SIMD_CLONES
#endif
