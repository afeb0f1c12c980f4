#include "gray8.hpp"

#include <opencv2/imgproc.hpp>
#include <string>
#include <vp/error.hpp>
#include <vp/types/image.hpp>

namespace vp::edges {

cv::Mat to_8bit(const cv::Mat& image) {
  if (image.empty()) throw Error("the image is empty");
  const int channels = image.channels();
  if (channels != 1 && channels != 3 && channels != 4) {
    throw Error("cannot find edges in a " + std::to_string(channels) + "-channel image (1, 3 or 4 channels)");
  }
  cv::Mat depth8;
  switch (image.depth()) {
    case CV_8U: depth8 = image; break;
    case CV_16U: image.convertTo(depth8, CV_8U, 1.0 / 257.0); break;
    case CV_32F: image.convertTo(depth8, CV_8U, 255.0); break;  // saturate_cast clamps to 0..255
    default:
      throw Error(std::string("cannot find edges in an image of depth ") + depth_name(image.depth()) +
                  " (8U, 16U or 32F)");
  }
  if (channels != 4) return depth8;
  cv::Mat bgr;
  cv::cvtColor(depth8, bgr, cv::COLOR_BGRA2BGR);
  return bgr;
}

cv::Mat to_gray8(const cv::Mat& image) {
  const cv::Mat depth8 = to_8bit(image);
  if (depth8.channels() == 1) return depth8;
  cv::Mat gray;
  cv::cvtColor(depth8, gray, cv::COLOR_BGR2GRAY);
  return gray;
}

}  // namespace vp::edges
