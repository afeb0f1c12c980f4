// Example config:
//   - id: mask
//     type: image.Threshold
//     in: {image: blur.image}
//     params: {mode: otsu}
#include <opencv2/imgproc.hpp>

#include "stages.hpp"

namespace vp::image {

namespace {

class Threshold final : public Stage {
 public:
  struct Settings {
    double threshold = 128;
    int max_value = 255;
    std::string mode = "binary";
  };

  static void declare(Contract& c) {
    c.doc("Turns a single-channel 8-bit image into a 0/max_value mask with a fixed or Otsu threshold.");
    c.input<Image>("image", "Single-channel 8-bit image (add image.Grayscale before it for colour)");
    c.output<Image>("image", "The mask, 8-bit");
    c.output<Measurements>("threshold", "The threshold used (Otsu's, in otsu mode)");
    c.param("threshold", &Settings::threshold, 128.0, "Pixels above it become max_value (ignored in otsu mode)")
        .range(0.0, 255.0);
    c.param("max_value", &Settings::max_value, 255, "Value of pixels above the threshold").range(1, 255);
    c.param("mode", &Settings::mode, "binary", "binary, binary_inv, otsu or otsu_inv")
        .one_of({"binary", "binary_inv", "otsu", "otsu_inv"});
  }

  void open(const Params& p) override {
    s_ = p.settings<Settings>();
    type_ = (s_.mode == "binary_inv" || s_.mode == "otsu_inv") ? cv::THRESH_BINARY_INV : cv::THRESH_BINARY;
    if (s_.mode.starts_with("otsu")) type_ |= cv::THRESH_OTSU;
  }

  void process(Context& ctx) override {
    const Image& in = ctx.in<Image>("image");
    if (in.pixels.channels() != 1 || in.pixels.depth() != CV_8U) {
      throw Error(std::string("needs a single-channel 8-bit image, got ") + std::to_string(in.pixels.channels()) +
                  " channel(s) of " + depth_name(in.pixels.depth()) + "; add an image.Grayscale stage before it");
    }
    Image out;
    double used = cv::threshold(in.pixels, out.pixels, s_.threshold, s_.max_value, type_);
    ctx.out("image", std::move(out));
    ctx.out("threshold", Measurements{}.add("threshold", used));
  }

 private:
  Settings s_;
  int type_ = cv::THRESH_BINARY;
};

}  // namespace

void register_threshold(Registrar& r) { r.stage<Threshold>("image.Threshold"); }

}  // namespace vp::image
