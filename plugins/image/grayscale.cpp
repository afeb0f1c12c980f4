// Example config:
//   - id: gray
//     type: image.Grayscale
//     in: {image: source.image}
#include <opencv2/imgproc.hpp>

#include "stages.hpp"

namespace vp::image {

namespace {

class Grayscale final : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Converts a BGR or BGRA image to single-channel grayscale; single-channel images pass through.");
    c.input<Image>("image", "Image with 1, 3 (BGR) or 4 (BGRA) channels");
    c.output<Image>("image", "Single-channel image of the same depth");
  }

  void process(Context& ctx) override {
    const Image& in = ctx.in<Image>("image");
    Image out;
    switch (in.pixels.channels()) {
      case 1: out.pixels = in.pixels; break;
      case 3: cv::cvtColor(in.pixels, out.pixels, cv::COLOR_BGR2GRAY); break;
      case 4: cv::cvtColor(in.pixels, out.pixels, cv::COLOR_BGRA2GRAY); break;
      default: throw Error("cannot convert a " + std::to_string(in.pixels.channels()) + "-channel image to grayscale");
    }
    ctx.out("image", std::move(out));
  }
};

}  // namespace

void register_grayscale(Registrar& r) { r.stage<Grayscale>("image.Grayscale"); }

}  // namespace vp::image
