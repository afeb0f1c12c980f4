#pragma once
// The discrete rays of the paper's contour test, defined so that a fast sweep can be exact.
//
// Direction j of k points at angle 2πj/k (image coordinates, y down). Its major axis is the one it
// moves along fastest (y on ties); its lines change by `slope` (|slope| <= 1) along the minor axis
// per unit along the major one, and the ray walks them in the sense of `step`. The digital lines of a direction are {
// (m, c + offset[m]) } for every integer c, with offset[m] = floor(m·slope + 1/2): for each major coordinate m they
// take each minor coordinate exactly once, so they tile the image. The ray from a pixel is the rest of the line through
// it, in the direction's sense, up to `max_steps` steps (the maximum length in pixels, divided by the step length
// sqrt(1 + slope²)). Lines shared by all the pixels on them are what lets one sweep answer for every pixel. With an
// even k, ray j + k/2 is ray j with the opposite step, on exactly the same lines.
#include <climits>
#include <vector>

namespace vp::contour {

struct RayDirection {
  bool y_major = true;  // steps along y (else along x)
  int step = 1;         // +1 or -1 along the major axis
  double slope = 0;     // d(minor)/d(major) of its lines
  int max_steps = INT_MAX;
};

// `max_length` in pixels; 0 = rays run to the image border.
std::vector<RayDirection> ray_directions(int rays, int max_length);

// offset[m] for m in [0, extent).
std::vector<int> line_offsets(int extent, double slope);

}  // namespace vp::contour
