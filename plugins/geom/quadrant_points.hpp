#pragma once
// The match points of paper 000's homography (section III-B, Fig. 4): Shi-Tomasi corners of a
// contour, and in each quadrant of the frame set by the shape's centre and principal axis the
// corner farthest from the centre.
#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>
#include <vp/vision/contour.hpp>

namespace vp::geom {

struct CornerSettings {
  int max_corners = 64;
  double quality = 0.05;    // of the strongest corner's response (cv::goodFeaturesToTrack)
  double min_distance = 5;  // pixels between corners
  double snap_radius = 15;  // pixels: a chosen corner moves to the farthest outline pixel this close
};

// Shi-Tomasi corners of the contour's pixels drawn as a thin line.
std::vector<cv::Point2f> contour_corners(const Contour& contour, const CornerSettings& settings);

struct QuadrantPoints {
  // Quadrant k in the shape's frame (u along the axis, v across it): 0 (+u, +v), 1 (-u, +v),
  // 2 (-u, -v), 3 (+u, -v); the same order on both shapes, so point k matches point k.
  std::array<cv::Point2f, 4> points;
  std::string problem;  // why there are no usable four (an empty quadrant, repeated or collinear points), or ""
};

QuadrantPoints quadrant_points(const std::vector<cv::Point2f>& corners, cv::Point2d centre, double axis_angle);

// Why four match points give no homography (repeated, or three nearly on a line), or "".
std::string four_points_problem(const std::array<cv::Point2f, 4>& points);

// Each point moved to the outline pixel farthest from the centre within `radius` of it: a vertex
// is the outline's local extreme, while Shi-Tomasi's response on a thin line peaks a pixel or two
// inside it, by an amount that depends on the angle (so differently in the two views).
void snap_to_extremes(QuadrantPoints& q, const std::vector<cv::Point>& outline, cv::Point2d centre, double radius);

}  // namespace vp::geom
