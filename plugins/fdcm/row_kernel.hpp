#pragma once
// What the row kernels (row_sums_kernel.inc) read and write, and the kernels themselves, one per
// instruction set. Kept free of heavier headers: each kernel is built with its set's flags, and
// nothing but the kernel may be compiled with them.
#include <cstddef>
#include <cstdint>

namespace vp::fdcm {

// A field's prefix sums: modulo 2^16, their differences along a line exact.
using Prefix = std::uint16_t;

// How far (pixels) a kernel may read past a row's last placement, for the lanes past it in the
// row's last step of 64 placements: the field's planes and the row masks are followed by as much.
inline constexpr int kRowReadSlack = 128;

// One template piece at one row of placements: its sums for the placement at x are
// end[x] - before[x], where for an x-major piece end[x] is read end_other further instead
// wherever end_mask[x] is all ones (and before[x] likewise); y-major pieces have no masks.
struct RowRead {
  const Prefix* end = nullptr;
  const Prefix* before = nullptr;
  const std::int16_t* end_mask = nullptr;
  const std::int16_t* before_mask = nullptr;
  std::ptrdiff_t end_other = 0, before_other = 0;
};

// A placement whose sum is within the budget: its index in the row, and the sum.
struct RowUnder {
  int index;
  std::uint32_t sum;
};

// The placements x = x0 + 2i, i in [0, count), of one row: writes (i, sum) to `under` (room for
// `count`) for each whose sum over the `n` pieces is at most `budget`; returns how many. The sums
// must fit 31 bits. One kernel per instruction set, each run only where the machine has it.
namespace base {  // 16-byte vectors: SSE2 on x86-64, NEON on ARM
std::size_t row_sums_kernel(const RowRead* reads, std::size_t n, int x0, int count, std::uint32_t budget,
                            RowUnder* under);
}
namespace avx2 {
std::size_t row_sums_kernel(const RowRead* reads, std::size_t n, int x0, int count, std::uint32_t budget,
                            RowUnder* under);
}
namespace avx512 {
std::size_t row_sums_kernel(const RowRead* reads, std::size_t n, int x0, int count, std::uint32_t budget,
                            RowUnder* under);
}

}  // namespace vp::fdcm
