#pragma once
// Bringing a contour into a template's frame (paper, Fig. 3 e): turn it about its centre, crop it
// to its bounding box plus a margin and scale it so that the box's longer side fills the target
// size. The turn works on the points, so nothing is ever cut off; the scaled contour is redrawn
// as lines between the points that were 8-neighbours, so it stays connected when it grows.
#include <opencv2/core.hpp>
#include <vp/vision/contour.hpp>

namespace vp::shape {

struct NormalizeSettings {
  int size = 150;  // longer side of the result, margins included (the paper: ~150 coarse, ~400 fine)
  int margin = 4;  // empty pixels around the shape
};

struct Normalized {
  Contour contour;
  // An input point p lands at q = scale · R(rotation) · (p - centre) + origin.
  double rotation = 0;  // radians
  double scale = 1;
  cv::Point2d centre;  // of the input, where the turn happens
  cv::Point2d origin;
};

// Throws vp::Error for an empty contour.
Normalized normalize_contour(const Contour& contour, cv::Point2d centre, double rotation,
                             const NormalizeSettings& settings);

// Mean distance from each point of `query` to the nearest point of `reference`, both drawn in the
// same frame (a chamfer cost; lower is more alike).
double chamfer_cost(const Contour& query, const Contour& reference);

struct TemplateFit {
  Normalized normalized;
  double cost_theta = 0, cost_theta_pi = 0;  // chamfer costs against the normalised template
  bool half_turn = false;                    // theta + pi won
};

// Turns `contour` (its direction `angle` about `centre`) onto the direction `template_angle` of
// `reference` (normalised as it stands), trying the turn theta and theta + pi: an axis fit knows
// its line but may have its sense wrong, and the template's shape settles it.
TemplateFit normalize_to_template(const Contour& contour, cv::Point2d centre, double angle, const Contour& reference,
                                  double template_angle, const NormalizeSettings& settings);

}  // namespace vp::shape
