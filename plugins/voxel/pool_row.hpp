#pragma once
// The hot loop of back-projection: one view's single-channel feature, sampled at the nearest pixel,
// pooled into one row of voxels. Along a row the homogeneous projection is a + x·b; a voxel is seen
// when it lies in front of the camera (z > near) and projects inside the image. The portable loop
// and the AVX2 one (8 voxels at a time, the pixels gathered) compute every voxel the same way in
// single precision, so they agree to the bit.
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
#endif

// The kernel back_project uses: AVX2 where the CPU has it and it is allowed (by default it is).
// Returns the previous setting; tests and benchmarks turn it off to run the portable loop.
bool allow_avx2_back_projection(bool allowed);
void pool_row(const RowProjection& p, int lo, int hi, const RowImage& image, Pooling pooling, float* values,
              std::uint16_t* seen);

// A voxel this close to a camera's plane, or behind it, is not seen.
inline constexpr float kNearestDepth = 1e-9f;

}  // namespace vp::voxel
