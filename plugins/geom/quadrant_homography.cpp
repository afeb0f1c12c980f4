#include "quadrant_homography.hpp"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <vp/error.hpp>

#include "principal_axis.hpp"

namespace vp::geom {

namespace {

// Centre onto centre, axis onto axis (turned by `extra_turn`), spread onto spread.
cv::Matx33d similarity(const QuadrantShape& from, const QuadrantShape& to, double extra_turn) {
  const double s = from.spread > 0 ? to.spread / from.spread : 1, turn = to.angle - from.angle + extra_turn;
  const double a = s * std::cos(turn), b = s * std::sin(turn);
  const cv::Point2d c = from.centre, t = to.centre;
  return {a, -b, t.x - (a * c.x - b * c.y), b, a, t.y - (b * c.x + a * c.y), 0, 0, 1};
}

// Mean distance from the query's points through H to the template's outline (its distance
// transform), capped per point: which of two candidate maps lays the query on the template.
double mean_distance(const QuadrantShape& to, const cv::Matx33d& H, const std::vector<cv::Point>& points) {
  const double cap = 0.25 * std::max(to.size.width, to.size.height);
  double sum = 0;
  for (const cv::Point& p : points) {
    const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1);
    const cv::Point at(cvRound(q[0] / q[2]), cvRound(q[1] / q[2]));
    const bool inside = q[2] > 0 && cv::Rect({0, 0}, to.distance.size()).contains(at);
    sum += inside ? std::min<double>(to.distance.at<float>(at), cap) : cap;
  }
  return points.empty() ? cap : sum / static_cast<double>(points.size());
}

}  // namespace

QuadrantShape prepare_quadrant_shape(const Contour& contour, const CornerSettings& settings, bool as_target) {
  QuadrantShape s;
  s.points = contour.points;
  s.size = contour.size;
  const shape::PrincipalAxis axis = shape::fit_principal_axis(contour.points);
  s.centre = axis.centre;
  s.angle = axis.angle;
  double sum = 0;
  for (const cv::Point& p : contour.points) {
    const cv::Point2d d = cv::Point2d(p) - axis.centre;
    sum += d.dot(d);
  }
  s.spread = std::sqrt(sum / static_cast<double>(contour.points.size()));
  s.box = cv::Rect2d(cv::boundingRect(contour.points));
  s.quadrants = quadrant_points(contour_corners(contour, settings), s.centre, s.angle);
  if (s.quadrants.problem.empty()) {
    snap_to_extremes(s.quadrants, contour.points, s.centre, settings.snap_radius);
    if (std::string problem = four_points_problem(s.quadrants.points); !problem.empty()) {
      s.quadrants.problem = "after snapping: " + problem;
    }
  }
  if (as_target) {
    cv::Mat outline(contour.size, CV_8U, cv::Scalar(255));
    for (const cv::Point& p : contour.points) outline.at<std::uint8_t>(p) = 0;
    cv::distanceTransform(outline, s.distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  }
  return s;
}

Homography quadrant_homography(const QuadrantShape& f, const QuadrantShape& t, const HomographyLimits& limits) {
  if (t.distance.empty()) throw Error("quadrant_homography: the template side was not prepared as a target");
  Homography h;
  h.from_size = f.size;
  h.to_size = t.size;
  // An axis is known up to a half turn (the third moment's sense is a guess for shapes nearly
  // symmetric along it): the quadrants pair up as fitted, or a half turn apart when that lays the
  // query clearly closer onto the template (four points map exactly either way, so a bare
  // quadrilateral cannot tell the two apart: it keeps the fitted senses).
  auto turned_is_better = [&](double as_fitted, double turned) { return turned < 0.5 * as_fitted; };
  auto fall_back = [&](std::string why) {
    const cv::Matx33d as_fitted = similarity(f, t, 0), turned = similarity(f, t, CV_PI);
    h.H = turned_is_better(mean_distance(t, as_fitted, f.points), mean_distance(t, turned, f.points)) ? turned
                                                                                                      : as_fitted;
    h.method = "similarity";
    h.fallback = std::move(why);
    return h;
  };
  if (!f.quadrants.problem.empty()) return fall_back("query: " + f.quadrants.problem);
  if (!t.quadrants.problem.empty()) return fall_back("template: " + t.quadrants.problem);
  std::string problem;
  std::array<double, 2> distance{};
  std::array<cv::Matx33d, 2> candidates;
  for (std::size_t shift = 0; shift < 2; ++shift) {  // the quadrants as fitted, then a half turn apart
    std::array<cv::Point2f, 4> target;
    for (std::size_t k = 0; k < 4; ++k) target[k] = t.quadrants.points[(k + 2 * shift) % 4];
    candidates[shift] = cv::getPerspectiveTransform(f.quadrants.points.data(), target.data());
    const std::string why = homography_problem(candidates[shift], f.box, t.box, limits);
    if (!why.empty() && problem.empty()) problem = why;
    distance[shift] =
        why.empty() ? mean_distance(t, candidates[shift], f.points) : std::numeric_limits<double>::infinity();
  }
  if (std::isinf(distance[0]) && std::isinf(distance[1])) return fall_back(problem);
  h.H = turned_is_better(distance[0], distance[1]) ? candidates[1] : candidates[0];
  h.method = "quadrant corners";
  h.matches = h.inliers = 4;
  return h;
}

Homography quadrant_homography(const Contour& from, const Contour& to, const QuadrantSettings& settings) {
  return quadrant_homography(prepare_quadrant_shape(from, settings.corners, false),
                             prepare_quadrant_shape(to, settings.corners, true), settings.limits);
}

}  // namespace vp::geom
