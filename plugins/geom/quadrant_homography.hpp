#pragma once
// The homography that turns a query contour towards a template's view (paper 000, section III-B):
// from the four quadrant corner pairs, or, when those or their H are degenerate, the similarity
// that aligns the two shapes' centres, axes and sizes.
#include <opencv2/core.hpp>
#include <vp/vision/contour.hpp>
#include <vp/vision/homography.hpp>

#include "homography_checks.hpp"
#include "quadrant_points.hpp"

namespace vp::geom {

struct QuadrantSettings {
  CornerSettings corners;
  HomographyLimits limits;
};

// One side of quadrant_homography prepared once, so that a shape matched against many (a template
// against every query, a query view against every candidate) is analysed once: its centre, axis,
// spread and box, its four quadrant points (or why there are none) and, for a shape mapped onto,
// its outline's distance transform.
struct QuadrantShape {
  std::vector<cv::Point> points;  // the outline
  cv::Size size;
  cv::Point2d centre;
  double angle = 0, spread = 0;  // axis; RMS distance of the points from the centre
  cv::Rect2d box;
  QuadrantPoints quadrants;  // snapped to the outline's extremes; quadrants.problem if unusable
  cv::Mat distance;          // CV_32F distance to the outline, when prepared as a target
};

// Throws vp::Error for a contour of fewer than 2 points.
QuadrantShape prepare_quadrant_shape(const Contour& contour, const CornerSettings& settings, bool as_target);

// H from `from`'s pixels onto `to`'s (prepared as a target). method "quadrant corners", or
// "similarity" with `fallback` naming why the corners' H was not used.
Homography quadrant_homography(const QuadrantShape& from, const QuadrantShape& to, const HomographyLimits& limits);

// The same from the contours, each prepared on the way.
Homography quadrant_homography(const Contour& from, const Contour& to, const QuadrantSettings& settings);

}  // namespace vp::geom
