// pool_row.hpp's loop for AVX2 (this file is built with -mavx2, without FMA: the products and sums
// round as the portable loop's do). Pixels are gathered with the lanes that are not seen masked off,
// so their (possibly wild) indices are never read.
#include <immintrin.h>

#include "back_project.hpp"
#include "pool_row.hpp"

namespace vp::voxel {

void pool_row_avx2(const RowProjection& p, int lo, int hi, const RowImage& image, Pooling pooling, float* values,
                   std::uint16_t* seen) {
  const __m256 a0 = _mm256_set1_ps(p.a[0]), a1 = _mm256_set1_ps(p.a[1]), a2 = _mm256_set1_ps(p.a[2]);
  const __m256 b0 = _mm256_set1_ps(p.b[0]), b1 = _mm256_set1_ps(p.b[1]), b2 = _mm256_set1_ps(p.b[2]);
  const __m256 lanes = _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7), half = _mm256_set1_ps(0.5f);
  const __m256 one = _mm256_set1_ps(1.0f), near = _mm256_set1_ps(kNearestDepth), least = _mm256_set1_ps(-0.5f);
  const __m256 w = _mm256_set1_ps(static_cast<float>(image.width) - 0.5f);
  const __m256 h = _mm256_set1_ps(static_cast<float>(image.height) - 0.5f);
  const __m256i stride = _mm256_set1_epi32(static_cast<int>(image.stride));
  int x = lo;
  for (; x + 8 <= hi; x += 8) {
    const __m256 fx = _mm256_add_ps(_mm256_set1_ps(static_cast<float>(x)), lanes);
    const __m256 pz = _mm256_add_ps(a2, _mm256_mul_ps(fx, b2));
    const __m256 r = _mm256_div_ps(one, pz);
    const __m256 u = _mm256_mul_ps(_mm256_add_ps(a0, _mm256_mul_ps(fx, b0)), r);
    const __m256 v = _mm256_mul_ps(_mm256_add_ps(a1, _mm256_mul_ps(fx, b1)), r);
    __m256 in = _mm256_cmp_ps(pz, near, _CMP_GT_OQ);
    in = _mm256_and_ps(in, _mm256_cmp_ps(u, least, _CMP_GE_OQ));
    in = _mm256_and_ps(in, _mm256_cmp_ps(v, least, _CMP_GE_OQ));
    in = _mm256_and_ps(in, _mm256_cmp_ps(u, w, _CMP_LT_OQ));
    in = _mm256_and_ps(in, _mm256_cmp_ps(v, h, _CMP_LT_OQ));
    if (_mm256_movemask_ps(in) == 0) continue;
    const __m256i column = _mm256_cvttps_epi32(_mm256_add_ps(u, half));
    const __m256i row = _mm256_cvttps_epi32(_mm256_add_ps(v, half));
    const __m256i index = _mm256_add_epi32(_mm256_mullo_epi32(row, stride), column);
    const __m256 s = _mm256_mask_i32gather_ps(_mm256_setzero_ps(), image.pixels, index, in, 4);
    const __m256 old = _mm256_loadu_ps(values + x);
    // max_ps(s, old) is s > old ? s : old, as std::max(old, s) is old < s ? s : old: the same on
    // NaN and on ±0 (and min likewise).
    const __m256 pooled = pooling == Pooling::max   ? _mm256_max_ps(s, old)
                          : pooling == Pooling::min ? _mm256_min_ps(s, old)
                                                    : _mm256_add_ps(old, s);
    _mm256_storeu_ps(values + x, _mm256_blendv_ps(old, pooled, in));
    // Each seen lane's mask is −1: subtracting its 16-bit halves counts it.
    const __m256i mask = _mm256_castps_si256(in);
    const __m128i counted = _mm_packs_epi32(_mm256_castsi256_si128(mask), _mm256_extracti128_si256(mask, 1));
    auto* at = reinterpret_cast<__m128i*>(seen + x);
    _mm_storeu_si128(at, _mm_sub_epi16(_mm_loadu_si128(at), counted));
  }
  pool_row_portable(p, x, hi, image, pooling, values, seen);
}

}  // namespace vp::voxel
