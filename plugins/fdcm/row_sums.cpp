#include "row_sums.hpp"

#include <algorithm>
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

#if defined(__x86_64__) && defined(__GNUC__)

bool row_sums_available(int step) { return step == 2 && __builtin_cpu_supports("avx2"); }

namespace {

[[gnu::target("avx2"), gnu::always_inline]] inline __m256i load(const void* p) { return _mm256_loadu_si256(static_cast<const __m256i*>(p)); }

// Each piece's rows are read as streams along the row, more streams than the hardware prefetcher
// follows: ask for the cache line four groups of placements ahead (measured best of 2, 4 and 8).
constexpr int kAhead = 128;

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

}  // namespace

[[gnu::target("avx2")]] void row_sums(const std::vector<RowRead>& reads, int x0, int count, std::uint32_t budget,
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
      // Two pieces between checks: measured faster than checking after every one, or after 3 to 6.
      const std::size_t stop = std::min(n, k + 2);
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

#else

bool row_sums_available(int) { return false; }

void row_sums(const std::vector<RowRead>&, int, int, std::uint32_t, std::vector<std::pair<int, std::uint32_t>>&) {
  throw std::logic_error("fdcm: the vector search was called on a machine without it");
}

#endif

}  // namespace vp::fdcm
