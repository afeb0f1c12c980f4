#pragma once
// The matcher's inner loop for the placement step of 2 pixels (the reference's): a template's
// summed costs at the neighbouring placements of one row at once, with the vector kernels of
// row_kernel.hpp (one algorithm, row_sums_kernel.inc, built per instruction set).
//
// Along a row of placements each template piece reads its two prefix sums from two rows of its
// channel plane at consecutive addresses, so a vector of pixels of both rows is loaded at once
// and subtracted in 16-bit lanes; the even lanes are the placements. An x-major piece's ends sit
// on one of two rows depending on the column it starts in (its digital line steps down or not
// before it): both rows are loaded and blended with a per-column mask of the channel
// (RowMasks). No placement is skipped. The scalar search with its Lipschitz skip (match.cpp)
// serves other steps.
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "field.hpp"
#include "row_kernel.hpp"

namespace vp::fdcm {

// Per x-major channel and piece length, which start columns put a piece's ends on the other row,
// for one field; each mask is built on first use, so not thread-safe: the matcher asks for every
// mask it needs before it searches in parallel. Masks run `kRowReadSlack` columns past the image for
// the lanes of a row's last, partial step of 64 placements.
class RowMasks {
 public:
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

// The vector kernels, narrowest first: 16-byte vectors (every machine), AVX2, AVX-512. none: the
// scalar search (match.cpp).
enum class RowKernel { none, base, avx2, avx512 };
const char* to_string(RowKernel kernel);

// The widest kernel this machine runs for placement step `step` (only step 2 has any), and at
// most the limit below.
RowKernel row_kernel(int step);
// For tests and benchmarks: from now on row_kernel() returns at most `widest`; returns the limit
// it replaces.
RowKernel limit_row_kernel(RowKernel widest);

// The placements x = x0 + 2i, i in [0, count), of one row: writes (i, sum) to `under` (room for
// `count`) for each whose sum of every piece is at most `budget`, and returns how many. The sums
// must fit 31 bits; `kernel` must run here.
std::size_t row_sums(RowKernel kernel, const std::vector<RowRead>& reads, int x0, int count, std::uint32_t budget,
                     RowUnder* under);

}  // namespace vp::fdcm
