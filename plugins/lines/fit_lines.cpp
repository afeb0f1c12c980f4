#include "fit_lines.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <tuple>
#include <vp/error.hpp>

#include "chains.hpp"
#include "merge_pieces.hpp"
#include "pieces.hpp"

namespace vp::lines {

namespace {

// Douglas–Peucker on one chain, accepting a run of pixels as one piece when the least-squares
// segment of its pixels (its end pixels projected onto their least-squares line), or else the
// chord between its end pixels, keeps every pixel within the tolerance; otherwise the run is split
// at its pixel farthest from the chord, which then ends one run and starts the next. Trying the
// least-squares segment first gives fewer, longer pieces on wiggly edges than the chord alone.
// The pieces come out in chain order.
//
// A chain is first cut into runs of at most kLongestRun pixels (sharing their end pixels):
// Douglas–Peucker can peel one corner per pass off a long run (a spiral, the walk through a solid
// blob), which costs O(run length · corners); the merge step joins the runs again where one
// segment fits them.
constexpr int kLongestRun = 2048;

void split_chain(const std::vector<cv::Point>& points, Span chain, double tol2, std::vector<Piece>& pieces,
                 std::vector<Span>& stack) {
  stack.clear();
  for (int end = chain.last; end > chain.first; end -= kLongestRun)
    stack.push_back({std::max(chain.first, end - kLongestRun), end});
  if (stack.empty()) stack.push_back(chain);
  while (!stack.empty()) {
    const Span s = stack.back();
    stack.pop_back();
    const cv::Point p = points[static_cast<std::size_t>(s.first)], q = points[static_cast<std::size_t>(s.last)];
    const SegmentDistance chord{cv::Point2d(p), cv::Point2d(q)};
    Piece piece;
    piece.span = s;
    piece.moments.add(p);
    if (s.last != s.first) piece.moments.add(q);
    double worst = -1;
    int at = -1;
    for (int i = s.first + 1; i < s.last; ++i) {
      const cv::Point r = points[static_cast<std::size_t>(i)];
      piece.moments.add(r);
      const double e = chord.squared(r);
      if (e > worst) {
        worst = e;
        at = i;
      }
    }
    if (least_squares_ends(piece.moments, p, q, piece.a, piece.b) && span_within(points, s, piece.a, piece.b, tol2)) {
      pieces.push_back(piece);
    } else if (worst <= tol2) {
      piece.a = cv::Point2d(p);
      piece.b = cv::Point2d(q);
      pieces.push_back(piece);
    } else {
      stack.push_back({at, s.last});
      stack.push_back({s.first, at});
    }
  }
}

// Everything one call needs, kept per thread (see fit_lines).
struct Workspace {
  std::vector<std::uint8_t> state;
  Chains chains;
  std::vector<Span> stack;
  std::vector<Piece> pieces;
  MergeScratch merge;
  std::vector<LineSegment> merged;
  std::vector<std::pair<float, LineSegment>> kept;
};

}  // namespace

std::vector<LineSegment> fit_lines(const cv::Mat& edges, const FitSettings& s) {
  // Buffers kept from call to call on each thread: fresh pages cost more than the fitting itself
  // on a virtual machine (about 14 µs each here). Dropped after an image above 4 megapixels.
  thread_local Workspace w;
  struct Release {
    Workspace& w;
    bool big;
    ~Release() {
      if (big) w = Workspace{};
    }
  } release{w, edges.total() > 4'000'000};

  trace_chains(edges, w.chains, w.state);
  // A hair above tolerance², so that a pixel exactly at the tolerance (a 45° staircase, a
  // half-pixel offset) is not split off by rounding.
  const double tol2 = s.tolerance * s.tolerance * (1 + 1e-9) + 1e-9;
  const std::vector<cv::Point>& points = w.chains.points;
  w.pieces.clear();
  for (int c = 0; c < w.chains.size(); ++c) {
    split_chain(points,
                {w.chains.starts[static_cast<std::size_t>(c)], w.chains.starts[static_cast<std::size_t>(c) + 1] - 1},
                tol2, w.pieces, w.stack);
  }
  merge_pieces(points, w.pieces, s.max_gap, tol2, edges.size(), w.merge, w.merged);

  w.kept.clear();
  for (const LineSegment& seg : w.merged) {
    const float length = seg.length();
    if (length >= s.min_length) w.kept.emplace_back(length, seg);
  }
  std::sort(w.kept.begin(), w.kept.end(), [](const auto& l, const auto& r) {
    if (l.first != r.first) return l.first > r.first;
    const LineSegment &x = l.second, &y = r.second;
    return std::tie(x.a.y, x.a.x, x.b.y, x.b.x) < std::tie(y.a.y, y.a.x, y.b.y, y.b.x);
  });
  std::vector<LineSegment> out;
  out.reserve(w.kept.size());
  for (const auto& k : w.kept) out.push_back(k.second);
  return out;
}

}  // namespace vp::lines
