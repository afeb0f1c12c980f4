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
  static void declare(Contract& c) {
    c.doc("Smooths the image with a Gaussian kernel (cv::GaussianBlur).");
    c.input<Image>("image", "Image of any depth and channel count");
    c.output<Image>("image", "The smoothed image");
    c.param("sigma", 1.0, "Standard deviation of the kernel, in pixels").range(0.01, 100.0);
    c.param("ksize", 0, "Kernel size (odd); 0 derives it from sigma").range(0, 255);
  }

  void open(const Params& p) override {
    sigma_ = p.get<double>("sigma");
    ksize_ = p.get<int>("ksize");
    if (ksize_ != 0 && ksize_ % 2 == 0)
      throw Error("parameter 'ksize' must be odd or 0, got " + std::to_string(ksize_));
  }

  void process(Context& ctx) override {
    const Image& in = ctx.in<Image>("image");
    Image out{cv::Mat(), in.path, in.view};
    cv::GaussianBlur(in.pixels, out.pixels, cv::Size(ksize_, ksize_), sigma_, sigma_, cv::BORDER_REPLICATE);
    ctx.out("image", std::move(out));
  }

 private:
  double sigma_ = 1.0;
  int ksize_ = 0;
};

}  // namespace

void register_gaussian_blur(Registrar& r) { r.stage<GaussianBlur>("image.GaussianBlur"); }

}  // namespace vp::image
