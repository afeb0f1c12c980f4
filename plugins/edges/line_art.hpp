#pragma once
// Edges of a drawing that already is lines: a manual's line art (dark on light) or an edge map
// computed elsewhere (bright on dark). The lines become a one-pixel-wide edge map; orientations
// come from the structure tensor of the line mask, which is defined on a line's centre too
// (where the plain gradient of a symmetric line vanishes).
#include <opencv2/core.hpp>
#include <vp/vision/edge_map.hpp>

namespace vp::edges {

enum class Polarity { automatic, dark_lines, bright_lines };

struct LineArtSettings {
  Polarity polarity = Polarity::automatic;  // automatic: dark lines when the median level is >= 128
  int threshold = 128;                      // ink: darker (dark lines) or brighter (bright lines) than this
  bool thin = true;                         // Zhang-Suen thinning to one-pixel-wide lines
  double orientation_sigma = 2.0;           // structure-tensor window; use more than half the line width
};

struct LineArtResult {
  EdgeMap map;
  Polarity polarity = Polarity::dark_lines;  // the one used
};

// `gray` is 8-bit single-channel.
LineArtResult line_art_edges(const cv::Mat& gray, const LineArtSettings& settings);

// The tangent orientation in [0, π) of every nonzero pixel of `edges`, from the structure tensor
// of `mask` (nonzero = line) smoothed with a Gaussian of standard deviation `sigma`.
cv::Mat structure_tensor_orientation(const cv::Mat& mask, const cv::Mat& edges, double sigma);

}  // namespace vp::edges
