#include "stage_inputs.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace vp::voxel {

std::vector<FeatureView> views_with_cameras(const Views<Image>& images, const Cameras& cameras, const char* stage) {
  std::vector<FeatureView> out;
  for (auto [view, image] : images) {
    const Camera* camera = cameras.find(view.name);
    if (camera == nullptr) {
      throw Error(std::string(stage) + ": view '" + view.name + "' (" + view.path + ") has no camera in " +
                  cameras.source + " (views are matched to cameras by file name)");
    }
    // A rig's K puts the principal point near the image's centre: outside the image, the camera
    // was calibrated for images of another size (or the views are another rig's).
    const double cx = camera->K(0, 2), cy = camera->K(1, 2);
    if (cx < 0 || cy < 0 || cx > image.pixels.cols || cy > image.pixels.rows) {
      throw Error(std::string(stage) + ": view '" + view.name + "' (" + view.path + ") is " +
                  std::to_string(image.pixels.cols) + "x" + std::to_string(image.pixels.rows) +
                  " but its camera's principal point (" + std::to_string(cx) + ", " + std::to_string(cy) +
                  ") lies outside it: the camera is for images of another size");
    }
    try {
      out.push_back({*camera, as_feature(image.pixels)});
    } catch (const Error& e) {
      throw Error(std::string(stage) + ": view '" + view.name + "' (" + view.path + "): " + e.what());
    }
  }
  return out;
}

DrawnView view_to_draw_on(const Views<Image>& images, std::size_t index, const Cameras& cameras, const char* stage) {
  if (index >= images.size()) {
    throw Error(std::string(stage) + ": view " + std::to_string(index) + " asked, the item has " +
                std::to_string(images.size()));
  }
  const auto [view, photo] = images.at(index);
  const Camera* camera = cameras.find(view.name);
  if (camera == nullptr) throw Error(std::string(stage) + ": view '" + view.name + "' has no camera");
  DrawnView out{*camera, {}};
  to_image(photo, out.canvas);
  if (out.canvas.channels() == 1) cv::cvtColor(out.canvas, out.canvas, cv::COLOR_GRAY2BGR);
  return out;
}

std::optional<Box> parse_box(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  if (v.empty() && in.eof()) return std::nullopt;
  if (v.size() != 6 || !in.eof())
    throw Error("a box is six numbers, 'xmin ymin zmin xmax ymax zmax', not '" + text + "'");
  const cv::Vec3d lo(v[0], v[1], v[2]), hi(v[3], v[4], v[5]);
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(lo[i]) || !std::isfinite(hi[i]) || !(hi[i] > lo[i])) {
      throw Error("the box '" + text + "' is empty: each max must exceed its min");
    }
  }
  return Box{lo, hi};
}

}  // namespace vp::voxel
