#include "row_sums.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

namespace vp::fdcm {

RowMasks::RowMasks(const DirectionalField& field) : field_(field) {}

const std::int16_t* RowMasks::end(int channel, int steps) {
  auto& mask = end_[{channel, steps}];
  if (!mask.empty()) return mask.data();
  const int width = field_.size().width;
  const ChannelLines& lines = field_.channels().lines(channel);
  const int lowest = static_cast<int>(std::floor(steps * lines.slope));
  mask.assign(static_cast<std::size_t>(width + kRowReadSlack), 0);
  // Along the line u = x (or width - 1 - x); from u >= fits no piece fits the image. Loops without
  // branches: a template search asks for thousands of these.
  const int fits = std::clamp(static_cast<int>(lines.offset.size()) - steps, 0, width);
  const int* offset = lines.offset.data();
  std::int16_t* out = mask.data();
  int other = 0;  // non-zero if a rise was neither 0 nor 1
  for (int u = 0; u < fits; ++u) {
    const int rise = offset[u + steps] - offset[u] - lowest;
    other |= rise & ~1;
    out[lines.sign > 0 ? u : width - 1 - u] = static_cast<std::int16_t>(-rise);
  }
  if (other != 0) throw std::logic_error("fdcm: a digital line rose other than floor(n t) or one more");
  return mask.data();
}

const std::int16_t* RowMasks::before(int channel) {
  auto& mask = before_[channel];
  if (!mask.empty()) return mask.data();
  const int width = field_.size().width;
  const ChannelLines& lines = field_.channels().lines(channel);
  mask.assign(static_cast<std::size_t>(width + kRowReadSlack), 0);
  for (int x = 0; x < width; ++x) {
    mask[static_cast<std::size_t>(x)] =
        static_cast<std::int16_t>(-lines.back[static_cast<std::size_t>(lines.sign > 0 ? x : width - 1 - x)]);
  }
  return mask.data();
}

namespace {
std::atomic<RowKernel> widest_allowed{RowKernel::avx512};

// The widest kernel built into this vpipe that this CPU runs.
RowKernel widest_here() {
#if defined(VP_FDCM_X86_KERNELS)
  if (__builtin_cpu_supports("avx512bw")) return RowKernel::avx512;
  if (__builtin_cpu_supports("avx2")) return RowKernel::avx2;
#endif
  return RowKernel::base;
}
}  // namespace

const char* to_string(RowKernel kernel) {
  switch (kernel) {
    case RowKernel::none: return "scalar";
    case RowKernel::base: return "16-byte vectors";
    case RowKernel::avx2: return "AVX2";
    case RowKernel::avx512: return "AVX-512";
  }
  return "?";
}

RowKernel limit_row_kernel(RowKernel widest) { return widest_allowed.exchange(widest); }

RowKernel row_kernel(int step) {
  if (step != 2) return RowKernel::none;
  static const RowKernel here = widest_here();
  return std::min(here, widest_allowed.load());
}

std::size_t row_sums(RowKernel kernel, const std::vector<RowRead>& reads, int x0, int count, std::uint32_t budget,
                     RowUnder* under) {
  switch (kernel) {
    case RowKernel::base: return base::row_sums_kernel(reads.data(), reads.size(), x0, count, budget, under);
#if defined(VP_FDCM_X86_KERNELS)
    case RowKernel::avx2: return avx2::row_sums_kernel(reads.data(), reads.size(), x0, count, budget, under);
    case RowKernel::avx512: return avx512::row_sums_kernel(reads.data(), reads.size(), x0, count, budget, under);
#else
    case RowKernel::avx2:
    case RowKernel::avx512:
#endif
    case RowKernel::none: break;
  }
  throw std::logic_error("fdcm: the vector search was called without a kernel built here");
}

}  // namespace vp::fdcm
