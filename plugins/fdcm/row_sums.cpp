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
  for (int x = 0; x < width; ++x) {
    const int u = lines.sign > 0 ? x : width - 1 - x;
    if (u + steps >= static_cast<int>(lines.offset.size())) continue;  // no piece starting here fits the image
    const int rise = lines.offset[static_cast<std::size_t>(u + steps)] - lines.offset[static_cast<std::size_t>(u)] - lowest;
    if (rise != 0 && rise != 1) throw std::logic_error("fdcm: a digital line rose other than floor(n t) or one more");
    mask[static_cast<std::size_t>(x)] = static_cast<std::int16_t>(-rise);
  }
  return mask.data();
}

const std::int16_t* RowMasks::before(int channel) {
  auto& mask = before_[channel];
  if (!mask.empty()) return mask.data();
  const int width = field_.size().width;
  const ChannelLines& lines = field_.channels().lines(channel);
  mask.assign(static_cast<std::size_t>(width + kRowSlack), 0);
  for (int x = 0; x < width; ++x) {
    mask[static_cast<std::size_t>(x)] = static_cast<std::int16_t>(-lines.back[static_cast<std::size_t>(lines.sign > 0 ? x : width - 1 - x)]);
  }
  return mask.data();
}

namespace {
std::atomic<RowKernel> widest_allowed{RowKernel::avx512};
}  // namespace

void limit_row_kernel(RowKernel widest) { widest_allowed = widest; }

#if defined(__x86_64__) && defined(__GNUC__)

RowKernel row_kernel(int step) {
  if (step != 2) return RowKernel::none;
  const RowKernel here = __builtin_cpu_supports("avx512bw") ? RowKernel::avx512 : __builtin_cpu_supports("avx2") ? RowKernel::avx2 : RowKernel::none;
  return std::min(here, widest_allowed.load());
}

namespace {

// Each piece's rows are read as streams along the row, more streams than the hardware prefetcher
// follows: ask for the cache line four groups of placements ahead (measured best of 2, 4 and 8).
constexpr int kAhead = 128;

[[gnu::target("avx2"), gnu::always_inline]] inline __m256i load(const void* p) { return _mm256_loadu_si256(static_cast<const __m256i*>(p)); }

// 32 pixels' prefix sums from `at`, or from `at + other` where the mask is all ones.
[[gnu::target("avx2"), gnu::always_inline]] inline void read32(const Prefix* at, const std::int16_t* mask, std::ptrdiff_t other, __m256i& lo,
                                                                __m256i& hi) {
  lo = load(at);
  hi = load(at + 16);
  _mm_prefetch(reinterpret_cast<const char*>(at + kAhead), _MM_HINT_T0);
  if (mask != nullptr) {
    lo = _mm256_blendv_epi8(lo, load(at + other), load(mask));
    hi = _mm256_blendv_epi8(hi, load(at + other + 16), load(mask + 16));
    _mm_prefetch(reinterpret_cast<const char*>(at + other + kAhead), _MM_HINT_T0);
  }
}

[[gnu::target("avx512f,avx512bw"), gnu::always_inline]] inline __m512i read32(const Prefix* at, const std::int16_t* mask, std::ptrdiff_t other) {
  __m512i v = _mm512_loadu_si512(at);
  _mm_prefetch(reinterpret_cast<const char*>(at + kAhead), _MM_HINT_T0);
  if (mask != nullptr) {
    v = _mm512_mask_loadu_epi16(v, _mm512_movepi16_mask(_mm512_loadu_si512(mask)), at + other);
    _mm_prefetch(reinterpret_cast<const char*>(at + other + kAhead), _MM_HINT_T0);
  }
  return v;
}

// Two pieces between checks: measured faster than checking after every one, or after 3 to 6.
constexpr std::size_t kCheckEvery = 2;

[[gnu::target("avx2")]] void row_sums_avx2(const std::vector<RowRead>& reads, int x0, int count, std::uint32_t budget,
                                           std::vector<std::pair<int, std::uint32_t>>& under) {
  const __m256i even = _mm256_set1_epi32(0xffff);
  const __m256i limit = _mm256_set1_epi32(static_cast<int>(budget));
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const std::size_t n = reads.size();
  for (int i = 0; i < count; i += 16) {
    const int x = x0 + 2 * i;
    // Placements past the row's end start over the budget, so they never hold the others back.
    const __m256i over = _mm256_set1_epi32(static_cast<int>(budget) + 1);
    __m256i sums0 = _mm256_and_si256(over, _mm256_cmpgt_epi32(lane, _mm256_set1_epi32(count - i - 1)));
    __m256i sums1 = _mm256_and_si256(over, _mm256_cmpgt_epi32(lane, _mm256_set1_epi32(count - i - 9)));
    std::size_t k = 0;
    while (k < n) {
      const std::size_t stop = std::min(n, k + kCheckEvery);
      for (; k < stop; ++k) {
        const RowRead& r = reads[k];
        __m256i e0, e1, b0, b1;
        read32(r.end + x, r.end_mask == nullptr ? nullptr : r.end_mask + x, r.end_other, e0, e1);
        read32(r.before + x, r.before_mask == nullptr ? nullptr : r.before_mask + x, r.before_other, b0, b1);
        sums0 = _mm256_add_epi32(sums0, _mm256_and_si256(_mm256_sub_epi16(e0, b0), even));
        sums1 = _mm256_add_epi32(sums1, _mm256_and_si256(_mm256_sub_epi16(e1, b1), even));
      }
      const __m256i done = _mm256_and_si256(_mm256_cmpgt_epi32(sums0, limit), _mm256_cmpgt_epi32(sums1, limit));
      if (_mm256_movemask_epi8(done) == -1) break;
    }
    if (k < n) continue;
    alignas(32) std::uint32_t sums[16];
    _mm256_store_si256(reinterpret_cast<__m256i*>(sums), sums0);
    _mm256_store_si256(reinterpret_cast<__m256i*>(sums + 8), sums1);
    for (int j = 0; j < 16 && i + j < count; ++j) {
      if (sums[j] <= budget) under.emplace_back(i + j, sums[j]);
    }
  }
}

// The same with the 32 pixels of a piece's end in one vector, and the mask's choice of row as a
// masked load.
[[gnu::target("avx512f,avx512bw")]] void row_sums_avx512(const std::vector<RowRead>& reads, int x0, int count, std::uint32_t budget,
                                                         std::vector<std::pair<int, std::uint32_t>>& under) {
  const __m512i even = _mm512_set1_epi32(0xffff);
  const __m512i limit = _mm512_set1_epi32(static_cast<int>(budget));
  const __m512i over = _mm512_set1_epi32(static_cast<int>(budget) + 1);
  const std::size_t n = reads.size();
  for (int i = 0; i < count; i += 16) {
    const int x = x0 + 2 * i, left = count - i;
    const auto past = static_cast<__mmask16>(left >= 16 ? 0 : ~((1U << left) - 1));  // start over the budget
    __m512i sums = _mm512_maskz_mov_epi32(past, over);
    std::size_t k = 0;
    while (k < n) {
      const std::size_t stop = std::min(n, k + kCheckEvery);
      for (; k < stop; ++k) {
        const RowRead& r = reads[k];
        const __m512i e = read32(r.end + x, r.end_mask == nullptr ? nullptr : r.end_mask + x, r.end_other);
        const __m512i b = read32(r.before + x, r.before_mask == nullptr ? nullptr : r.before_mask + x, r.before_other);
        sums = _mm512_add_epi32(sums, _mm512_and_si512(_mm512_sub_epi16(e, b), even));
      }
      if (_mm512_cmpgt_epu32_mask(sums, limit) == 0xFFFF) break;
    }
    if (k < n) continue;
    alignas(64) std::uint32_t out[16];
    _mm512_store_si512(out, sums);
    for (int j = 0; j < 16 && j < left; ++j) {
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

void row_sums(RowKernel, const std::vector<RowRead>&, int, int, std::uint32_t, std::vector<std::pair<int, std::uint32_t>>&) {
  throw std::logic_error("fdcm: the vector search was called on a machine without it");
}

#endif

}  // namespace vp::fdcm
