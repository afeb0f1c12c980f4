#pragma once
// The matcher's inner loop for the placement step of 2 pixels (the reference's): a template's
// summed costs at 64 neighbouring placements of one row at once, with AVX2 or AVX-512.
//
// Along a row of placements each template piece reads its two prefix sums from two rows of its
// channel plane at consecutive addresses, so 32 pixels of both rows are loaded in two vectors
// each and subtracted in 16-bit lanes (the sums are modulo 2^16, their differences exact); the
// even lanes are the placements, widened to 32 bits and added up. An x-major piece's ends sit on
// one of two rows depending on the column it starts in (its digital line steps down or not
// before it): both rows are loaded and blended with a per-column mask of the channel
// (RowMasks). No placement is skipped. Groups of 16 placements are summed four at a time, so
// that each piece is set up once for 64; the 64 stop together once every one is over the
// budget. With AVX-512 a group's 32 pixels are one vector. The scalar search with its Lipschitz
// skip (match.cpp) serves other steps and machines without AVX2.
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "field.hpp"

namespace vp::fdcm {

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

// Per x-major channel and piece length, which start columns put a piece's ends on the other row,
// for one field; each mask is built on first use, so not thread-safe: the matcher asks for every
// mask it needs before it searches in parallel. Masks run `kRowSlack` columns past the image for
// the lanes of a row's last, partial step of 64 placements.
class RowMasks {
 public:
  static constexpr int kRowSlack = DirectionalField::kReadPastRow;
  explicit RowMasks(const DirectionalField& field);
  // All ones at start column X where the piece of `steps` steps from X ends one row below its
  // shortest rise, floor(steps · slope).
  const std::int16_t* end(int channel, int steps);
  // All ones at start column X whose predecessor lies on the row above.
  const std::int16_t* before(int channel);

 private:
  const DirectionalField& field_;
  std::map<std::pair<int, int>, std::vector<std::int16_t>> end_;  // by (channel, steps)
  std::map<int, std::vector<std::int16_t>> before_;               // by channel
};

// The vector kernels, narrowest first: a group of 16 placements in two AVX2 vectors, or in one
// AVX-512 vector (fewer instructions per piece). none: the scalar search (match.cpp).
enum class RowKernel { none, avx2, avx512 };

// The widest kernel this machine runs for placement step `step` (only step 2 has any), and at
// most the limit below.
RowKernel row_kernel(int step);
// For tests and benchmarks: from now on row_kernel() returns at most `widest`; returns the limit
// it replaces.
RowKernel limit_row_kernel(RowKernel widest);

// The placements x = x0 + 2i, i in [0, count), of one row: appends (i, sum) for each whose sum
// of every piece is at most `budget`. The sums must fit 31 bits; `kernel` must run here.
void row_sums(RowKernel kernel, const std::vector<RowRead>& reads, int x0, int count, std::uint32_t budget,
              std::vector<std::pair<int, std::uint32_t>>& under);

}  // namespace vp::fdcm
