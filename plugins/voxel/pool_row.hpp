#pragma once
// The hot loop of back-projection: one view's single-channel feature, sampled at the nearest pixel,
// pooled into one row of voxels. Along a row the homogeneous projection is a + x·b; a voxel is seen
// when it lies in front of the camera (z > near) and projects inside the image. The portable loop
// and the vector ones (AVX2: 8 voxels at a time, AVX-512: 16, the pixels gathered) compute every
// voxel the same way in single precision, so they agree to the bit.
#include <cstddef>
#include <cstdint>

namespace vp::voxel {

enum class Pooling;

struct RowProjection {
  float a[3], b[3];  // homogeneous pixel of voxel 0, and its step per voxel
};

struct RowImage {
  const float* pixels;
  std::ptrdiff_t stride;  // floats per image row
  int width, height;
};

void pool_row_portable(const RowProjection& p, int lo, int hi, const RowImage& image, Pooling pooling, float* values,
                       std::uint16_t* seen);
#if defined(VP_VOXEL_X86_KERNELS)
void pool_row_avx2(const RowProjection& p, int lo, int hi, const RowImage& image, Pooling pooling, float* values,
                   std::uint16_t* seen);
void pool_row_avx512(const RowProjection& p, int lo, int hi, const RowImage& image, Pooling pooling, float* values,
                     std::uint16_t* seen);
#endif

// The row loops, narrowest first.
enum class RowKernel { portable, avx2, avx512 };
const char* row_kernel_name(RowKernel kernel);

// The widest loop this build and this CPU have.
RowKernel widest_row_kernel();

// pool_row takes the widest loop the CPU has, at most `limit` (by default no limit: tests and
// benchmarks lower it to compare the loops). Returns the previous limit.
RowKernel limit_row_kernel(RowKernel limit);
void pool_row(const RowProjection& p, int lo, int hi, const RowImage& image, Pooling pooling, float* values,
              std::uint16_t* seen);

// A voxel this close to a camera's plane, or behind it, is not seen.
inline constexpr float kNearestDepth = 1e-9f;

}  // namespace vp::voxel
