#pragma once
// Edges of a drawing that already is lines: a manual's line art (dark on light) or an edge map
// computed elsewhere (bright on dark). The lines become a one-pixel-wide edge map; each pixel's
// orientation is the principal axis of the line pixels around it (on a line's centre line the
// image gradient vanishes, so it cannot serve as for photos).
#include <opencv2/core.hpp>
#include <vp/vision/edge_map.hpp>

namespace vp::edges {

enum class Polarity { automatic, dark_lines, bright_lines };

struct LineArtSettings {
  Polarity polarity = Polarity::automatic;  // automatic: dark lines when the median level is >= 128
  int threshold = 128;                      // ink: darker (dark lines) or brighter (bright lines) than this
  bool thin = true;                         // Zhang-Suen thinning to one-pixel-wide lines
  int orientation_radius = 3;               // neighbourhood (pixels) whose line pixels give the orientation
};

struct LineArtResult {
  EdgeMap map;
  Polarity polarity = Polarity::dark_lines;  // the one used
};

// `gray` is 8-bit single-channel.
LineArtResult line_art_edges(const cv::Mat& gray, const LineArtSettings& settings);

// The tangent orientation in [0, π) of every non-zero pixel of `lines`, from the principal axis of
// the non-zero pixels within `radius` (a square window); 0 for an isolated pixel. Lines should
// be thinner than the window, so thin them first.
cv::Mat line_orientation(const cv::Mat& lines, int radius);

}  // namespace vp::edges
