#include <opencv2/core.hpp>
#include <vp/error.hpp>
#include <vp/types/image.hpp>
#include <vp/types/measurements.hpp>

namespace vp {

const char* depth_name(int cv_depth) {
  switch (cv_depth) {
    case CV_8U: return "8U";
    case CV_8S: return "8S";
    case CV_16U: return "16U";
    case CV_16S: return "16S";
    case CV_32S: return "32S";
    case CV_32F: return "32F";
    case CV_64F: return "64F";
    case CV_16F: return "16F";
    default: return "?";
  }
}

void to_json(const Image& image, JsonWriter& out) {
  out.begin_object();
  out.field("width", image.pixels.cols);
  out.field("height", image.pixels.rows);
  out.field("channels", image.pixels.channels());
  out.field("depth", depth_name(image.pixels.depth()));
  out.end_object();
}

void to_image(const Image& image, cv::Mat& out) {
  const cv::Mat& m = image.pixels;
  if (m.empty()) throw Error("the image is empty");
  cv::Mat shown;
  if (m.channels() == 1 || m.channels() == 3) {
    shown = m;
  } else if (m.channels() == 4) {
    shown.create(m.size(), CV_MAKETYPE(m.depth(), 3));
    const int bgr[] = {0, 0, 1, 1, 2, 2};
    cv::mixChannels(&m, 1, &shown, 1, bgr, 3);
  } else {
    cv::extractChannel(m, shown, 0);
  }
  if (shown.depth() == CV_8U) {
    out = shown;
    return;
  }
  // minMaxIdx, behind normalize, has no half-float support.
  if (shown.depth() == CV_16F) shown.convertTo(shown, CV_32F);
  cv::normalize(shown, out, 0, 255, cv::NORM_MINMAX, CV_8U);
}

void to_json(const Measurements& m, JsonWriter& out) {
  out.begin_object();
  for (const auto& [name, value] : m.values) out.field(name, value);
  out.end_object();
}

}  // namespace vp
