#pragma once
// Straight line segments fitted to an edge map, for lines.Fit and for the chamfer matcher's
// templates and queries. Edge pixels are walked into 8-connected chains (chains.hpp); each chain
// is split Douglas–Peucker style until every pixel of a piece lies within `tolerance` of the
// piece's least-squares segment (or of the chord between its end pixels); collinear pieces whose
// facing ends are at most `max_gap` missing pixels apart are merged when one segment still fits
// all their pixels (merge_pieces.hpp); segments shorter than `min_length` are dropped.
// O(edge pixels) for small max_gap; deterministic. Buffers are kept per thread between calls.
#include <opencv2/core.hpp>
#include <string>
#include <vector>
#include <vp/vision/line_set.hpp>

namespace vp::lines {

// Finite and >= 0, as lines.Fit declares them.
struct FitSettings {
  double min_length = 5.0;  // px, end point to end point: shorter segments are dropped (after merging)
  double max_gap = 2.0;     // missing pixels bridged between collinear pieces (Chebyshev distance of facing ends - 1)
  double tolerance = 1.0;   // px: the largest distance of any supporting pixel's centre from its segment
};

// The segments of `edges` (CV_8UC1; any nonzero pixel is an edge pixel), longest first (ties by
// end points), deterministic. Every segment's supporting pixels lie within `tolerance` of it; its
// end points are its two extreme supporting pixels projected onto the least-squares line of all
// of them (or those pixel centres themselves when the projected segment would break the
// tolerance). Throws vp::Error for a wrong image type.
std::vector<vp::LineSegment> fit_lines(const cv::Mat& edges, const FitSettings& s);

}  // namespace vp::lines
