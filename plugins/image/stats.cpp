// Example config:
//   - id: stats
//     type: image.Stats
//     in: {image: mask.image}
#include <opencv2/core.hpp>

#include "stages.hpp"

namespace vp::image {

namespace {

class Stats final : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Measures an image: size, channels, per-image mean and standard deviation, minimum, maximum and the share of "
        "non-zero pixels.");
    c.input<Image>("image", "Image of any depth and channel count");
    c.output<Measurements>("values",
                           "width, height, channels, mean, stddev, min, max, nonzero_fraction (over all channels)");
  }

  void process(Context& ctx) override {
    const cv::Mat& m = ctx.in<Image>("image").pixels;
    if (m.empty()) throw Error("cannot measure an empty image");
    cv::Mat flat = m.reshape(1);  // all channels as one plane, so the figures cover every value
    cv::Scalar mean, stddev;
    cv::meanStdDev(flat, mean, stddev);
    double lo = 0, hi = 0;
    cv::minMaxLoc(flat, &lo, &hi);
    Measurements out;
    out.add("width", m.cols).add("height", m.rows).add("channels", m.channels());
    out.add("mean", mean[0]).add("stddev", stddev[0]).add("min", lo).add("max", hi);
    out.add("nonzero_fraction", static_cast<double>(cv::countNonZero(flat)) / static_cast<double>(flat.total()));
    ctx.out("values", std::move(out));
  }
};

}  // namespace

void register_stats(Registrar& r) { r.stage<Stats>("image.Stats"); }

}  // namespace vp::image
