#pragma once
// vp.Image and vp.ImageSet: the pixels a source reads, and the views of a multi-view item.
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>
#include <vp/payload.hpp>

namespace vp {

struct Image {
  cv::Mat pixels;    // any depth and channel count; colour images are BGR as OpenCV reads them
  std::string path;  // the file it came from, if any
  std::string view;  // the view's name within its item
};

struct ImageSet {
  std::vector<Image> views;  // in the order of the item's views
};

void to_json(const Image& image, JsonWriter& out);
void to_json(const ImageSet& set, JsonWriter& out);
// For debug taps: 8-bit pixels as they are, other depths stretched from their minimum and maximum
// to 0..255; 4 channels lose alpha, 2 or more than 4 show the first. Throws vp::Error if empty.
void to_image(const Image& image, cv::Mat& out);

// "8U", "16U", "32F", ...: OpenCV's depth names without the CV_ prefix.
const char* depth_name(int cv_depth);

}  // namespace vp

VP_PAYLOAD_TYPE(vp::Image, "vp.Image",
                "An image (cv::Mat of any depth and channel count) with its source path and view name");
VP_PAYLOAD_TYPE(vp::ImageSet, "vp.ImageSet", "All views of a multi-view item, in view order");
