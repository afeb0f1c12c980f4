#include "pool_row.hpp"

#include <algorithm>
#include <atomic>

#include "back_project.hpp"

namespace vp::voxel {

namespace {
std::atomic<RowKernel> kernel_limit{RowKernel::avx512};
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

const char* row_kernel_name(RowKernel kernel) {
  return kernel == RowKernel::avx512 ? "AVX-512" : kernel == RowKernel::avx2 ? "AVX2" : "portable";
}

RowKernel widest_row_kernel() {
#if defined(VP_VOXEL_X86_KERNELS)
  static const RowKernel widest =
      __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl")
          ? RowKernel::avx512
      : __builtin_cpu_supports("avx2") ? RowKernel::avx2
                                       : RowKernel::portable;
  return widest;
#else
  return RowKernel::portable;
#endif
}

RowKernel limit_row_kernel(RowKernel limit) { return kernel_limit.exchange(limit); }

void pool_row(const RowProjection& p, int lo, int hi, const RowImage& image, Pooling pooling, float* values,
              std::uint16_t* seen) {
#if defined(VP_VOXEL_X86_KERNELS)
  // The gathers' offsets are 32-bit: an image of 2³¹ floats or more takes the portable loop.
  const bool small = static_cast<double>(image.height) * static_cast<double>(image.stride) < 2147483647.0;
  const RowKernel kernel = std::min(widest_row_kernel(), kernel_limit.load(std::memory_order_relaxed));
  if (small && kernel == RowKernel::avx512) {
    pool_row_avx512(p, lo, hi, image, pooling, values, seen);
    return;
  }
  if (small && kernel == RowKernel::avx2) {
    pool_row_avx2(p, lo, hi, image, pooling, values, seen);
    return;
  }
#endif
  pool_row_portable(p, lo, hi, image, pooling, values, seen);
}

}  // namespace vp::voxel
