// The row kernel for AVX2 (built with -mavx2; run only where the CPU has it).
#if !defined(__AVX2__)
#error "row_sums_avx2.cpp is built with the flags of its instruction set (plugins/fdcm/CMakeLists.txt)"
#endif
#define VP_SIMD_ISA avx2
#include "row_sums_kernel.inc"
