// The row kernel's algorithm, once, over vp/simd.hpp. Included by row_sums_base.cpp,
// row_sums_avx2.cpp and row_sums_avx512.cpp, each built with its instruction set's flags and
// naming it in VP_SIMD_ISA (row_sums.hpp explains the sums; row_sums.cpp picks a kernel at run
// time). The vectors are the widest the set has.
//
// Along a row, a step sums kPlacements placements: per piece, kVectors vectors of each end's
// prefix sums (2 pixels a placement), end minus before in 16-bit lanes (the sums are modulo 2^16,
// their differences exact), the even lanes (the placements) widened and added into kVectors
// 32-bit accumulators. An x-major piece's ends are read from both of their rows and chosen by the
// row mask. Each piece is set up once per step; every cache line it reads is prefetched a step
// ahead. The step stops once every placement in it is over the budget.
#include <vp/simd.hpp>

#include "row_kernel.hpp"

namespace vp::fdcm::VP_SIMD_ISA {

namespace {

namespace simd = vp::simd;

#if defined(__AVX512BW__)
constexpr int kBytes = 64;
#elif defined(__AVX2__)
constexpr int kBytes = 32;
#else
constexpr int kBytes = 16;
#endif
using Pixels = simd::vec<std::uint16_t, kBytes>;
using PixelMask = simd::vec<std::int16_t, kBytes>;
using Sums = simd::vec<std::uint32_t, kBytes>;
using SumMask = simd::vec<std::int32_t, kBytes>;
constexpr int kPixelLanes = simd::lanes<Pixels>;
constexpr int kSumLanes = simd::lanes<Sums>;
// 64 placements a step (measured 12-15 % faster per extra template than 16); 32 with 16-byte
// vectors, whose accumulators would otherwise not fit the registers.
constexpr int kPlacements = kBytes == 16 ? 32 : 64;
constexpr int kVectors = kPlacements / kSumLanes;
static_assert(kRowReadSlack >= 2 * kPlacements, "the field's and the masks' slack cover a step's reads past a row");
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "the placements are the 16-bit lanes at the low half of each 32");

// Each cache line is asked for 128 pixels ahead: measured better than 256.
constexpr int kAhead = 128;
constexpr int kLinePixels = 64 / static_cast<int>(sizeof(Prefix));
// Two pieces between checks of the budget: measured faster than after every one, or 3 to 6.
constexpr std::size_t kCheckEvery = 2;

// Vector v of a step starts a cache line: ask for the line 128 pixels on.
[[gnu::always_inline]] inline void prefetch_line(const Prefix* at, int v) {
  if ((v * kPixelLanes) % kLinePixels == 0) simd::prefetch(at + v * kPixelLanes + kAhead);
}

}  // namespace

std::size_t row_sums_kernel(const RowRead* reads, std::size_t n, int x0, int count, std::uint32_t budget,
                            RowUnder* under) {
  const Sums even = simd::splat<Sums>(0xffffU);
  const SumMask limit = simd::splat<SumMask>(budget);  // sums fit 31 bits: compared as signed (one instruction)
  const Sums over = simd::splat<Sums>(budget + 1);
  const SumMask lane = simd::iota<SumMask>();
  std::size_t found = 0;
  for (int i = 0; i < count; i += kPlacements) {
    const int x = x0 + 2 * i;
    // Placements past the row's end start over the budget, so they never hold the others back.
    Sums sums[kVectors];
    for (int v = 0; v < kVectors; ++v) {
      sums[v] = simd::select(lane > simd::splat<SumMask>(count - i - v * kSumLanes - 1), Sums{}, over);
    }
    std::size_t k = 0;
    while (k < n) {
      const std::size_t stop = k + kCheckEvery < n ? k + kCheckEvery : n;
      for (; k < stop; ++k) {
        const RowRead& r = reads[k];
        const Prefix* end = r.end + x;
        const Prefix* before = r.before + x;
        if (r.end_mask == nullptr) {
          for (int v = 0; v < kVectors; ++v) {
            prefetch_line(end, v);
            prefetch_line(before, v);
            const Pixels sum = simd::load<Pixels>(end + v * kPixelLanes) - simd::load<Pixels>(before + v * kPixelLanes);
            sums[v] += simd::bits<Sums>(sum) & even;
          }
          continue;
        }
        const Prefix* end_other = end + r.end_other;
        const Prefix* before_other = before + r.before_other;
        for (int v = 0; v < kVectors; ++v) {
          prefetch_line(end, v);
          prefetch_line(before, v);
          prefetch_line(end_other, v);
          prefetch_line(before_other, v);
          const int at = v * kPixelLanes;
          const Pixels e = simd::select(simd::load<PixelMask>(r.end_mask + x + at), simd::load<Pixels>(end + at),
                                        simd::load<Pixels>(end_other + at));
          const Pixels b = simd::select(simd::load<PixelMask>(r.before_mask + x + at), simd::load<Pixels>(before + at),
                                        simd::load<Pixels>(before_other + at));
          sums[v] += simd::bits<Sums>(e - b) & even;
        }
      }
      SumMask done = simd::splat<SumMask>(-1);
      for (const Sums& s : sums) done &= simd::bits<SumMask>(s) > limit;
      if (simd::all(done)) break;
    }
    if (k < n) continue;
    alignas(64) std::uint32_t out[kPlacements];
    for (int v = 0; v < kVectors; ++v) simd::store(out + v * kSumLanes, sums[v]);
    for (int j = 0; j < kPlacements && i + j < count; ++j) {
      if (out[j] <= budget) under[found++] = {i + j, out[j]};
    }
  }
  return found;
}

}  // namespace vp::fdcm::VP_SIMD_ISA
