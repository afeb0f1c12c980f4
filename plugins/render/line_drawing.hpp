#pragma once
// A manual-style line drawing of a rendered view: black lines on white where the surface's outline
// is (surface against background), where the seen normal turns by more than a crease angle, and
// where the depth jumps (one surface in front of another).
#include <opencv2/core.hpp>

#include "offscreen_renderer.hpp"

namespace vp::render {

struct LineStyle {
  double crease_degrees = 30;  // a normal turning more than this between neighbouring pixels is a line
  double depth_jump = 0.02;    // a depth step larger than this fraction of the nearer depth is a line
  int line_width = 2;          // pixels
};

// CV_8U: 0 on the lines, 255 elsewhere.
cv::Mat line_drawing(const RenderedView& view, const LineStyle& style);

}  // namespace vp::render
