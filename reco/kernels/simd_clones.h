// Functions marked SDHCAL_SIMD_CLONES are compiled for AVX2 and the baseline
// instruction set (GCC on x86-64 Linux) and the best one for the CPU is chosen at load time.
// (A compiler-cloned AVX-512 version was measured slower on the Xeon this was written on: the
// core clocks down while 512-bit units are busy. The hand-written AVX-512 paths chosen by
// core/simd_level.h were measured faster on the AMD EPYC of a later session.)
// The build turns off fused multiply-adds (-ffp-contract=off), so every version rounds each
// multiply and add as the baseline does and all give the same bits.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define SDHCAL_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SDHCAL_SIMD_CLONES
#endif
