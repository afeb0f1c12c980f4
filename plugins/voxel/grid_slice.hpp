#pragma once
// A picture of one slice of a voxel grid, to see what back-projection put where.
#include <opencv2/core.hpp>
#include <vp/vision/voxel_grid.hpp>

namespace vp::voxel {

struct SliceSettings {
  int axis = 2;     // the slice is normal to x (0), y (1) or z (2)
  double at = 0.5;  // its position along that axis, 0..1 of the grid
  int channel = 0;
  double low = 0, high = 1;  // the values mapped to the colour map's ends
  int scale = 4;             // pixels per voxel
};

// The slice as a BGR image, values through OpenCV's viridis colour map, voxels no view saw black;
// the grid's other two axes run right and down (z slices: x right, y down; x and y slices: z up).
// Throws vp::Error for an empty grid, an axis or channel it does not have, or low >= high.
cv::Mat grid_slice(const VoxelGrid& grid, const SliceSettings& settings);

}  // namespace vp::voxel
