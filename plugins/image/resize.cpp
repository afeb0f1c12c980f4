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
  struct Settings {
    int width = 0, height = 0, longest_side = 0;
    double scale = 0;
    std::string interpolation = "area";
  };

  static void declare(Contract& c) {
    c.doc(
        "Resizes the image to a width and/or height (the other side keeps the aspect ratio when 0), so that its longer "
        "side has a length, or by a scale factor.");
    c.input<Image>("image", "Image of any depth and channel count");
    c.output<Image>("image", "The resized image");
    c.param("width", &Settings::width, 0, "Target width in pixels; 0 follows from height and the aspect ratio")
        .range(0, 65536);
    c.param("height", &Settings::height, 0, "Target height in pixels; 0 follows from width and the aspect ratio")
        .range(0, 65536);
    c.param("longest_side", &Settings::longest_side, 0,
            "The longer side's length in pixels, the aspect ratio kept; used when width and height are both 0")
        .range(0, 65536);
    c.param("scale", &Settings::scale, 0.0, "Scale factor, used when width, height and longest_side are all 0")
        .range(0.0, 64.0);
    c.param("interpolation", &Settings::interpolation, "area", "area (best for shrinking), linear, cubic or nearest")
        .one_of({"area", "linear", "cubic", "nearest"});
    c.rule<Settings>("width, height, longest_side or scale is set", [](const Settings& s) -> ParamProblem {
      if (s.width == 0 && s.height == 0 && s.longest_side == 0 && s.scale == 0.0) {
        return {"scale", "set 'width', 'height', 'longest_side' or 'scale'"};
      }
      return {};
    });
  }

  void open(const Params& p) override {
    s_ = p.settings<Settings>();
    interpolation_ = interpolation_flag(s_.interpolation);
  }

  void process(Context& ctx) override {
    const Image& in = ctx.in<Image>("image");
    if (in.pixels.empty()) throw Error("cannot resize an empty image");
    Image out;
    cv::resize(in.pixels, out.pixels, target(in.pixels.size()), 0, 0, interpolation_);
    ctx.out("image", std::move(out));
  }

 private:
  cv::Size target(cv::Size from) const {
    auto at_least_one = [](double v) { return std::max(1, static_cast<int>(std::lround(v))); };
    const int w = s_.width, h = s_.height;
    if (w == 0 && h == 0 && s_.longest_side > 0) {
      const double k = static_cast<double>(s_.longest_side) / std::max(from.width, from.height);
      return {at_least_one(from.width * k), at_least_one(from.height * k)};
    }
    if (w == 0 && h == 0) return {at_least_one(from.width * s_.scale), at_least_one(from.height * s_.scale)};
    if (h == 0) return {w, at_least_one(static_cast<double>(from.height) * w / from.width)};
    if (w == 0) return {at_least_one(static_cast<double>(from.width) * h / from.height), h};
    return {w, h};
  }

  Settings s_;
  int interpolation_ = cv::INTER_AREA;
};

}  // namespace

void register_resize(Registrar& r) { r.stage<Resize>("image.Resize"); }

}  // namespace vp::image
