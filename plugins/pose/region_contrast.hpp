#pragma once
// How well a silhouette placed on a photo separates the part from what surrounds it: the
// Bhattacharyya coefficient of the colour histograms inside the silhouette and outside it, within
// the part's box grown by a quarter — 0 when the two hold no colour in common, 1 when they are
// alike. A chamfer cost sees only edges, and a photo's background has edges everywhere; a wrong
// pose whose outline follows some of them still cuts through the part's colour, or takes in the
// background's. (Region-based pose scores, PWP3D and its kin, rest on the same contrast.)
#include <opencv2/core.hpp>
#include <vector>

namespace vp::pose {

class RegionContrast {
 public:
  // `image`: 8-bit BGR (or grey); `box`: the part's box in it, which is measured at `side` pixels
  // across (0: at the image's own size).
  RegionContrast(const cv::Mat& image, const cv::Rect2d& box, int side = 0);

  // The overlap of the colours inside `polygon` (image coordinates) and outside it, in [0, 1];
  // 1 when either side is empty.
  [[nodiscard]] double overlap(const std::vector<cv::Point>& polygon) const;

 private:
  static constexpr int kLevels = 8;  // per channel: 512 colours
  cv::Mat bins_;                     // CV_16U: each pixel's colour bin, over `area_`
  cv::Rect area_;                    // the box grown by a quarter, within the image (scaled)
  double scale_ = 1;                 // image pixels to bins_' pixels
};

}  // namespace vp::pose
