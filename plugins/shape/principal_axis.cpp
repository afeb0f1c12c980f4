#include "principal_axis.hpp"

#include <cmath>
#include <numbers>
#include <vp/error.hpp>

namespace vp::shape {

PrincipalAxis fit_principal_axis(const std::vector<cv::Point>& points) {
  if (points.size() < 2)
    throw Error("cannot fit an orientation to " + std::to_string(points.size()) + " contour point(s)");
  PrincipalAxis axis;
  const double n = static_cast<double>(points.size());
  for (const cv::Point& p : points) axis.centre += cv::Point2d(p.x, p.y);
  axis.centre /= n;
  double xx = 0, yy = 0, xy = 0;
  for (const cv::Point& p : points) {
    const double dx = p.x - axis.centre.x, dy = p.y - axis.centre.y;
    xx += dx * dx, yy += dy * dy, xy += dx * dy;
  }
  xx /= n, yy /= n, xy /= n;
  double angle = 0.5 * std::atan2(2 * xy, xx - yy);
  const double spread = std::sqrt((xx - yy) * (xx - yy) + 4 * xy * xy);
  const double major = 0.5 * (xx + yy + spread), minor = 0.5 * (xx + yy - spread);
  axis.elongation = minor > 0 ? std::sqrt(major / minor) : INFINITY;

  double skew = 0;
  const double ux = std::cos(angle), uy = std::sin(angle);
  for (const cv::Point& p : points) {
    const double t = (p.x - axis.centre.x) * ux + (p.y - axis.centre.y) * uy;
    skew += t * t * t;
  }
  skew /= n;
  if (skew < 0) angle += std::numbers::pi;
  if (angle < 0) angle += 2 * std::numbers::pi;
  axis.angle = angle;
  // Relative thresholds: a symmetric shape's skew is rounding noise against major^1.5.
  axis.ambiguous = major == 0 || axis.elongation < 1.05 || std::abs(skew) < 1e-3 * std::pow(major, 1.5);
  return axis;
}

}  // namespace vp::shape
