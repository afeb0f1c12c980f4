#pragma once
// A photo-like image of a shaded view: the part over a background (plain, or cluttered with random
// shapes and a lighting gradient, out of focus), with sensor noise. Deterministic for a seed.
#include <cstdint>
#include <opencv2/core.hpp>

#include "offscreen_renderer.hpp"

namespace vp::render {

struct PhotoStyle {
  bool clutter = true;      // false: a plain light background
  int clutter_shapes = 12;  // shapes in a cluttered background
  double contrast = 60;     // their largest difference in brightness from the background, grey levels
  double noise = 3;         // standard deviation of the added Gaussian noise, grey levels
  std::uint64_t seed = 1;
};

// CV_8UC3 BGR. `view.shaded` must have been rendered.
cv::Mat photo(const RenderedView& view, const PhotoStyle& style);

}  // namespace vp::render
