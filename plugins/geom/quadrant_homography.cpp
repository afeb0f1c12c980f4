#include "quadrant_homography.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "principal_axis.hpp"

namespace vp::geom {

namespace {

struct ShapeFrame {
  shape::PrincipalAxis axis;
  double spread = 0;  // RMS distance of the points from the centre
  cv::Rect2d box;
};

ShapeFrame frame_of(const Contour& c) {
  ShapeFrame f;
  f.axis = shape::fit_principal_axis(c.points);
  double sum = 0;
  for (const cv::Point& p : c.points) {
    const cv::Point2d d = cv::Point2d(p) - f.axis.centre;
    sum += d.dot(d);
  }
  f.spread = std::sqrt(sum / static_cast<double>(c.points.size()));
  f.box = cv::Rect2d(cv::boundingRect(c.points));
  return f;
}

// Centre onto centre, axis onto axis, spread onto spread.
cv::Matx33d similarity(const ShapeFrame& from, const ShapeFrame& to) {
  const double s = from.spread > 0 ? to.spread / from.spread : 1, turn = to.axis.angle - from.axis.angle;
  const double a = s * std::cos(turn), b = s * std::sin(turn);
  const cv::Point2d c = from.axis.centre, t = to.axis.centre;
  return {a, -b, t.x - (a * c.x - b * c.y), b, a, t.y - (b * c.x + a * c.y), 0, 0, 1};
}

}  // namespace

Homography quadrant_homography(const Contour& from, const Contour& to, const QuadrantSettings& settings) {
  const ShapeFrame f = frame_of(from), t = frame_of(to);
  Homography h;
  h.from_size = from.size;
  h.to_size = to.size;
  auto fall_back = [&](std::string why) {
    h.H = similarity(f, t);
    h.method = "similarity";
    h.fallback = std::move(why);
    return h;
  };
  QuadrantPoints fq = quadrant_points(contour_corners(from, settings.corners), f.axis.centre, f.axis.angle);
  if (!fq.problem.empty()) return fall_back("query: " + fq.problem);
  QuadrantPoints tq = quadrant_points(contour_corners(to, settings.corners), t.axis.centre, t.axis.angle);
  if (!tq.problem.empty()) return fall_back("template: " + tq.problem);
  snap_to_extremes(fq, from.points, f.axis.centre, settings.corners.snap_radius);
  snap_to_extremes(tq, to.points, t.axis.centre, settings.corners.snap_radius);
  const cv::Matx33d H = cv::getPerspectiveTransform(fq.points.data(), tq.points.data());
  if (std::string problem = homography_problem(H, f.box, t.box, settings.limits); !problem.empty())
    return fall_back(problem);
  h.H = H;
  h.method = "quadrant corners";
  h.matches = h.inliers = 4;
  return h;
}

}  // namespace vp::geom
