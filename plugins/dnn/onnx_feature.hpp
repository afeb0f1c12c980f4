#pragma once
// A per-pixel feature map from a network the user gives as an ONNX file, run by OpenCV's dnn
// module: the image made a blob (scaled, mean subtracted, at the network's input size), one forward
// pass, and the output's channels resized back onto the image's pixels, so that a voxel projected
// to pixel (u, v) samples the feature computed there.
#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#include <string>

namespace vp::dnn {

struct OnnxSettings {
  std::string model;            // the .onnx file
  cv::Size input;               // the network's input size; empty: the image's own
  double scale = 1.0 / 255;     // pixels are multiplied by this after the mean is subtracted
  cv::Scalar mean{0, 0, 0, 0};  // subtracted from each channel, in the order fed (RGB with swap_rb)
  bool swap_rb = false;         // BGR images fed as RGB
  std::string output;           // the output layer's name; empty: the network's last
};

class OnnxFeature {
 public:
  // Throws vp::Error naming the file when it does not exist or OpenCV cannot read it as ONNX.
  explicit OnnxFeature(OnnxSettings settings);

  // The feature map of an 8-bit (1- or 3-channel) image: CV_32FC(n), the image's size, one channel
  // per output channel (at most CV_CN_MAX). Throws vp::Error naming the model for an image of
  // another depth, a network that fails on it, or an output that is not one N×C×H×W map.
  cv::Mat operator()(const cv::Mat& image);

 private:
  OnnxSettings s_;
  cv::dnn::Net net_;
};

}  // namespace vp::dnn
