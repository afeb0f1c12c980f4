#include "homography_checks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace vp::geom {

namespace {

std::array<cv::Point2d, 5> probes_of(const cv::Rect2d& box) {
  return {box.tl(), cv::Point2d(box.x + box.width, box.y), box.br(), cv::Point2d(box.x, box.y + box.height),
          cv::Point2d(box.x + box.width / 2, box.y + box.height / 2)};
}

std::string format(const char* pattern, double value, double limit) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, value, limit);
  return text;
}

// H scaled so that w = 1 at the box's centre (H and any multiple of it are the same map).
cv::Matx33d normalised(const cv::Matx33d& H, const cv::Rect2d& box) {
  const cv::Point2d c(box.x + box.width / 2, box.y + box.height / 2);
  return H * (1.0 / (H(2, 0) * c.x + H(2, 1) * c.y + H(2, 2)));
}

}  // namespace

std::string homography_defect(const cv::Matx33d& H, const cv::Rect2d& from_box) {
  for (double v : H.val) {
    if (!std::isfinite(v)) return "the homography is not finite";
  }
  const cv::Point2d c(from_box.x + from_box.width / 2, from_box.y + from_box.height / 2);
  if (std::abs(H(2, 0) * c.x + H(2, 1) * c.y + H(2, 2)) < 1e-300) return "the homography sends the shape to infinity";
  // With w = 1 at the centre, w must stay positive over the region (the horizon does not cross
  // it); then the map's local orientation is the sign of det(H) / w³, the same everywhere.
  const cv::Matx33d Hn = normalised(H, from_box);
  for (const cv::Point2d& p : probes_of(from_box)) {
    if (Hn(2, 0) * p.x + Hn(2, 1) * p.y + Hn(2, 2) <= 1e-12) return "the horizon of the homography crosses the shape";
  }
  if (cv::determinant(Hn) <= 0) return "the homography mirrors the shape (its determinant is negative)";
  return "";
}

std::string homography_problem(const cv::Matx33d& H, const cv::Rect2d& from_box, const cv::Rect2d& to_box,
                               const HomographyLimits& limits) {
  if (std::string defect = homography_defect(H, from_box); !defect.empty()) return defect;
  const cv::Matx33d Hn = normalised(H, from_box);
  // The local linear map at p is J = (A - p' (g h)) / w, A the top-left 2x2 of H, (g h) its
  // bottom row's first two entries and p' the image of p: its condition number is how much the
  // map squashes one direction against the other there; det(H) / w³ is its local area scale.
  double anisotropy = 1, smallest = HUGE_VAL, largest = 0;
  for (const cv::Point2d& p : probes_of(from_box)) {
    const double w = Hn(2, 0) * p.x + Hn(2, 1) * p.y + Hn(2, 2);
    const double u = (Hn(0, 0) * p.x + Hn(0, 1) * p.y + Hn(0, 2)) / w,
                 v = (Hn(1, 0) * p.x + Hn(1, 1) * p.y + Hn(1, 2)) / w;
    const cv::Matx22d J((Hn(0, 0) - u * Hn(2, 0)) / w, (Hn(0, 1) - u * Hn(2, 1)) / w, (Hn(1, 0) - v * Hn(2, 0)) / w,
                        (Hn(1, 1) - v * Hn(2, 1)) / w);
    cv::Vec2d sigma;
    cv::SVD::compute(J, sigma, cv::SVD::NO_UV);
    anisotropy = std::max(anisotropy, sigma[1] > 0 ? sigma[0] / sigma[1] : HUGE_VAL);
    const double scale = cv::determinant(Hn) / (w * w * w);
    smallest = std::min(smallest, scale);
    largest = std::max(largest, scale);
  }
  if (anisotropy > limits.max_anisotropy)
    return format("the homography squashes the shape (anisotropy %.3g, limit %.3g)", anisotropy, limits.max_anisotropy);
  if (largest / smallest > limits.max_distortion)
    return format("the homography stretches one side of the shape %.3g times the other (limit %.3g)",
                  largest / smallest, limits.max_distortion);

  double twice_area = 0;  // the mapped box's, by the shoelace formula
  const std::array<cv::Point2d, 5> probes = probes_of(from_box);
  for (std::size_t i = 0; i < 4; ++i) {
    const cv::Vec3d a = Hn * cv::Vec3d(probes[i].x, probes[i].y, 1);
    const cv::Vec3d b = Hn * cv::Vec3d(probes[(i + 1) % 4].x, probes[(i + 1) % 4].y, 1);
    twice_area += a[0] / a[2] * (b[1] / b[2]) - b[0] / b[2] * (a[1] / a[2]);
  }
  const double target = to_box.area(), area = std::abs(twice_area) / 2;
  const double ratio = target > 0 && area > 0 ? std::max(area / target, target / area) : HUGE_VAL;
  if (ratio > limits.max_area_ratio)
    return format("the homography collapses or blows up the shape (area ratio %.3g, limit %.3g)", ratio,
                  limits.max_area_ratio);
  return "";
}

}  // namespace vp::geom
