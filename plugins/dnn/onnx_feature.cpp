#include "onnx_feature.hpp"

#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <vector>
#include <vp/error.hpp>

namespace vp::dnn {

OnnxFeature::OnnxFeature(OnnxSettings settings) : s_(std::move(settings)) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(s_.model, ec)) {
    throw Error("ONNX model " + s_.model + ": does not exist or is not a file");
  }
  try {
    net_ = cv::dnn::readNetFromONNX(s_.model);
  } catch (const cv::Exception& e) {
    throw Error("ONNX model " + s_.model + ": OpenCV cannot read it: " + e.err);
  }
  if (net_.empty()) throw Error("ONNX model " + s_.model + ": OpenCV read no network from it");
  net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
}

cv::Mat OnnxFeature::operator()(const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    throw Error("ONNX model " + s_.model + ": needs an 8-bit grey or colour image");
  }
  const cv::Size size = s_.input.empty() ? image.size() : s_.input;
  cv::Mat out;
  try {
    const cv::Mat blob = cv::dnn::blobFromImage(image, s_.scale, size, s_.mean, s_.swap_rb, false, CV_32F);
    net_.setInput(blob);
    out = s_.output.empty() ? net_.forward() : net_.forward(s_.output);
  } catch (const cv::Exception& e) {
    throw Error("ONNX model " + s_.model + ": the network failed on a " + std::to_string(image.cols) + "x" +
                std::to_string(image.rows) + " image: " + e.err);
  }
  if (out.dims != 4 || out.size[0] != 1 || out.size[1] < 1 || out.size[2] < 1 || out.size[3] < 1 ||
      out.depth() != CV_32F) {
    throw Error("ONNX model " + s_.model + ": its output is not one float map (1 x C x H x W, none of them 0)");
  }
  const int channels = out.size[1], rows = out.size[2], cols = out.size[3];
  if (channels > CV_CN_MAX) {
    throw Error("ONNX model " + s_.model + ": its output has " + std::to_string(channels) + " channels, more than " +
                std::to_string(CV_CN_MAX));
  }
  // N×C×H×W planes to one H×W image of C interleaved channels, on the image's own pixels.
  std::vector<cv::Mat> planes;
  for (int c = 0; c < channels; ++c) planes.emplace_back(rows, cols, CV_32F, out.ptr<float>(0, c));
  cv::Mat merged;
  cv::merge(planes, merged);
  if (merged.size() == image.size()) return merged;
  cv::Mat resized;
  cv::resize(merged, resized, image.size(), 0, 0, cv::INTER_LINEAR);
  return resized;
}

}  // namespace vp::dnn
