#pragma once
// What stages that pool views into voxels read from their inputs and parameters (the voxel and
// assembly plugins' stages share them).
#include <optional>
#include <string>
#include <vp/vision/cameras.hpp>
#include <vp/vp.hpp>

#include "back_project.hpp"

namespace vp::voxel {

// The item's views paired with their cameras (by view name) and made features; throws vp::Error
// naming the view that has no camera, whose image its camera cannot be for (the principal point
// outside it), or the stage's problem with its image.
std::vector<FeatureView> views_with_cameras(const Views<Image>& images, const Cameras& cameras, const char* stage);

// One of the item's views to draw on: its camera and its photo as an 8-bit BGR canvas (any depth,
// as taps draw images). Throws vp::Error naming the stage for a view the item does not have, or a
// view without a camera.
struct DrawnView {
  Camera camera;
  cv::Mat canvas;
};
DrawnView view_to_draw_on(const Views<Image>& images, std::size_t index, const Cameras& cameras, const char* stage);

// "x y z x y z" (the box's min and max corners) as a box; empty text: none. Throws vp::Error.
std::optional<Box> parse_box(const std::string& text);

}  // namespace vp::voxel
