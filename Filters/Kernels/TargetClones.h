// PCC_AVX2_CLONES: GCC's function multi-versioning for the hot loops. The function is compiled
// twice, for AVX2 and for the x86-64 baseline, with everything it calls inlined into it
// (flatten: a callee left out of line would run the baseline code), and an ifunc resolver picks
// one when the library loads. "avx2" does not enable FMA, and the kernels' sums are written as
// sequential loops that the compiler may widen but not reorder, so the clones give the same bits
// (the tests compare the filters against their kernels to the bit either way). Elsewhere (other
// compilers, other targets) the macro is empty.
#ifndef pcc_TargetClones_h
#define pcc_TargetClones_h

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__)
#define PCC_AVX2_CLONES __attribute__((flatten, target_clones("avx2", "default")))
#else
#define PCC_AVX2_CLONES
#endif

#endif
