#include "row_sums.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace vp::fdcm {

RowMasks::RowMasks(const DirectionalField& field) : field_(field) {}

const std::int16_t* RowMasks::end(int channel, int steps) {
  auto& mask = end_[{channel, steps}];
  if (!mask.empty()) return mask.data();
  const int width = field_.size().width;
  const ChannelLines& lines = field_.channels().lines(channel);
  const int lowest = static_cast<int>(std::floor(steps * lines.slope));
  mask.assign(static_cast<std::size_t>(width + kRowSlack), 0);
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
  mask.assign(static_cast<std::size_t>(width + kRowSlack), 0);
  for (int x = 0; x < width; ++x) {
    mask[static_cast<std::size_t>(x)] =
        static_cast<std::int16_t>(-lines.back[static_cast<std::size_t>(lines.sign > 0 ? x : width - 1 - x)]);
  }
  return mask.data();
}

namespace {
std::atomic<RowKernel> widest_allowed{RowKernel::avx512};
}  // namespace

RowKernel limit_row_kernel(RowKernel widest) { return widest_allowed.exchange(widest); }

#if defined(__x86_64__) && defined(__GNUC__)

RowKernel row_kernel(int step) {
  if (step != 2) return RowKernel::none;
  const RowKernel here = __builtin_cpu_supports("avx512bw") ? RowKernel::avx512
                         : __builtin_cpu_supports("avx2")   ? RowKernel::avx2
                                                            : RowKernel::none;
  return std::min(here, widest_allowed.load());
}

namespace {

// Each piece's rows are read as streams along the row, more streams than the hardware prefetcher
// follows: ask for each cache line 128 pixels (one step of 64 placements) ahead, measured better
// than 256; with 16 placements a step, 2 and 8 steps ahead had measured worse than 4.
constexpr int kAhead = 128;

[[gnu::target("avx2"), gnu::always_inline]] inline __m256i load(const void* p) {
  return _mm256_loadu_si256(static_cast<const __m256i*>(p));
}

// 32 pixels' prefix sums from `at`, or from `at + other` where the mask is all ones.
[[gnu::target("avx2"), gnu::always_inline]] inline void read32(const Prefix* at, const std::int16_t* mask,
                                                               std::ptrdiff_t other, __m256i& lo, __m256i& hi) {
  lo = load(at);
  hi = load(at + 16);
  _mm_prefetch(reinterpret_cast<const char*>(at + kAhead), _MM_HINT_T0);
  if (mask != nullptr) {
    lo = _mm256_blendv_epi8(lo, load(at + other), load(mask));
    hi = _mm256_blendv_epi8(hi, load(at + other + 16), load(mask + 16));
    _mm_prefetch(reinterpret_cast<const char*>(at + other + kAhead), _MM_HINT_T0);
  }
}

// Two pieces between checks: measured faster than checking after every one, or after 3 to 6.
constexpr std::size_t kCheckEvery = 2;

// 64 placements at a time, in four groups of 16: each piece's pointers and kind are read once for
// all 64 (measured 12-15 % faster per extra template than 16 at a time), with a prefetch for each
// cache line they read.
constexpr int kGroups = 4;
static_assert(DirectionalField::kReadPastRow >= 32 * kGroups && RowMasks::kRowSlack >= 32 * kGroups,
              "the field's and the masks' slack cover a step's reads past a row");

[[gnu::target("avx2")]] void row_sums_avx2(const std::vector<RowRead>& reads, int x0, int count, std::uint32_t budget,
                                           std::vector<std::pair<int, std::uint32_t>>& under) {
  const __m256i even = _mm256_set1_epi32(0xffff);
  const __m256i limit = _mm256_set1_epi32(static_cast<int>(budget));
  const __m256i over = _mm256_set1_epi32(static_cast<int>(budget) + 1);
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const std::size_t n = reads.size();
  for (int i = 0; i < count; i += 16 * kGroups) {
    const int x = x0 + 2 * i;
    // sums[2g] and sums[2g + 1]: placements 16g .. 16g + 7 and 16g + 8 .. 16g + 15. Those past the
    // row's end start over the budget, so they never hold the others back.
    __m256i sums[2 * kGroups];
    for (int h = 0; h < 2 * kGroups; ++h)
      sums[h] = _mm256_and_si256(over, _mm256_cmpgt_epi32(lane, _mm256_set1_epi32(count - i - 8 * h - 1)));
    std::size_t k = 0;
    while (k < n) {
      const std::size_t stop = std::min(n, k + kCheckEvery);
      for (; k < stop; ++k) {
        const RowRead& r = reads[k];
        for (int g = 0; g < kGroups; ++g) {
          __m256i e0, e1, b0, b1;
          read32(r.end + x + 32 * g, r.end_mask == nullptr ? nullptr : r.end_mask + x + 32 * g, r.end_other, e0, e1);
          read32(r.before + x + 32 * g, r.before_mask == nullptr ? nullptr : r.before_mask + x + 32 * g, r.before_other,
                 b0, b1);
          sums[2 * g] = _mm256_add_epi32(sums[2 * g], _mm256_and_si256(_mm256_sub_epi16(e0, b0), even));
          sums[2 * g + 1] = _mm256_add_epi32(sums[2 * g + 1], _mm256_and_si256(_mm256_sub_epi16(e1, b1), even));
        }
      }
      __m256i done = _mm256_set1_epi32(-1);
      for (const __m256i& h : sums) done = _mm256_and_si256(done, _mm256_cmpgt_epi32(h, limit));
      if (_mm256_movemask_epi8(done) == -1) break;
    }
    if (k < n) continue;
    alignas(32) std::uint32_t out[16 * kGroups];
    for (int h = 0; h < 2 * kGroups; ++h) _mm256_store_si256(reinterpret_cast<__m256i*>(out + 8 * h), sums[h]);
    for (int j = 0; j < 16 * kGroups && i + j < count; ++j) {
      if (out[j] <= budget) under.emplace_back(i + j, out[j]);
    }
  }
}

// The same with AVX-512: a group's 32 pixels of a piece end's row in one vector, and the mask's
// choice of row as a masked load.
constexpr int kVectors = kGroups;

[[gnu::target("avx512f,avx512bw")]] void row_sums_avx512(const std::vector<RowRead>& reads, int x0, int count,
                                                         std::uint32_t budget,
                                                         std::vector<std::pair<int, std::uint32_t>>& under) {
  const __m512i even = _mm512_set1_epi32(0xffff);
  const __m512i limit = _mm512_set1_epi32(static_cast<int>(budget));
  const __m512i over = _mm512_set1_epi32(static_cast<int>(budget) + 1);
  // Placements past the row's end start over the budget.
  auto past = [](int left) {
    return static_cast<__mmask16>(left >= 16 ? 0 : left <= 0 ? 0xFFFF : ~((1U << left) - 1));
  };
  const std::size_t n = reads.size();
  for (int i = 0; i < count; i += 16 * kVectors) {
    const int x = x0 + 2 * i, left = count - i;
    __m512i sums[kVectors];
    for (int v = 0; v < kVectors; ++v) sums[v] = _mm512_maskz_mov_epi32(past(left - 16 * v), over);
    std::size_t k = 0;
    while (k < n) {
      const std::size_t stop = std::min(n, k + kCheckEvery);
      for (; k < stop; ++k) {
        const RowRead& r = reads[k];
        const Prefix* end = r.end + x;
        const Prefix* before = r.before + x;
        for (int v = 0; v < kVectors; ++v) {
          _mm_prefetch(reinterpret_cast<const char*>(end + kAhead + 32 * v), _MM_HINT_T0);
          _mm_prefetch(reinterpret_cast<const char*>(before + kAhead + 32 * v), _MM_HINT_T0);
        }
        if (r.end_mask == nullptr) {
          for (int v = 0; v < kVectors; ++v) {
            const __m512i sum = _mm512_sub_epi16(_mm512_loadu_si512(end + 32 * v), _mm512_loadu_si512(before + 32 * v));
            sums[v] = _mm512_add_epi32(sums[v], _mm512_and_si512(sum, even));
          }
          continue;
        }
        const Prefix* end_other = end + r.end_other;
        const Prefix* before_other = before + r.before_other;
        for (int v = 0; v < kVectors; ++v) {
          _mm_prefetch(reinterpret_cast<const char*>(end_other + kAhead + 32 * v), _MM_HINT_T0);
          _mm_prefetch(reinterpret_cast<const char*>(before_other + kAhead + 32 * v), _MM_HINT_T0);
        }
        for (int v = 0; v < kVectors; ++v) {
          const __mmask32 end_down = _mm512_movepi16_mask(_mm512_loadu_si512(r.end_mask + x + 32 * v));
          const __mmask32 before_up = _mm512_movepi16_mask(_mm512_loadu_si512(r.before_mask + x + 32 * v));
          const __m512i e = _mm512_mask_loadu_epi16(_mm512_loadu_si512(end + 32 * v), end_down, end_other + 32 * v);
          const __m512i b =
              _mm512_mask_loadu_epi16(_mm512_loadu_si512(before + 32 * v), before_up, before_other + 32 * v);
          sums[v] = _mm512_add_epi32(sums[v], _mm512_and_si512(_mm512_sub_epi16(e, b), even));
        }
      }
      __mmask16 done = 0xFFFF;
      for (int v = 0; v < kVectors; ++v) done &= _mm512_cmpgt_epu32_mask(sums[v], limit);
      if (done == 0xFFFF) break;
    }
    if (k < n) continue;
    alignas(64) std::uint32_t out[16 * kVectors];
    for (int v = 0; v < kVectors; ++v) _mm512_store_si512(out + 16 * v, sums[v]);
    for (int j = 0; j < 16 * kVectors && j < left; ++j) {
      if (out[j] <= budget) under.emplace_back(i + j, out[j]);
    }
  }
}

}  // namespace

void row_sums(RowKernel kernel, const std::vector<RowRead>& reads, int x0, int count, std::uint32_t budget,
              std::vector<std::pair<int, std::uint32_t>>& under) {
  switch (kernel) {
    case RowKernel::avx2: return row_sums_avx2(reads, x0, count, budget, under);
    case RowKernel::avx512: return row_sums_avx512(reads, x0, count, budget, under);
    case RowKernel::none: break;
  }
  throw std::logic_error("fdcm: the vector search was called without a kernel");
}

#else

RowKernel row_kernel(int) { return RowKernel::none; }

void row_sums(RowKernel, const std::vector<RowRead>&, int, int, std::uint32_t,
              std::vector<std::pair<int, std::uint32_t>>&) {
  throw std::logic_error("fdcm: the vector search was called on a machine without it");
}

#endif

}  // namespace vp::fdcm
