// Example config:
//   - id: match
//     type: custom.NccMatch
//     in: {image: gray.image, template: tpl.image}
//     params: {min_score: 0.5}
//
// A matcher plugin in one file: normalised cross-correlation of a template (read once per run by
// io.ImageFile) over every item's image, reporting the best position and its score.
#include <opencv2/imgproc.hpp>
#include <vp/vp.hpp>

namespace {

class NccMatch final : public vp::Stage {
 public:
  struct Settings {
    double min_score = -1;
  };

  static void declare(vp::Contract& c) {
    c.doc("Finds a template in the image by normalised cross-correlation (cv::matchTemplate, TM_CCOEFF_NORMED).");
    c.input<vp::Image>("image", "The image to search (single-channel 8-bit)");
    c.input<vp::Image>("template", "The template (single-channel 8-bit, no larger than the image)");
    c.output<vp::Measurements>("match", "score in [-1, 1], and the best box x, y, w, h");
    c.param("min_score", &Settings::min_score, -1.0, "Below this score the item is reported with a warning")
        .range(-1.0, 1.0);
  }

  void open(const vp::Params& params) override { settings_ = params.settings<Settings>(); }

  void process(vp::Context& ctx) override {
    const cv::Mat& image = ctx.in<vp::Image>("image").pixels;
    const cv::Mat& tpl = ctx.in<vp::Image>("template").pixels;
    if (image.type() != CV_8UC1 || tpl.type() != CV_8UC1)
      throw vp::Error("image and template must be single-channel 8-bit");
    if (tpl.cols > image.cols || tpl.rows > image.rows) {
      throw vp::Error("the template (" + std::to_string(tpl.cols) + "x" + std::to_string(tpl.rows) +
                      ") is larger than the image (" + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                      ")");
    }
    cv::Mat scores;
    cv::matchTemplate(image, tpl, scores, cv::TM_CCOEFF_NORMED);
    double best = 0;
    cv::Point at;
    cv::minMaxLoc(scores, nullptr, &best, nullptr, &at);
    if (best < settings_.min_score) ctx.warn("best score " + std::to_string(best) + " is below min_score");
    ctx.out("match",
            vp::Measurements{}.add("score", best).add("x", at.x).add("y", at.y).add("w", tpl.cols).add("h", tpl.rows));
  }

 private:
  Settings settings_;
};

}  // namespace

VP_PLUGIN("custom_matcher", "0.1.0", "Example out-of-tree matcher: normalised cross-correlation", registrar) {
  registrar.stage<NccMatch>("custom.NccMatch");
}
