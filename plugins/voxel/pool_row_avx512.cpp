// pool_row.hpp's loop for AVX-512 (16 voxels at a time; built with -ffp-contract=off, so that no
// product and sum fuse: the bits are the portable loop's). The gather and the stores are masked by
// the voxels seen, so the lanes outside the image are never read and their values never written.
#include <immintrin.h>

#include "back_project.hpp"
#include "pool_row.hpp"

namespace vp::voxel {

void pool_row_avx512(const RowProjection& p, int lo, int hi, const RowImage& image, Pooling pooling, float* values,
                     std::uint16_t* seen) {
  const __m512 a0 = _mm512_set1_ps(p.a[0]), a1 = _mm512_set1_ps(p.a[1]), a2 = _mm512_set1_ps(p.a[2]);
  const __m512 b0 = _mm512_set1_ps(p.b[0]), b1 = _mm512_set1_ps(p.b[1]), b2 = _mm512_set1_ps(p.b[2]);
  const __m512 lanes = _mm512_setr_ps(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __m512 half = _mm512_set1_ps(0.5f), one = _mm512_set1_ps(1.0f), near = _mm512_set1_ps(kNearestDepth);
  const __m512 least = _mm512_set1_ps(-0.5f);
  const __m512 w = _mm512_set1_ps(static_cast<float>(image.width) - 0.5f);
  const __m512 h = _mm512_set1_ps(static_cast<float>(image.height) - 0.5f);
  const __m512i stride = _mm512_set1_epi32(static_cast<int>(image.stride));
  const __m256i count = _mm256_set1_epi16(1);
  constexpr __mmask16 all = 0xffff;
  int x = lo;
  for (; x + 16 <= hi; x += 16) {
    const __m512 fx = _mm512_add_ps(_mm512_set1_ps(static_cast<float>(x)), lanes);
    const __m512 pz = _mm512_add_ps(a2, _mm512_mul_ps(fx, b2));
    const __m512 r = _mm512_div_ps(one, pz);
    const __m512 u = _mm512_mul_ps(_mm512_add_ps(a0, _mm512_mul_ps(fx, b0)), r);
    const __m512 v = _mm512_mul_ps(_mm512_add_ps(a1, _mm512_mul_ps(fx, b1)), r);
    __mmask16 in = _mm512_cmp_ps_mask(pz, near, _CMP_GT_OQ);
    in &= _mm512_cmp_ps_mask(u, least, _CMP_GE_OQ) & _mm512_cmp_ps_mask(v, least, _CMP_GE_OQ);
    in &= _mm512_cmp_ps_mask(u, w, _CMP_LT_OQ) & _mm512_cmp_ps_mask(v, h, _CMP_LT_OQ);
    if (in == 0) continue;
    // Masked forms with every lane on: GCC 12's unmasked ones pass an undefined vector and warn.
    const __m512i column = _mm512_maskz_cvttps_epi32(all, _mm512_add_ps(u, half));
    const __m512i row = _mm512_maskz_cvttps_epi32(all, _mm512_add_ps(v, half));
    const __m512i index = _mm512_add_epi32(_mm512_mullo_epi32(row, stride), column);
    const __m512 s = _mm512_mask_i32gather_ps(_mm512_setzero_ps(), in, index, image.pixels, 4);
    const __m512 old = _mm512_loadu_ps(values + x);
    // As in the AVX2 loop: max_ps(s, old) gives std::max(old, s)'s bits on NaN and ±0.
    const __m512 pooled = pooling == Pooling::max   ? _mm512_mask_max_ps(old, in, s, old)
                          : pooling == Pooling::min ? _mm512_mask_min_ps(old, in, s, old)
                                                    : _mm512_add_ps(old, s);
    _mm512_mask_storeu_ps(values + x, in, pooled);
    auto* at = reinterpret_cast<__m256i*>(seen + x);
    _mm256_storeu_si256(at, _mm256_mask_add_epi16(_mm256_loadu_si256(at), in, _mm256_loadu_si256(at), count));
  }
  pool_row_avx2(p, x, hi, image, pooling, values, seen);
}

}  // namespace vp::voxel
