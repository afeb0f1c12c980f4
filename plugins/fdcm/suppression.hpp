#pragma once
// Greedy non-maximum suppression in linear time: boxes in best-first order, each kept unless it
// overlaps a kept one by the IoU threshold or more. The kept boxes are indexed by their top-left
// corner on a grid: IoU ≥ t needs the corners within (1 − t)·W of each other along x (and H along
// y), W and H the largest width and height among the boxes, so each box is compared only with the
// kept boxes of the cells about its corner, not with all of them.
#include <cstdint>
#include <opencv2/core.hpp>
#include <unordered_map>
#include <vector>

namespace vp::fdcm {

class KeptBoxes {
 public:
  // `largest`: no box to be added or tested is wider or taller.
  KeptBoxes(double nms_iou, cv::Size largest);

  // Whether a kept box overlaps `box` by the threshold or more.
  [[nodiscard]] bool overlaps(const cv::Rect& box) const;
  void keep(const cv::Rect& box);

 private:
  [[nodiscard]] std::int64_t cell_key(int cx, int cy) const;

  double nms_iou_;
  int reach_x_, reach_y_;  // the farthest a corner may lie from another's with IoU ≥ nms_iou_
  int cell_w_, cell_h_;
  std::unordered_map<std::int64_t, std::vector<cv::Rect>> cells_;
};

// The indices of the boxes kept, in order, at most `keep` of them.
std::vector<std::size_t> suppress(const std::vector<cv::Rect>& best_first, double nms_iou, std::size_t keep);

// Intersection over union; 0 when both are empty.
double iou(const cv::Rect& a, const cv::Rect& b);

}  // namespace vp::fdcm
