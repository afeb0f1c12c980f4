// The x-major prefix sums for AVX2 (built with -mavx2; called only where the CPU has it).
//
// As in field.cpp's portable kernel, the block's 16 rows advance together, column by column
// along the lines: a 16x16 block of distances is transposed so that one vector holds a column's
// 16 rows, each column adds its distances to the previous column's sums (moved down one lane
// where the line steps down, the first lane taking the row above the block), and the block is
// transposed back. Here a column is one 32-byte vector, its mask a broadcast and the transposes
// four rounds of unpacks and half swaps: 1.4 instructions a value against the portable kernel's
// 3 (callgrind), which spills its columns. The lane-crossing shift (vperm2i128) is on each
// column's chain; the next group's loads and transposes do not depend on it and fill its latency.
#if !defined(__AVX2__)
#error "prefix_x_major_avx2.cpp is built with -mavx2 (plugins/fdcm/CMakeLists.txt)"
#endif
#include <immintrin.h>

#include <utility>

#include "prefix_x_major.hpp"

namespace vp::fdcm::avx2 {

namespace {

constexpr int kLanes = 16;

// out[c] lane r = in[r] lane c. Unpacks work within each 128-bit half: three rounds of them
// transpose the 8x8 blocks of rows 0-7 and of rows 8-15 (columns 0-7 in the low halves, 8-15 in
// the high ones); the fourth round pairs those halves.
[[gnu::always_inline]] inline void transpose16(const __m256i* in, __m256i* out) {
  __m256i half[2][8];
  for (int h = 0; h < 2; ++h) {
    const __m256i* r = in + 8 * h;
    __m256i t[8], u[8];
    for (int k = 0; k < 4; ++k) {  // rows 2k and 2k + 1 interleaved
      t[2 * k] = _mm256_unpacklo_epi16(r[2 * k], r[2 * k + 1]);
      t[2 * k + 1] = _mm256_unpackhi_epi16(r[2 * k], r[2 * k + 1]);
    }
    for (int j = 0; j < 2; ++j) {  // then pairs of those, 32 bits at a time
      u[4 * j] = _mm256_unpacklo_epi32(t[4 * j], t[4 * j + 2]);
      u[4 * j + 1] = _mm256_unpackhi_epi32(t[4 * j], t[4 * j + 2]);
      u[4 * j + 2] = _mm256_unpacklo_epi32(t[4 * j + 1], t[4 * j + 3]);
      u[4 * j + 3] = _mm256_unpackhi_epi32(t[4 * j + 1], t[4 * j + 3]);
    }
    for (int m = 0; m < 4; ++m) {  // then 64 bits at a time: half[h][c] holds columns c and c + 8
      half[h][2 * m] = _mm256_unpacklo_epi64(u[m], u[m + 4]);
      half[h][2 * m + 1] = _mm256_unpackhi_epi64(u[m], u[m + 4]);
    }
  }
  for (int c = 0; c < 8; ++c) {
    out[c] = _mm256_permute2x128_si256(half[0][c], half[1][c], 0x20);
    out[c + 8] = _mm256_permute2x128_si256(half[0][c], half[1][c], 0x31);
  }
}

template <int Sign>
int prefix_block(const int* back, const std::int16_t* d, std::size_t row_stride, Prefix* plane, std::ptrdiff_t stride,
                 int y0, int width) {
  const int groups = width / kLanes;
  const Prefix* above = plane + static_cast<std::ptrdiff_t>(y0 - 1) * stride;
  __m256i sums = _mm256_setzero_si256();  // column u - 1's 16 rows (zeros left of the image)
  for (int g = 0; g < groups; ++g) {
    const int x_min = Sign > 0 ? g * kLanes : width - kLanes - g * kLanes;
    const int u0 = g * kLanes;
    // down[k]: all ones where the line steps down into column u0 + k.
    alignas(32) std::int16_t down[kLanes];
    const __m256i steps = _mm256_permute4x64_epi64(
        _mm256_packs_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(back + u0)),
                           _mm256_loadu_si256(reinterpret_cast<const __m256i*>(back + u0 + 8))),
        0xD8);
    _mm256_store_si256(reinterpret_cast<__m256i*>(down), _mm256_sub_epi16(_mm256_setzero_si256(), steps));

    __m256i rows[kLanes], columns[kLanes];
    for (int r = 0; r < kLanes; ++r) {
      rows[r] =
          _mm256_loadu_si256(reinterpret_cast<const __m256i*>(d + static_cast<std::size_t>(r) * row_stride + x_min));
    }
    transpose16(rows, columns);
    auto column = [&]<int K>(std::integral_constant<int, K>) {
      constexpr int i = Sign > 0 ? K : kLanes - 1 - K;
      // The sums moved down one lane: lane 0 takes the row above's sum at the predecessor.
      const __m256i above_sum = _mm256_set1_epi16(static_cast<short>(above[x_min + i - Sign]));
      const __m256i moved = _mm256_alignr_epi8(sums, _mm256_permute2x128_si256(sums, above_sum, 0x02), 14);
      sums = _mm256_add_epi16(_mm256_blendv_epi8(sums, moved, _mm256_set1_epi16(down[K])), columns[i]);
      columns[i] = sums;
    };
    [&]<int... K>(std::integer_sequence<int, K...>) { (column(std::integral_constant<int, K>{}), ...); }
    (std::make_integer_sequence<int, kLanes>{});
    transpose16(columns, rows);
    for (int r = 0; r < kLanes; ++r) {
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(plane + static_cast<std::ptrdiff_t>(y0 + r) * stride + x_min),
                          rows[r]);
    }
  }
  return groups * kLanes;
}

}  // namespace

int prefix_block_x_major(int sign, const int* back, const std::int16_t* d, std::size_t row_stride, Prefix* plane,
                         std::ptrdiff_t stride, int y0, int width) {
  return sign > 0 ? prefix_block<1>(back, d, row_stride, plane, stride, y0, width)
                  : prefix_block<-1>(back, d, row_stride, plane, stride, y0, width);
}

}  // namespace vp::fdcm::avx2
