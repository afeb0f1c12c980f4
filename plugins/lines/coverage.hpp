#pragma once
// How much of an edge map a set of segments explains: the measure lines.Fit reports and the
// benchmark compares fitters by.
#include <opencv2/core.hpp>
#include <vector>
#include <vp/vision/line_set.hpp>

namespace vp::lines {

// The share of the edge pixels (nonzero in `edges`, CV_8UC1) whose centre lies within `radius`
// px (Euclidean) of a pixel of the segments' rasterisation (cv::line, thickness 1, LINE_8, end
// points to 1/16 px): a distance transform of the drawn segments. For radius 1 that is the pixel
// itself or one of its 4-neighbours. 1 when there are no edge pixels.
double covered_fraction(const cv::Mat& edges, const std::vector<LineSegment>& segments, double radius = 1.0);

}  // namespace vp::lines
