#pragma once
// Edges of a photo: Gaussian (and optionally median) smoothing, then Canny, with each edge
// pixel's orientation taken from the same Sobel gradient Canny thresholds. A colour photo's
// gradient is, per pixel, that of the colour channel that changes most there (|gx| + |gy|): a blue part on a
// grey table of the same brightness has no grey-level edge at all.
#include <opencv2/core.hpp>
#include <vp/vision/edge_map.hpp>

namespace vp::edges {

struct CannySettings {
  double sigma = 1.0;           // Gaussian standard deviation; 0 = no Gaussian
  int gaussian_ksize = 0;       // odd; 0 = derived from sigma
  int median_ksize = 0;         // odd; 0 = no median filter (against salt-and-pepper noise)
  double low = 50, high = 150;  // hysteresis thresholds on the gradient magnitude
  bool l2_gradient = true;      // sqrt(gx² + gy²) instead of |gx| + |gy|
  bool auto_threshold = false;  // low/high from the smoothed image's median m: (1 ∓ spread)·m
  double auto_spread = 0.33;
  bool colour = false;  // edges.Canny passes a colour image's channels (canny_edges takes what it is given)
};

struct CannyResult {
  EdgeMap map;               // path and view left empty
  double low = 0, high = 0;  // the thresholds used
};

// `image` is 8-bit, single-channel (grey levels) or 3 channels (colour gradients).
CannyResult canny_edges(const cv::Mat& image, const CannySettings& settings);

// The median grey level of an 8-bit single-channel image.
int median_level(const cv::Mat& gray);

}  // namespace vp::edges
