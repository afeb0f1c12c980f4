#include "homography_checks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace vp::geom {

namespace {

std::array<cv::Point2d, 4> corners_of(const cv::Rect2d& box) {
  return {box.tl(), cv::Point2d(box.x + box.width, box.y), box.br(), cv::Point2d(box.x, box.y + box.height)};
}

std::string format(const char* pattern, double value, double limit) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, value, limit);
  return text;
}

}  // namespace

std::string homography_defect(const cv::Matx33d& H, const cv::Rect2d& from_box) {
  for (double v : H.val) {
    if (!std::isfinite(v)) return "the homography is not finite";
  }
  // w must keep one sign over the region (the horizon does not cross it); H and -H are the same
  // map, so w > 0 is taken as the orientation and the determinant is read with it.
  const auto w_at = [&](cv::Point2d p) { return H(2, 0) * p.x + H(2, 1) * p.y + H(2, 2); };
  const std::array<cv::Point2d, 4> corners = corners_of(from_box);
  const double sense =
      w_at(cv::Point2d(from_box.x + from_box.width / 2, from_box.y + from_box.height / 2)) < 0 ? -1 : 1;
  for (const cv::Point2d& p : corners) {
    if (sense * w_at(p) <= 1e-12) return "the horizon of the homography crosses the shape";
  }
  const cv::Matx33d Hs = H * sense;
  if (Hs(0, 0) * Hs(1, 1) - Hs(0, 1) * Hs(1, 0) <= 0 || cv::determinant(Hs) <= 0) {
    return "the homography mirrors the shape (negative determinant of its affine part)";
  }
  return "";
}

std::string homography_problem(const cv::Matx33d& H, const cv::Rect2d& from_box, const cv::Rect2d& to_box,
                               const HomographyLimits& limits) {
  if (std::string defect = homography_defect(H, from_box); !defect.empty()) return defect;
  const cv::Matx33d Hn = H * (1.0 / H(2, 2));
  const cv::Matx22d affine(Hn(0, 0), Hn(0, 1), Hn(1, 0), Hn(1, 1));
  cv::Vec2d sigma;
  cv::SVD::compute(affine, sigma, cv::SVD::NO_UV);
  const double anisotropy = sigma[1] > 0 ? sigma[0] / sigma[1] : HUGE_VAL;
  if (anisotropy > limits.max_anisotropy)
    return format("the homography squashes the shape (anisotropy %.3g, limit %.3g)", anisotropy, limits.max_anisotropy);

  // The local area scale of a homography at p is det(H) / w(p)^3.
  double smallest = HUGE_VAL, largest = 0;
  for (const cv::Point2d& p : corners_of(from_box)) {
    const double w = Hn(2, 0) * p.x + Hn(2, 1) * p.y + Hn(2, 2);
    const double scale = cv::determinant(Hn) / (w * w * w);
    smallest = std::min(smallest, scale);
    largest = std::max(largest, scale);
  }
  if (largest / smallest > limits.max_distortion)
    return format("the homography stretches one side of the shape %.3g times the other (limit %.3g)",
                  largest / smallest, limits.max_distortion);

  double twice_area = 0;  // the mapped box's, by the shoelace formula
  const std::array<cv::Point2d, 4> corners = corners_of(from_box);
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const cv::Vec3d a = Hn * cv::Vec3d(corners[i].x, corners[i].y, 1);
    const cv::Vec3d b = Hn * cv::Vec3d(corners[(i + 1) % 4].x, corners[(i + 1) % 4].y, 1);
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
