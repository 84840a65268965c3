#pragma once
/// CMCL_VECTOR_CLONES marks a hot loop to be compiled for AVX-512 and AVX2 as well as the
/// baseline, picked at run time (GCC function multi-versioning; other compilers and CPUs build
/// the baseline only). Loops so marked must be element-wise or sum integers, use no FMA
/// (-ffp-contract=off) and no float reassociation, so every version gives bit-identical results.

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define CMCL_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define CMCL_VECTOR_CLONES
#endif
