#include "quadrant_homography.hpp"

#include <cmath>
#include <limits>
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

// Centre onto centre, axis onto axis (turned by `extra_turn`), spread onto spread.
cv::Matx33d similarity(const ShapeFrame& from, const ShapeFrame& to, double extra_turn) {
  const double s = from.spread > 0 ? to.spread / from.spread : 1, turn = to.axis.angle - from.axis.angle + extra_turn;
  const double a = s * std::cos(turn), b = s * std::sin(turn);
  const cv::Point2d c = from.axis.centre, t = to.axis.centre;
  return {a, -b, t.x - (a * c.x - b * c.y), b, a, t.y - (b * c.x + a * c.y), 0, 0, 1};
}

// Mean distance from the query's points through H to the template's outline (its distance
// transform), capped per point: which of two candidate maps lays the query on the template.
class OutlineDistance {
 public:
  explicit OutlineDistance(const Contour& to) {
    cv::Mat outline(to.size, CV_8U, cv::Scalar(255));
    for (const cv::Point& p : to.points) outline.at<std::uint8_t>(p) = 0;
    cv::distanceTransform(outline, distance_, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    cap_ = 0.25 * std::max(to.size.width, to.size.height);
  }
  [[nodiscard]] double mean(const cv::Matx33d& H, const std::vector<cv::Point>& points) const {
    double sum = 0;
    for (const cv::Point& p : points) {
      const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1);
      const cv::Point at(cvRound(q[0] / q[2]), cvRound(q[1] / q[2]));
      const bool inside = q[2] > 0 && cv::Rect({0, 0}, distance_.size()).contains(at);
      sum += inside ? std::min<double>(distance_.at<float>(at), cap_) : cap_;
    }
    return points.empty() ? cap_ : sum / static_cast<double>(points.size());
  }

 private:
  cv::Mat distance_;
  double cap_ = 0;
};

}  // namespace

Homography quadrant_homography(const Contour& from, const Contour& to, const QuadrantSettings& settings) {
  const ShapeFrame f = frame_of(from), t = frame_of(to);
  const OutlineDistance distance(to);
  Homography h;
  h.from_size = from.size;
  h.to_size = to.size;
  // An axis is known up to a half turn (the third moment's sense is a guess for shapes nearly
  // symmetric along it): the quadrants pair up as fitted, or a half turn apart when that lays the
  // query clearly closer onto the template (four points map exactly either way, so a bare
  // quadrilateral cannot tell the two apart: it keeps the fitted senses).
  auto turned_is_better = [&](double as_fitted, double turned) { return turned < 0.5 * as_fitted; };
  auto fall_back = [&](std::string why) {
    const cv::Matx33d as_fitted = similarity(f, t, 0), turned = similarity(f, t, CV_PI);
    h.H = turned_is_better(distance.mean(as_fitted, from.points), distance.mean(turned, from.points)) ? turned
                                                                                                      : as_fitted;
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
  for (const auto& [q, whose] : {std::pair{&fq, "query"}, std::pair{&tq, "template"}}) {
    if (std::string problem = four_points_problem(q->points); !problem.empty())
      return fall_back(std::string(whose) + ", after snapping: " + problem);
  }
  std::string problem;
  std::array<double, 2> mean_distance{};
  std::array<cv::Matx33d, 2> candidates;
  for (std::size_t shift = 0; shift < 2; ++shift) {  // the quadrants as fitted, then a half turn apart
    std::array<cv::Point2f, 4> target;
    for (std::size_t k = 0; k < 4; ++k) target[k] = tq.points[(k + 2 * shift) % 4];
    candidates[shift] = cv::getPerspectiveTransform(fq.points.data(), target.data());
    const std::string why = homography_problem(candidates[shift], f.box, t.box, settings.limits);
    if (!why.empty() && problem.empty()) problem = why;
    mean_distance[shift] =
        why.empty() ? distance.mean(candidates[shift], from.points) : std::numeric_limits<double>::infinity();
  }
  if (std::isinf(mean_distance[0]) && std::isinf(mean_distance[1])) return fall_back(problem);
  h.H = turned_is_better(mean_distance[0], mean_distance[1]) ? candidates[1] : candidates[0];
  h.method = "quadrant corners";
  h.matches = h.inliers = 4;
  return h;
}

}  // namespace vp::geom
