#include "pool_row.hpp"

#include <algorithm>
#include <atomic>

#include "back_project.hpp"

namespace vp::voxel {

namespace {
std::atomic<bool> avx2_allowed{true};
}

void pool_row_portable(const RowProjection& p, int lo, int hi, const RowImage& image, Pooling pooling, float* values,
                       std::uint16_t* seen) {
  const float w = static_cast<float>(image.width) - 0.5f, h = static_cast<float>(image.height) - 0.5f;
  for (int x = lo; x < hi; ++x) {
    const float fx = static_cast<float>(x);
    const float pz = p.a[2] + fx * p.b[2];
    if (!(pz > kNearestDepth)) continue;
    const float r = 1 / pz;
    const float u = (p.a[0] + fx * p.b[0]) * r, v = (p.a[1] + fx * p.b[1]) * r;
    if (!(u >= -0.5f && v >= -0.5f && u < w && v < h)) continue;
    const float s =
        image.pixels[static_cast<std::ptrdiff_t>(v + 0.5f) * image.stride + static_cast<std::ptrdiff_t>(u + 0.5f)];
    values[x] = pooling == Pooling::max   ? std::max(values[x], s)
                : pooling == Pooling::min ? std::min(values[x], s)
                                          : values[x] + s;
    ++seen[x];
  }
}

bool allow_avx2_back_projection(bool allowed) { return avx2_allowed.exchange(allowed); }

void pool_row(const RowProjection& p, int lo, int hi, const RowImage& image, Pooling pooling, float* values,
              std::uint16_t* seen) {
#if defined(VP_VOXEL_X86_KERNELS)
  static const bool avx2 = __builtin_cpu_supports("avx2");
  // The gather's offsets are 32-bit: an image of 2³¹ floats or more takes the portable loop.
  const bool small = static_cast<double>(image.height) * static_cast<double>(image.stride) < 2147483647.0;
  if (avx2 && small && avx2_allowed.load(std::memory_order_relaxed)) {
    pool_row_avx2(p, lo, hi, image, pooling, values, seen);
    return;
  }
#endif
  pool_row_portable(p, lo, hi, image, pooling, values, seen);
}

}  // namespace vp::voxel
