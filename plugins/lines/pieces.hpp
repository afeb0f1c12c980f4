#pragma once
// What the splitting and merging steps of fit_lines share: a piece of a chain (a run of its
// pixels), the pixel moments behind its least-squares line, and the distance test.
#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

namespace vp::lines {

// Sums of the pixel coordinates, their squares and products: a least-squares line in O(1),
// and two pieces' sums add up to their union's.
struct Moments {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;

  void add(cv::Point p) {
    const double x = p.x, y = p.y;
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    syy += y * y;
  }
  Moments& operator+=(const Moments& o) {
    n += o.n;
    sx += o.sx;
    sy += o.sy;
    sxx += o.sxx;
    sxy += o.sxy;
    syy += o.syy;
    return *this;
  }
};

// Pixels first..last (inclusive) of Chains::points.
struct Span {
  int first = 0, last = 0;
};

struct Piece {
  Span span;
  cv::Point2d a, b;  // the fitted segment
  Moments moments;
};

// A segment prepared for many squared-distance queries: from point p to the closest point of ab.
class SegmentDistance {
 public:
  SegmentDistance(cv::Point2d a, cv::Point2d b) : a_(a), ab_(b - a) {
    const double len2 = ab_.dot(ab_);
    inv_len2_ = len2 > 0 ? 1.0 / len2 : 0.0;
  }
  [[nodiscard]] double squared(cv::Point p) const {
    const cv::Point2d ap(p.x - a_.x, p.y - a_.y);
    const double t = std::clamp(ap.dot(ab_) * inv_len2_, 0.0, 1.0);
    const cv::Point2d off = ap - t * ab_;
    return off.dot(off);
  }

 private:
  cv::Point2d a_, ab_;
  double inv_len2_;
};

// Whether every pixel of `span` lies within sqrt(tol2) of segment ab.
inline bool span_within(const std::vector<cv::Point>& points, Span span, cv::Point2d a, cv::Point2d b, double tol2) {
  const SegmentDistance d(a, b);
  for (int i = span.first; i <= span.last; ++i) {
    if (d.squared(points[static_cast<std::size_t>(i)]) > tol2) return false;
  }
  return true;
}

// The least-squares line of the pixels summed in `m`, with `p` and `q` projected onto it as the
// segment's ends; false when the pixels define no line (fewer than two distinct ones). The
// line's direction is the major eigenvector of the pixels' covariance, found without
// trigonometry.
inline bool least_squares_ends(const Moments& m, cv::Point p, cv::Point q, cv::Point2d& a, cv::Point2d& b) {
  if (m.n < 2) return false;
  const double mx = m.sx / m.n, my = m.sy / m.n;
  const double cxx = m.sxx / m.n - mx * mx, cxy = m.sxy / m.n - mx * my, cyy = m.syy / m.n - my * my;
  if (cxx + cyy <= 1e-12) return false;
  const double half = 0.5 * (cxx - cyy), root = std::sqrt(half * half + cxy * cxy);
  // (λmax - cyy, cxy) and (cxy, λmax - cxx) both point along the major axis; take the one that
  // cannot vanish.
  cv::Point2d d = half >= 0 ? cv::Point2d(half + root, cxy) : cv::Point2d(cxy, root - half);
  const double len = std::sqrt(d.dot(d));
  if (len <= 1e-300) return false;
  d /= len;
  const cv::Point2d c(mx, my);
  a = c + d * (cv::Point2d(p.x - mx, p.y - my).dot(d));
  b = c + d * (cv::Point2d(q.x - mx, q.y - my).dot(d));
  return true;
}

}  // namespace vp::lines
