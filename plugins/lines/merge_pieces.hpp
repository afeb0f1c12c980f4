#pragma once
// The last step of fit_lines: pieces whose facing ends are close and whose pixels, together,
// still fit one segment within the tolerance become that one segment — a line broken by small
// gaps (or cut at a junction, or at a closed curve's seam) comes out whole.
#include <array>
#include <opencv2/core.hpp>
#include <vector>
#include <vp/vision/line_set.hpp>

#include "pieces.hpp"

namespace vp::lines {

// Buffers merge_pieces reuses from call to call (their contents do not carry over).
struct MergeScratch {
  struct HandleAt {
    int handle;         // 2 · piece for its first pixel, 2 · piece + 1 for its last
    cv::Point at, far;  // that pixel, and the piece's pixel at its other end
  };
  struct Keyed {
    int key, h1, h2;
  };
  std::vector<int> parent, next, tail, first, fill, count;
  std::vector<std::array<int, 2>> outer;
  std::vector<cv::Point> end;
  std::vector<HandleAt> by_cell;
  std::vector<Keyed> keyed, ordered;
};

// Replaces `out` with one segment per group of merged pieces (a piece merged with nothing is a
// group of its own), in no particular order; `pieces` is used as the groups' storage. Two groups
// are merged through a pair of their current outer end pixels whose Chebyshev distance is at
// most floor(max_gap) + 1 (at most max_gap missing pixels between them on a digital line), when
// the merged segment is longer than either and every pixel of both lies within sqrt(tol2) of it.
// Pairs are tried by increasing angle between the pieces' segments, then increasing gap; end
// pixels are paired through a grid of cells max_gap + 1 wide, so the cost is linear in the
// pieces for small max_gap (plus the pixels checked when a merge is tried).
void merge_pieces(const std::vector<cv::Point>& points, std::vector<Piece>& pieces, double max_gap, double tol2,
                  cv::Size image, MergeScratch& scratch, std::vector<vp::LineSegment>& out);

}  // namespace vp::lines
