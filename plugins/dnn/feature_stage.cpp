// Example config:
//   - id: feature
//     type: dnn.Feature
//     in: {image: each_view.each}                  # a stage in a map over the views
//     params: {model: "${model}", input: "256x256", scale: 0.00392156862745098}
//
// A network's feature map of each image (onnx_feature.hpp), for voxel.BackProject to pool: the
// pluggable 2D feature of paper 001, from any ONNX model the user trained.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "onnx_feature.hpp"
#include "stages.hpp"

namespace vp::dnn {

namespace {

// "WxH" as a size; empty: none. Throws vp::Error.
cv::Size parse_size(const std::string& text) {
  if (text.empty()) return {};
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') || w < 1 || h < 1 ||
      w > 16384 || h > 16384) {
    throw Error("a size is 'WIDTHxHEIGHT' (1 to 16384 each), not '" + text + "'");
  }
  return {w, h};
}

// Up to four finite numbers, separated by spaces or commas. Throws vp::Error.
cv::Scalar parse_mean(const std::string& text) {
  cv::Scalar m(0, 0, 0, 0);
  std::string spaced = text;
  std::replace(spaced.begin(), spaced.end(), ',', ' ');
  std::istringstream in(spaced);
  int n = 0;
  for (double v; in >> v; ++n) {
    if (n == 4 || !std::isfinite(v)) throw Error("a mean is up to four finite numbers, not '" + text + "'");
    m[n] = v;
  }
  if (!in.eof()) throw Error("a mean is up to four finite numbers, not '" + text + "'");
  return m;
}

class Feature final : public Stage {
 public:
  struct Settings {
    std::string model, input, mean = "0 0 0", output;
    double scale = 1.0 / 255;
    bool swap_rb = false;
  };

  static void declare(Contract& c) {
    c.doc(
        "Runs an ONNX network (OpenCV's dnn module) on each image: the image made a blob (mean subtracted, times "
        "scale, at the input size), one forward pass, and the output's C channels resized onto the image's pixels as "
        "a C-channel float image — a feature for voxel.BackProject to pool over the views.");
    c.input<Image>("image", "An 8-bit grey or colour image");
    c.output<Image>("feature", "The network's output map, CV_32FC(C), the image's size");
    c.required_param("model", &Settings::model, "The .onnx file").must_exist(PathKind::file);
    c.param("input", &Settings::input, "", "The network's input size 'WxH'; empty: each image's own");
    c.param("scale", &Settings::scale, 1.0 / 255, "Pixels are multiplied by this after the mean is subtracted")
        .range(-1e6, 1e6);
    c.param("mean", &Settings::mean, "0 0 0", "Subtracted from each channel, 'b g r' (or 'r g b' with swap_rb)");
    c.param("swap_rb", &Settings::swap_rb, false, "Feed colour images as RGB (most networks trained in Python)");
    c.param("output", &Settings::output, "", "The output layer's name; empty: the network's last");
    c.rule<Settings>("input is empty or WxH, mean is numbers", [](const Settings& s) -> ParamProblem {
      try {
        (void)parse_size(s.input);
      } catch (const Error& e) {
        return {"input", e.what()};
      }
      try {
        (void)parse_mean(s.mean);
      } catch (const Error& e) {
        return {"mean", e.what()};
      }
      return {};
    });
  }

  void open(const Params& p) override {
    const Settings s = p.settings<Settings>();
    feature_ = std::make_unique<OnnxFeature>(
        OnnxSettings{s.model, parse_size(s.input), s.scale, parse_mean(s.mean), s.swap_rb, s.output});
  }

  void process(Context& ctx) override { ctx.out("feature", Image{(*feature_)(ctx.in<Image>("image").pixels)}); }

 private:
  std::unique_ptr<OnnxFeature> feature_;
};

}  // namespace

void register_feature(Registrar& r) { r.stage<Feature>("dnn.Feature"); }

}  // namespace vp::dnn
