// The field's prefix sums of an x-major channel over a block of 16 rows, hand-written for AVX2
// (field.cpp has the portable kernel and calls this one where the CPU has AVX2: this file's
// code may only run there, so the check is field.cpp's).
#pragma once

#include <cstddef>
#include <cstdint>

#include "row_kernel.hpp"

namespace vp::fdcm::avx2 {

// Rows y0 .. y0 + 15 of `plane` (origin at pixel (0, 0), `stride` apart; row y0 - 1 and columns
// -1 and width are already summed or zero): out(x, y) = d(x, y) + out(x - sign, y - back[u]),
// u = x (sign +1) or width - 1 - x (sign -1). `d` holds the block's 16 rows of distances,
// `row_stride` apart. Columns in whole groups of 16 only: returns how many columns it summed
// (the first ones along u); the caller sums the rest.
int prefix_block_x_major(int sign, const int* back, const std::int16_t* d, std::size_t row_stride, Prefix* plane,
                         std::ptrdiff_t stride, int y0, int width);

}  // namespace vp::fdcm::avx2
