#pragma once
// A shape's centre and principal orientation from the moments of its contour points (paper,
// Fig. 3 d). The axis alone is only defined up to a half turn; the third moment along it picks a
// sense (the axis points to the side with the longer tail), so the angle is a direction in [0, 2π)
// that follows the shape when it turns.
#include <opencv2/core.hpp>
#include <vector>

namespace vp::shape {

struct PrincipalAxis {
  cv::Point2d centre;
  double angle = 0;        // radians in [0, 2π), image coordinates (x right, y down)
  double elongation = 1;   // sqrt(major / minor second moment); 1 for a circle, large for a bar
  bool ambiguous = false;  // no dominant axis (elongation ~ 1) or no skew: the angle is arbitrary
};

// Throws vp::Error for fewer than 2 points.
PrincipalAxis fit_principal_axis(const std::vector<cv::Point>& points);

}  // namespace vp::shape
