// The row kernel for AVX-512 (built with -mavx512f -mavx512bw; run only where the CPU has them).
#define VP_SIMD_ISA avx512
#include "row_sums_kernel.inc"
