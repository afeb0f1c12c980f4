// The row kernel for 16-byte vectors of the baseline instruction set (SSE2 on x86-64, NEON on ARM): every machine.
#define VP_SIMD_ISA base
#include "row_sums_kernel.inc"
