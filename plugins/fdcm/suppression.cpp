#include "suppression.hpp"

#include <algorithm>
#include <cmath>

namespace vp::fdcm {

namespace {
int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
}  // namespace

// With IoU ≥ t the overlap along x is at least t times either width, and a corner offset d leaves
// an overlap of at most (the other's width − |d|): so |d| ≤ (1 − t)·max width. One pixel more
// covers the rounding.
KeptBoxes::KeptBoxes(double nms_iou, cv::Size largest)
    : nms_iou_(nms_iou),
      reach_x_(static_cast<int>(std::floor((1 - nms_iou) * std::max(largest.width, 0))) + 1),
      reach_y_(static_cast<int>(std::floor((1 - nms_iou) * std::max(largest.height, 0))) + 1),
      cell_w_(reach_x_),
      cell_h_(reach_y_) {}

std::int64_t KeptBoxes::cell_key(int cx, int cy) const {
  return (static_cast<std::int64_t>(cx) << 32) ^ static_cast<std::uint32_t>(cy);
}

bool KeptBoxes::overlaps(const cv::Rect& box) const {
  const int x0 = floor_div(box.x - reach_x_, cell_w_), x1 = floor_div(box.x + reach_x_, cell_w_);
  const int y0 = floor_div(box.y - reach_y_, cell_h_), y1 = floor_div(box.y + reach_y_, cell_h_);
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      auto it = cells_.find(cell_key(cx, cy));
      if (it == cells_.end()) continue;
      for (const cv::Rect& k : it->second) {
        if (iou(k, box) >= nms_iou_) return true;
      }
    }
  }
  return false;
}

void KeptBoxes::keep(const cv::Rect& box) {
  cells_[cell_key(floor_div(box.x, cell_w_), floor_div(box.y, cell_h_))].push_back(box);
}

std::vector<std::size_t> suppress(const std::vector<cv::Rect>& best_first, double nms_iou, std::size_t keep) {
  cv::Size largest(0, 0);
  for (const cv::Rect& b : best_first) largest = {std::max(largest.width, b.width), std::max(largest.height, b.height)};
  KeptBoxes kept(nms_iou, largest);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < best_first.size() && out.size() < keep; ++i) {
    if (kept.overlaps(best_first[i])) continue;
    kept.keep(best_first[i]);
    out.push_back(i);
  }
  return out;
}

double iou(const cv::Rect& a, const cv::Rect& b) {
  const double inter = (a & b).area();
  const double uni = static_cast<double>(a.area()) + b.area() - inter;
  return uni > 0 ? inter / uni : 0.0;
}

}  // namespace vp::fdcm
