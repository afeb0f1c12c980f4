// Example config:
//   - id: small
//     type: image.Resize
//     in: {image: source.image}
//     params: {width: 400, height: 0, interpolation: area}
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "stages.hpp"

namespace vp::image {

namespace {

int interpolation_flag(const std::string& name) {
  if (name == "nearest") return cv::INTER_NEAREST;
  if (name == "linear") return cv::INTER_LINEAR;
  if (name == "cubic") return cv::INTER_CUBIC;
  return cv::INTER_AREA;
}

class Resize final : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Resizes the image to a width and/or height (the other side keeps the aspect ratio when 0), or by a scale "
        "factor.");
    c.input<Image>("image", "Image of any depth and channel count");
    c.output<Image>("image", "The resized image");
    c.param("width", 0, "Target width in pixels; 0 follows from height and the aspect ratio").range(0, 65536);
    c.param("height", 0, "Target height in pixels; 0 follows from width and the aspect ratio").range(0, 65536);
    c.param("scale", 0.0, "Scale factor, used when width and height are both 0").range(0.0, 64.0);
    c.param("interpolation", "area", "area (best for shrinking), linear, cubic or nearest")
        .one_of({"area", "linear", "cubic", "nearest"});
  }

  void open(const Params& p) override {
    width_ = p.get<int>("width");
    height_ = p.get<int>("height");
    scale_ = p.get<double>("scale");
    interpolation_ = interpolation_flag(p.get<std::string>("interpolation"));
    if (width_ == 0 && height_ == 0 && scale_ == 0.0) throw Error("set 'width', 'height' or 'scale'");
  }

  void process(Context& ctx) override {
    const Image& in = ctx.in<Image>("image");
    if (in.pixels.empty()) throw Error("cannot resize an empty image");
    cv::Size size = target(in.pixels.size());
    Image out{cv::Mat(), in.path, in.view};
    cv::resize(in.pixels, out.pixels, size, 0, 0, interpolation_);
    ctx.out("image", std::move(out));
  }

 private:
  cv::Size target(cv::Size from) const {
    auto at_least_one = [](double v) { return std::max(1, static_cast<int>(std::lround(v))); };
    if (width_ == 0 && height_ == 0) return {at_least_one(from.width * scale_), at_least_one(from.height * scale_)};
    if (height_ == 0) return {width_, at_least_one(static_cast<double>(from.height) * width_ / from.width)};
    if (width_ == 0) return {at_least_one(static_cast<double>(from.width) * height_ / from.height), height_};
    return {width_, height_};
  }

  int width_ = 0, height_ = 0;
  double scale_ = 0;
  int interpolation_ = cv::INTER_AREA;
};

}  // namespace

void register_resize(Registrar& r) { r.stage<Resize>("image.Resize"); }

}  // namespace vp::image
