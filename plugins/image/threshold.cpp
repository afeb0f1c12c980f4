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
  static void declare(Contract& c) {
    c.doc("Turns a single-channel 8-bit image into a 0/max_value mask with a fixed or Otsu threshold.");
    c.input<Image>("image", "Single-channel 8-bit image (add image.Grayscale before it for colour)");
    c.output<Image>("image", "The mask, 8-bit");
    c.output<Measurements>("threshold", "The threshold used (Otsu's, in otsu mode)");
    c.param("threshold", 128.0, "Pixels above it become max_value (ignored in otsu mode)").range(0.0, 255.0);
    c.param("max_value", 255, "Value of pixels above the threshold").range(1, 255);
    c.param("mode", "binary", "binary, binary_inv, otsu or otsu_inv")
        .one_of({"binary", "binary_inv", "otsu", "otsu_inv"});
  }

  void open(const Params& p) override {
    threshold_ = p.get<double>("threshold");
    max_value_ = p.get<int>("max_value");
    const std::string mode = p.get<std::string>("mode");
    type_ = (mode == "binary_inv" || mode == "otsu_inv") ? cv::THRESH_BINARY_INV : cv::THRESH_BINARY;
    if (mode.rfind("otsu", 0) == 0) type_ |= cv::THRESH_OTSU;
  }

  void process(Context& ctx) override {
    const Image& in = ctx.in<Image>("image");
    if (in.pixels.channels() != 1 || in.pixels.depth() != CV_8U) {
      throw Error(std::string("needs a single-channel 8-bit image, got ") + std::to_string(in.pixels.channels()) +
                  " channel(s) of " + depth_name(in.pixels.depth()) + "; add an image.Grayscale stage before it");
    }
    Image out{cv::Mat(), in.path, in.view};
    double used = cv::threshold(in.pixels, out.pixels, threshold_, max_value_, type_);
    ctx.out("image", std::move(out));
    ctx.out("threshold", Measurements{}.add("threshold", used));
  }

 private:
  double threshold_ = 128;
  int max_value_ = 255;
  int type_ = cv::THRESH_BINARY;
};

}  // namespace

void register_threshold(Registrar& r) { r.stage<Threshold>("image.Threshold"); }

}  // namespace vp::image
