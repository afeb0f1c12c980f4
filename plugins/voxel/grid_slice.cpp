#include "grid_slice.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vp/error.hpp>

namespace vp::voxel {

cv::Mat grid_slice(const VoxelGrid& grid, const SliceSettings& s) {
  if (grid.count() == 0) throw Error("a slice of an empty grid");
  if (s.axis < 0 || s.axis > 2) throw Error("a slice's axis is x, y or z");
  if (s.channel < 0 || s.channel >= grid.channels) {
    throw Error("the grid has " + std::to_string(grid.channels) + " channels, not channel " +
                std::to_string(s.channel));
  }
  if (!(s.high > s.low)) throw Error("a slice's high must exceed its low");
  if (s.scale < 1) throw Error("a slice needs at least one pixel per voxel");
  const int right = s.axis == 0 ? 1 : 0, down = s.axis == 2 ? 1 : 2;
  const int n = grid.size[static_cast<std::size_t>(s.axis)];
  const int at = std::clamp(static_cast<int>(std::lround(s.at * (n - 1))), 0, n - 1);
  cv::Mat value(grid.size[static_cast<std::size_t>(down)], grid.size[static_cast<std::size_t>(right)], CV_8U);
  cv::Mat unseen(value.size(), CV_8U, cv::Scalar(0));
  for (int r = 0; r < value.rows; ++r) {
    for (int c = 0; c < value.cols; ++c) {
      int xyz[3];
      xyz[s.axis] = at;
      xyz[right] = c;
      xyz[down] = r;
      const std::size_t i = grid.index(xyz[0], xyz[1], xyz[2]);
      const double t = (grid.value(i, s.channel) - s.low) / (s.high - s.low);
      value.at<std::uint8_t>(r, c) = cv::saturate_cast<std::uint8_t>(255 * std::clamp(t, 0.0, 1.0));
      unseen.at<std::uint8_t>(r, c) = grid.seen[i] == 0 ? 255 : 0;
    }
  }
  cv::Mat colour;
  cv::applyColorMap(value, colour, cv::COLORMAP_VIRIDIS);
  colour.setTo(cv::Scalar(0, 0, 0), unseen);
  if (down == 2) cv::flip(colour, colour, 0);  // z up, as the world's up is z in most rigs
  cv::Mat out;
  cv::resize(colour, out, {}, s.scale, s.scale, cv::INTER_NEAREST);
  return out;
}

}  // namespace vp::voxel
