#pragma once
// The paper's outer-contour test (section III-A): from each edge pixel cast k evenly spread rays;
// the pixel is on the outer contour if at least one ray meets no other edge pixel, inside if every
// ray does. Rays are the digital rays of digital_rays.hpp.
//
// Diagonal gaps: an 8-connected contour has diagonal steps a digital ray can slip through (a ray
// at 45° crosses the line {(i, i)} between (i, i) and (i+1, i+1) without touching either). With
// `close_diagonal_gaps` rays are stopped there too: each diagonal step whose two corner pixels
// are both empty gets a blocker in its lower corner pixel, which makes every contour 4-connected,
// and no 8-connected ray crosses a 4-connected curve. Blockers stop rays but are not edge pixels:
// they are never reported as contour.
#include <opencv2/core.hpp>
#include <vector>

namespace vp::contour {

struct RayCastSettings {
  int rays = 16;
  int max_length = 0;  // pixels; 0 = rays run to the image border
  bool close_diagonal_gaps = true;
};

// What stops rays: the edges (non-zero pixels of an 8-bit map), plus the diagonal-gap blockers
// when asked. 255 / 0.
cv::Mat ray_blockers(const cv::Mat& edges, bool close_diagonal_gaps);

// The edge pixels on the outer contour, in row-major order. One sweep per direction over the edge
// pixels only: O(k · (edge pixels + width + height)) after one pass that lists them.
std::vector<cv::Point> outer_contour_points(const cv::Mat& edges, const RayCastSettings& settings);

// The same as a mask: 255 on the outer contour, 0 elsewhere.
cv::Mat outer_contour(const cv::Mat& edges, const RayCastSettings& settings);

// The same answer by walking every ray pixel by pixel, O(edge pixels · k · length): the oracle
// for tests and the baseline for benchmarks.
cv::Mat outer_contour_naive(const cv::Mat& edges, const RayCastSettings& settings);

}  // namespace vp::contour
