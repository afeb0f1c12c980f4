#include "normalize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <vp/error.hpp>

namespace vp::shape {

namespace {

constexpr int kShift = 4;  // cv::line's fractional bits: endpoints at 1/16 pixel
constexpr double kOne = 1 << kShift;

cv::Point fixed_point(cv::Point2d p) { return {cvRound(p.x * kOne), cvRound(p.y * kOne)}; }

}  // namespace

Normalized normalize_contour(const Contour& contour, cv::Point2d centre, double rotation, const NormalizeSettings& s) {
  if (contour.points.empty()) throw Error("the contour is empty: nothing to normalise");
  if (std::string problem = contour_problem(contour); !problem.empty()) throw Error(problem);
  Normalized out;
  out.rotation = rotation;
  out.centre = centre;
  const double c = std::cos(rotation), sn = std::sin(rotation);
  std::vector<cv::Point2d> turned(contour.points.size());
  cv::Point2d low(std::numeric_limits<double>::max(), std::numeric_limits<double>::max()), high = -low;
  for (std::size_t i = 0; i < contour.points.size(); ++i) {
    const double dx = contour.points[i].x - centre.x, dy = contour.points[i].y - centre.y;
    turned[i] = {c * dx - sn * dy, sn * dx + c * dy};
    low = {std::min(low.x, turned[i].x), std::min(low.y, turned[i].y)};
    high = {std::max(high.x, turned[i].x), std::max(high.y, turned[i].y)};
  }
  const double extent = std::max(high.x - low.x, high.y - low.y);
  const int inner = s.size - 1 - 2 * s.margin;
  out.scale = extent > 0 ? inner / extent : 1.0;
  out.origin = cv::Point2d(s.margin, s.margin) - low * out.scale;
  // ceil(extent · inner / extent) can round up past `inner`: clamp, so the result never exceeds `size`.
  auto side = [&](double length) {
    return std::min(inner, static_cast<int>(std::ceil(length * out.scale - 1e-9))) + 2 * s.margin + 1;
  };
  const cv::Size size(side(high.x - low.x), side(high.y - low.y));

  // Index + 1 of each input point over their bounding box, to find their 8-neighbours.
  const cv::Rect bounds = cv::boundingRect(contour.points);
  cv::Mat index = cv::Mat::zeros(bounds.size(), CV_32S);
  for (std::size_t i = 0; i < contour.points.size(); ++i)
    index.at<int>(contour.points[i] - bounds.tl()) = static_cast<int>(i) + 1;
  cv::Mat mask = cv::Mat::zeros(size, CV_8U), angle = cv::Mat::zeros(size, CV_32F);
  auto target = [&](std::size_t i) { return fixed_point(turned[i] * out.scale + out.origin); };
  const cv::Point forward[] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};  // each neighbour pair once
  for (std::size_t i = 0; i < contour.points.size(); ++i) {
    const cv::Point from = target(i);
    const float turned_angle = vision::fold_orientation(contour.orientations[i] + static_cast<float>(rotation));
    bool joined = false;
    for (const cv::Point& step : forward) {
      const cv::Point q = contour.points[i] + step;
      if (!bounds.contains(q) || index.at<int>(q - bounds.tl()) == 0) continue;
      const cv::Point to = target(static_cast<std::size_t>(index.at<int>(q - bounds.tl()) - 1));
      cv::line(mask, from, to, 255, 1, cv::LINE_8, kShift);
      cv::line(angle, from, to, turned_angle, 1, cv::LINE_8, kShift);
      joined = true;
    }
    if (!joined) {  // an isolated point, or the last of a run: draw it alone
      cv::line(mask, from, from, 255, 1, cv::LINE_8, kShift);
      cv::line(angle, from, from, turned_angle, 1, cv::LINE_8, kShift);
    }
  }

  Contour& result = out.contour;
  result.size = size;
  cv::findNonZero(mask, result.points);
  result.orientations.reserve(result.points.size());
  for (const cv::Point& p : result.points) result.orientations.push_back(angle.at<float>(p));
  return out;
}

TemplateFit normalize_to_template(const Contour& contour, cv::Point2d centre, double angle, const Contour& reference,
                                  double template_angle, const NormalizeSettings& settings) {
  const Contour target = normalize_contour(reference, cv::Point2d(0, 0), 0, settings).contour;
  TemplateFit fit;
  fit.normalized = normalize_contour(contour, centre, template_angle - angle, settings);
  Normalized other = normalize_contour(contour, centre, template_angle - angle + std::numbers::pi, settings);
  fit.cost_theta = chamfer_cost(fit.normalized.contour, target);
  fit.cost_theta_pi = chamfer_cost(other.contour, target);
  if (fit.cost_theta_pi < fit.cost_theta) fit.normalized = std::move(other), fit.half_turn = true;
  return fit;
}

double chamfer_cost(const Contour& query, const Contour& reference) {
  if (query.points.empty() || reference.points.empty()) return std::numeric_limits<double>::infinity();
  const cv::Size size(std::max(query.size.width, reference.size.width),
                      std::max(query.size.height, reference.size.height));
  cv::Mat background(size, CV_8U, cv::Scalar(255));
  for (const cv::Point& p : reference.points) background.at<uchar>(p) = 0;
  cv::Mat distance;
  cv::distanceTransform(background, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  double sum = 0;
  for (const cv::Point& p : query.points) sum += distance.at<float>(p);
  return sum / static_cast<double>(query.points.size());
}

}  // namespace vp::shape
