// The row kernel for AVX-512 (built with -mavx512f -mavx512bw; run only where the CPU has them).
#if !defined(__AVX512BW__)
#error "row_sums_avx512.cpp is built with the flags of its instruction set (plugins/fdcm/CMakeLists.txt)"
#endif
#define VP_SIMD_ISA avx512
#include "row_sums_kernel.inc"
