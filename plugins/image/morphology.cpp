// Example config:
//   - id: closed
//     type: image.Morphology
//     in: {image: mask.image}
//     params: {dilate: 10, erode: 7}      # Middlebury's silhouette recipe: fill holes, keep a margin
//
// Dilates then erodes an image (a mask) with discs of the given radii: dilate N then erode N closes
// gaps and holes narrower than 2N; erode then dilate (`order: open`) removes specks.
#include <opencv2/imgproc.hpp>

#include "stages.hpp"

namespace vp::image {

namespace {

class Morphology final : public Stage {
 public:
  struct Settings {
    int dilate = 0, erode = 0;
    bool open_first = false;
  };

  static void declare(Contract& c) {
    c.doc(
        "Dilates, then erodes, an image with discs of the given radii (a closing when they are equal); with "
        "`order: open`, erodes first (an opening). 0 skips a step.");
    c.input<Image>("image", "Any image; usually a mask");
    c.output<Image>("image", "The image, dilated and eroded");
    c.param("dilate", &Settings::dilate, 0, "The dilation's radius, pixels").range(0, 1000);
    c.param("erode", &Settings::erode, 0, "The erosion's radius, pixels").range(0, 1000);
    c.choice("order", &Settings::open_first, false, {{"close", false}, {"open", true}},
             "close: dilate then erode; open: erode then dilate");
  }

  void open(const Params& p) override { s_ = p.settings<Settings>(); }

  void process(Context& ctx) override {
    // Each step writes a new image: the input is shared with other stages and is never changed.
    Image out{ctx.in<Image>("image").pixels};
    auto apply = [&](int radius, cv::MorphTypes op) {
      if (radius == 0) return;
      const cv::Mat disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * radius + 1, 2 * radius + 1});
      cv::Mat next;
      cv::morphologyEx(out.pixels, next, op, disc);
      out.pixels = next;
    };
    if (s_.open_first) {
      apply(s_.erode, cv::MORPH_ERODE);
      apply(s_.dilate, cv::MORPH_DILATE);
    } else {
      apply(s_.dilate, cv::MORPH_DILATE);
      apply(s_.erode, cv::MORPH_ERODE);
    }
    ctx.out("image", std::move(out));
  }

 private:
  Settings s_;
};

}  // namespace

void register_morphology(Registrar& r) { r.stage<Morphology>("image.Morphology"); }

}  // namespace vp::image
