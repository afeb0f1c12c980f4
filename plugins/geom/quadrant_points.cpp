#include "quadrant_points.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace vp::geom {

std::vector<cv::Point2f> contour_corners(const Contour& contour, const CornerSettings& settings) {
  std::vector<cv::Point2f> corners;
  if (contour.points.empty() || contour.size.empty()) return corners;
  // Drawn into its bounding box only (with room for the corner filter's window): the response is
  // zero away from the line, and an object is often small in its image.
  const int margin = 4;
  const cv::Rect box =
      (cv::boundingRect(contour.points) + cv::Size(2 * margin, 2 * margin)) - cv::Point(margin, margin);
  cv::Mat drawn = cv::Mat::zeros(box.size(), CV_8U);
  for (const cv::Point& p : contour.points) drawn.at<std::uint8_t>(p - box.tl()) = 255;
  cv::goodFeaturesToTrack(drawn, corners, settings.max_corners, settings.quality, settings.min_distance);
  for (cv::Point2f& c : corners) c += cv::Point2f(box.tl());
  return corners;
}

QuadrantPoints quadrant_points(const std::vector<cv::Point2f>& corners, cv::Point2d centre, double axis_angle) {
  QuadrantPoints out;
  const cv::Point2d along(std::cos(axis_angle), std::sin(axis_angle)), across(-along.y, along.x);
  std::array<double, 4> farthest{-1, -1, -1, -1};
  for (const cv::Point2f& c : corners) {
    const cv::Point2d d = cv::Point2d(c) - centre;
    const double u = d.dot(along), v = d.dot(across);
    const int k = u >= 0 ? (v >= 0 ? 0 : 3) : (v >= 0 ? 1 : 2);
    const double r = std::hypot(u, v);
    if (r > farthest[static_cast<std::size_t>(k)]) {
      farthest[static_cast<std::size_t>(k)] = r;
      out.points[static_cast<std::size_t>(k)] = c;
    }
  }
  for (int k = 0; k < 4; ++k) {
    if (farthest[static_cast<std::size_t>(k)] < 0) {
      out.problem = "quadrant " + std::to_string(k) + " of the shape has no corner";
      return out;
    }
  }
  out.problem = four_points_problem(out.points);
  return out;
}

std::string four_points_problem(const std::array<cv::Point2f, 4>& points) {
  // No three (nearly) on a line: each triangle at least 1 % of the square on the longest
  // distance between them.
  double spread = 0;
  for (const cv::Point2f& a : points) {
    for (const cv::Point2f& b : points) spread = std::max(spread, cv::norm(a - b));
  }
  if (spread < 2) return "the four corner points are repeated (all within 2 px)";
  for (int skip = 0; skip < 4; ++skip) {
    cv::Point2f tri[3];
    for (int i = 0, n = 0; i < 4; ++i) {
      if (i != skip) tri[n++] = points[static_cast<std::size_t>(i)];
    }
    const double twice_area = std::abs((tri[1] - tri[0]).cross(tri[2] - tri[0]));
    if (twice_area < 0.02 * spread * spread)
      return "three of the four corner points are (nearly) collinear or repeated";
  }
  return "";
}

void snap_to_extremes(QuadrantPoints& q, const std::vector<cv::Point>& outline, cv::Point2d centre, double radius) {
  for (cv::Point2f& point : q.points) {
    const cv::Point2d start(point);
    double farthest = cv::norm(start - centre);
    for (const cv::Point& p : outline) {
      const cv::Point2d candidate(p);
      if (cv::norm(candidate - start) > radius) continue;
      if (const double r = cv::norm(candidate - centre); r > farthest) {
        farthest = r;
        point = cv::Point2f(candidate);
      }
    }
  }
}

}  // namespace vp::geom
