// The row kernel for AVX2 (built with -mavx2; run only where the CPU has it).
#define VP_SIMD_ISA avx2
#include "row_sums_kernel.inc"
