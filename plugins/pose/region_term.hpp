#pragma once
// The region term of a pose's score: how badly the silhouette placed on the query fits the part's
// region, 0 (perfectly) to 1. A chamfer cost sees only edges, and a photo's background has edges
// everywhere: a wrong pose whose outline follows some of them still cuts through the part's
// region, or takes in the background.
//   - With the query's silhouette known (a drawing's region, found by its outer contour): 1 − IoU
//     of the placed silhouette with it, as paper 000 scores poses beside FDCM.
//   - Otherwise, from the photo: the Bhattacharyya coefficient of the colour histograms inside the
//     silhouette and outside it — 0 when the two share no colour, 1 when they are alike
//     (region-based pose scores, PWP3D and its kin, rest on the same contrast).
// Both are measured within the part's box grown by a quarter, at a chosen size (the coarse stage
// measures thousands of poses).
#include <opencv2/core.hpp>
#include <vector>

namespace vp::pose {

class RegionTerm {
 public:
  // `image`: 8-bit BGR or grey (may be empty when `mask` is given); `mask`: CV_8U, nonzero on the
  // part, or empty; `box`: the part's box; `side`: the box's larger side where the term is
  // measured, pixels (0: the image's own size).
  RegionTerm(const cv::Mat& image, const cv::Mat& mask, const cv::Rect2d& box, int side = 0);

  // The term for the silhouette `polygon` (query pixels), in [0, 1]; 1 when it covers nothing, or
  // everything, of the measured area.
  [[nodiscard]] double cost(const std::vector<cv::Point>& polygon) const;

 private:
  static constexpr int kLevels = 8;  // per colour channel: 512 colours
  [[nodiscard]] double colour_overlap(const cv::Mat& inside) const;
  [[nodiscard]] double mask_misfit(const cv::Mat& inside) const;

  cv::Mat bins_;      // CV_16U: each pixel's colour bin over `area_` (colour mode)
  cv::Mat mask_;      // CV_8U, 0 or 1 over `area_` (mask mode)
  cv::Rect area_;     // the box grown by a quarter, within the image (scaled)
  double scale_ = 1;  // query pixels to the measured ones
};

}  // namespace vp::pose
