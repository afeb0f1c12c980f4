#pragma once
// vp.Image: the pixels a source reads (all views of a multi-view item are a vp.Views<vp.Image>).
// Where an image came from is the item's business: Context::view() names its view and file.
#include <opencv2/core/mat.hpp>
#include <vp/export.hpp>
#include <vp/payload.hpp>

namespace vp {

struct Image {
  cv::Mat pixels;  // any depth and channel count; colour images are BGR as OpenCV reads them
};

VP_API void to_json(const Image& image, JsonWriter& out);
// For debug taps: 8-bit pixels as they are, other depths stretched from their minimum and maximum
// to 0..255; 4 channels lose alpha, 2 or more than 4 show the first. Throws vp::Error if empty.
VP_API void to_image(const Image& image, cv::Mat& out);

// "8U", "16U", "32F", ...: OpenCV's depth names without the CV_ prefix.
VP_API const char* depth_name(int cv_depth);

}  // namespace vp

VP_PAYLOAD_TYPE(vp::Image, "vp.Image", "An image (cv::Mat of any depth and channel count; colour as BGR)");
