// Example config:
//   - id: blur
//     type: image.GaussianBlur
//     in: {image: gray.image}
//     params: {sigma: 1.5, ksize: 0}
#include <opencv2/imgproc.hpp>

#include "stages.hpp"

namespace vp::image {

namespace {

class GaussianBlur final : public Stage {
 public:
  struct Settings {
    double sigma = 1.0;
    int ksize = 0;
  };

  static void declare(Contract& c) {
    c.doc("Smooths the image with a Gaussian kernel (cv::GaussianBlur).");
    c.input<Image>("image", "Image of any depth and channel count");
    c.output<Image>("image", "The smoothed image");
    c.param("sigma", &Settings::sigma, 1.0, "Standard deviation of the kernel, in pixels").range(0.01, 100.0);
    c.param("ksize", &Settings::ksize, 0, "Kernel size (odd); 0 derives it from sigma").range(0, 255);
    c.rule<Settings>("ksize is odd or 0", [](const Settings& s) { return odd_or_zero("ksize", s.ksize); });
  }

  void open(const Params& p) override { s_ = p.settings<Settings>(); }

  void process(Context& ctx) override {
    const Image& in = ctx.in<Image>("image");
    Image out;
    cv::GaussianBlur(in.pixels, out.pixels, cv::Size(s_.ksize, s_.ksize), s_.sigma, s_.sigma, cv::BORDER_REPLICATE);
    ctx.out("image", std::move(out));
  }

 private:
  Settings s_;
};

}  // namespace

void register_gaussian_blur(Registrar& r) { r.stage<GaussianBlur>("image.GaussianBlur"); }

}  // namespace vp::image
