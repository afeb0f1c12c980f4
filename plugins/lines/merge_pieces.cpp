#include "merge_pieces.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace vp::lines {

namespace {

double squared(cv::Point d) { return static_cast<double>(d.x) * d.x + static_cast<double>(d.y) * d.y; }

template <typename T>
T& at(std::vector<T>& v, int i) {
  return v[static_cast<std::size_t>(i)];
}
template <typename T>
const T& at(const std::vector<T>& v, int i) {
  return v[static_cast<std::size_t>(i)];
}

// Pieces joined into groups (union-find); a group's segment and moments are kept in its root
// piece, its two outer end handles in `outer`, its members as a list from the root.
class Groups {
 public:
  Groups(const std::vector<cv::Point>& points, std::vector<Piece>& pieces, double tol2, MergeScratch& s)
      : points_(points),
        pieces_(pieces),
        tol2_(tol2),
        parent_(s.parent),
        next_(s.next),
        tail_(s.tail),
        outer_(s.outer),
        end_(s.end) {
    const std::size_t n = pieces.size();
    parent_.resize(n);
    next_.assign(n, -1);
    tail_.resize(n);
    outer_.resize(n);
    end_.resize(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
      const int id = static_cast<int>(i);
      parent_[i] = tail_[i] = id;
      outer_[i] = {2 * id, 2 * id + 1};
      end_[2 * i] = at(points_, pieces[i].span.first);
      end_[2 * i + 1] = at(points_, pieces[i].span.last);
    }
  }

  [[nodiscard]] int handles() const { return static_cast<int>(end_.size()); }
  [[nodiscard]] const Piece& piece(int i) const { return at(pieces_, i); }
  [[nodiscard]] cv::Point end_pixel(int handle) const { return at(end_, handle); }

  // Merges the groups of the two handles if both are still outer ends, the merged segment runs
  // from one group's far end to the other's, and every pixel of both is within the tolerance.
  void try_merge(int h1, int h2) {
    const int g1 = find(h1 / 2), g2 = find(h2 / 2);
    if (g1 == g2) return;
    const int s1 = side(g1, h1), s2 = side(g2, h2);
    if (s1 < 0 || s2 < 0) return;
    const int o1 = at(outer_, g1)[static_cast<std::size_t>(1 - s1)],
              o2 = at(outer_, g2)[static_cast<std::size_t>(1 - s2)];
    const cv::Point e1 = end_pixel(o1), e2 = end_pixel(o2), f1 = end_pixel(h1), f2 = end_pixel(h2);
    const double merged = squared(e1 - e2);
    if (merged <= squared(e1 - f1) || merged <= squared(e2 - f2))
      return;  // not end to end: folding back or side by side
    if (!near_line(e1, e2, f1, merged) || !near_line(e1, e2, f2, merged)) return;  // as in the candidate search
    Piece& r1 = at(pieces_, g1);
    Moments m = r1.moments;
    m += at(pieces_, g2).moments;
    cv::Point2d a, b;
    const std::array<cv::Point, 4> ends = {e1, e2, f1, f2};
    bool fits = least_squares_ends(m, e1, e2, a, b) && group_fits(g1, g2, a, b, ends);
    if (!fits) {
      a = cv::Point2d(e1);
      b = cv::Point2d(e2);
      fits = group_fits(g1, g2, a, b, ends);
    }
    if (!fits) return;
    at(parent_, g2) = g1;
    at(next_, at(tail_, g1)) = g2;
    at(tail_, g1) = at(tail_, g2);
    at(outer_, g1) = {o1, o2};
    r1.a = a;
    r1.b = b;
    r1.moments = m;
  }

  void segments(std::vector<LineSegment>& out) const {
    out.clear();
    for (std::size_t i = 0; i < parent_.size(); ++i) {
      if (parent_[i] == static_cast<int>(i)) out.push_back({cv::Point2f(pieces_[i].a), cv::Point2f(pieces_[i].b)});
    }
  }

 private:
  int find(int p) {
    while (at(parent_, p) != p) {
      const int up = at(parent_, at(parent_, p));
      at(parent_, p) = up;
      p = up;
    }
    return p;
  }

  // Whether p is within 2 · tolerance of the line through e1 and e2 (|e2 - e1|² = len2).
  [[nodiscard]] bool near_line(cv::Point e1, cv::Point e2, cv::Point p, double len2) const {
    const cv::Point d = e2 - e1, v = p - e1;
    const double cross = static_cast<double>(d.x) * v.y - static_cast<double>(d.y) * v.x;
    return cross * cross <= 4 * tol2_ * len2;
  }

  [[nodiscard]] int side(int group, int handle) const {
    const auto& o = at(outer_, group);
    return o[0] == handle ? 0 : o[1] == handle ? 1 : -1;
  }

  // Every pixel of both groups within the tolerance of ab; the four end pixels are tried first,
  // since they are where a bad merge shows.
  bool group_fits(int g1, int g2, cv::Point2d a, cv::Point2d b, const std::array<cv::Point, 4>& ends) const {
    const SegmentDistance d(a, b);
    for (const cv::Point& p : ends) {
      if (d.squared(p) > tol2_) return false;
    }
    for (int g : {g1, g2}) {
      for (int member = g; member >= 0; member = at(next_, member)) {
        if (!span_within(points_, at(pieces_, member).span, a, b, tol2_)) return false;
      }
    }
    return true;
  }

  const std::vector<cv::Point>& points_;
  std::vector<Piece>& pieces_;
  double tol2_;
  std::vector<int>&parent_, &next_, &tail_;
  std::vector<std::array<int, 2>>& outer_;
  std::vector<cv::Point>& end_;  // each handle's end pixel
};

// |cos| of the angle between two pieces' segments; 0 when either is a point, which has no
// direction (its pairs are tried last).
double alignment(const Piece& p, const Piece& q) {
  const cv::Point2d u = p.b - p.a, v = q.b - q.a;
  const double uu = u.dot(u), vv = v.dot(v);
  return uu < 1e-12 || vv < 1e-12 ? 0.0 : std::fabs(u.dot(v)) / std::sqrt(uu * vv);
}

// Candidate pairs of handles, keyed by the angle between the two pieces' segments (33 bins, even
// up to 30°, the rest together) and then by gap: the key space is small, so a counting sort
// orders them in linear time, keeping the search order within a key.
class Candidates {
 public:
  Candidates(int reach, int handles, MergeScratch& s)
      : gaps_(reach + 1), count_(s.count), keyed_(s.keyed), ordered_(s.ordered) {
    count_.assign(static_cast<std::size_t>(kBins * gaps_) + 1, 0);
    keyed_.clear();
    keyed_.reserve(static_cast<std::size_t>(handles));
  }

  void add(double alignment, int gap, int h1, int h2) {
    // 1 - |cos θ| = 2 sin²(θ/2), so sqrt(2 (1 - |cos θ|)) = 2 sin(θ/2) ≈ θ.
    const double theta = std::sqrt(2 * std::max(0.0, 1 - alignment));
    const int bin = std::min(kBins - 1, static_cast<int>(theta / (std::numbers::pi / 6) * (kBins - 1)));
    const int key = bin * gaps_ + gap;
    keyed_.push_back({key, h1, h2});
    ++at(count_, key + 1);
  }

  // The pairs in key order.
  const std::vector<MergeScratch::Keyed>& ordered() {
    for (std::size_t k = 1; k < count_.size(); ++k) count_[k] += count_[k - 1];
    ordered_.resize(keyed_.size());
    for (const MergeScratch::Keyed& c : keyed_) at(ordered_, at(count_, c.key)++) = c;
    return ordered_;
  }

 private:
  static constexpr int kBins = 33;
  int gaps_;
  std::vector<int>& count_;
  std::vector<MergeScratch::Keyed>&keyed_, &ordered_;
};

}  // namespace

void merge_pieces(const std::vector<cv::Point>& points, std::vector<Piece>& pieces, double max_gap, double tol2,
                  cv::Size image, MergeScratch& scratch, std::vector<LineSegment>& out) {
  Groups groups(points, pieces, tol2, scratch);
  const int handles = groups.handles();
  // Cells `reach` pixels wide: two end pixels at Chebyshev distance <= reach are in the same cell
  // or in neighbouring ones.
  const double widest = std::max(image.width, image.height) + 1.0;
  const int reach = static_cast<int>(std::floor(std::min(max_gap, widest))) + 1;
  const int grid_w = image.width / reach + 1, grid_h = image.height / reach + 1;
  std::vector<int>& first = scratch.first;
  first.assign(static_cast<std::size_t>(grid_w) * static_cast<std::size_t>(grid_h) + 1, 0);
  const auto cell_of = [&](cv::Point p) { return (p.y / reach) * grid_w + p.x / reach; };
  for (int h = 0; h < handles; ++h) ++at(first, cell_of(groups.end_pixel(h)) + 1);
  for (std::size_t c = 1; c < first.size(); ++c) first[c] += first[c - 1];
  std::vector<MergeScratch::HandleAt>& by_cell =
      scratch.by_cell;  // handles grouped by cell, in handle order within one
  by_cell.resize(static_cast<std::size_t>(handles));
  scratch.fill.assign(first.begin(), first.end() - 1);
  for (int h = 0; h < handles; ++h) {
    const cv::Point p = groups.end_pixel(h);
    at(by_cell, at(scratch.fill, cell_of(p))++) = {h, p, groups.end_pixel(h ^ 1)};
  }

  const double strip2 = 4 * tol2;  // (2 · tolerance)²
  Candidates candidates(reach, handles, scratch);
  // A pair of end pixels is a candidate if they are within reach and their pieces could continue
  // each other.
  const auto consider = [&](const MergeScratch::HandleAt& e1, const MergeScratch::HandleAt& e2) {
    const cv::Point p = e1.at, q = e2.at;
    const int gap = std::max(std::abs(p.x - q.x), std::abs(p.y - q.y));
    const int h1 = e1.handle, h2 = e2.handle;
    if (gap > reach || h1 / 2 == h2 / 2) return;
    // End to end: the pieces' far ends are farther apart than either piece is long.
    const cv::Point p_far = e1.far, q_far = e2.far;
    const cv::Point far = q_far - p_far;
    const double span = squared(far);
    if (span <= squared(p_far - p) || span <= squared(q_far - q)) return;
    // Near ends within 2 · tolerance of the line through the far ends: if all four lie within the
    // tolerance of one segment, so do the far ends, and the line through them strays from it by
    // at most the tolerance in between. This rules out most pairs without a fit.
    const cv::Point dp = p - p_far, dq = q - p_far;
    const double cp = static_cast<double>(far.x) * dp.y - static_cast<double>(far.y) * dp.x;
    const double cq = static_cast<double>(far.x) * dq.y - static_cast<double>(far.y) * dq.x;
    if (cp * cp > strip2 * span || cq * cq > strip2 * span) return;
    candidates.add(alignment(groups.piece(h1 / 2), groups.piece(h2 / 2)), gap, std::min(h1, h2), std::max(h1, h2));
  };
  // Each pair of cells once: an entry meets the later entries of its own cell and those of the
  // cell to its right (contiguous in by_cell), and every entry of the three cells below.
  for (int cy = 0; cy < grid_h; ++cy) {
    for (int cx = 0; cx < grid_w; ++cx) {
      const int cell = cy * grid_w + cx;
      if (at(first, cell) == at(first, cell + 1)) continue;
      const int right_end = at(first, cell + (cx + 1 < grid_w ? 2 : 1));
      int below_from = 0, below_to = 0;
      if (cy + 1 < grid_h) {
        const int below = cell + grid_w;
        below_from = at(first, below - (cx > 0 ? 1 : 0));
        below_to = at(first, below + (cx + 1 < grid_w ? 2 : 1));
      }
      for (int i = at(first, cell); i < at(first, cell + 1); ++i) {
        const MergeScratch::HandleAt& e = at(by_cell, i);
        for (int j = i + 1; j < right_end; ++j) consider(e, at(by_cell, j));
        for (int j = below_from; j < below_to; ++j) consider(e, at(by_cell, j));
      }
    }
  }
  for (const MergeScratch::Keyed& c : candidates.ordered()) groups.try_merge(c.h1, c.h2);
  groups.segments(out);
}

}  // namespace vp::lines
