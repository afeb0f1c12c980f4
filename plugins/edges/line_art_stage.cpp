// Example config:
//   - id: drawing
//     type: edges.FromLineArt
//     in: {image: source.image}
//     params: {polarity: auto, threshold: 128, thin: true}
//
// A manual's line drawing, or an edge map made elsewhere (such as the FDCM demo's *_edges.pgm,
// where any non-zero pixel is an edge: set threshold 0), taken as an edge map directly.
#include "gray8.hpp"
#include "line_art.hpp"
#include "stages.hpp"

namespace vp::edges {

namespace {

class LineArtStage final : public Stage {
 public:
  using Settings = LineArtSettings;

  static void declare(Contract& c) {
    c.doc(
        "Takes line art (dark lines on light) or an edge map (bright on dark) as an edge map: thresholds the ink, "
        "thins lines to one pixel (Zhang-Suen), orients each pixel along its line.");
    c.input<Image>("image", "1, 3 or 4 channels of 8U, 16U (scaled to 8 bits) or 32F (0..1)");
    c.output<EdgeMap>("edges", "The one-pixel-wide edge map with orientations");
    c.choice(
        "polarity", &Settings::polarity, Polarity::automatic,
        {{"auto", Polarity::automatic}, {"dark_lines", Polarity::dark_lines}, {"bright_lines", Polarity::bright_lines}},
        "dark_lines, bright_lines, or auto (dark lines when the median level is >= 128)");
    c.param("threshold", &Settings::threshold, 128,
            "Ink is darker (dark_lines) or brighter (bright_lines) than this level")
        .range(0, 255);
    c.param("thin", &Settings::thin, true, "Thin lines to one pixel (Zhang-Suen)");
    c.param("orientation_radius", &Settings::orientation_radius, 3,
            "Orientation from the line pixels within this many pixels (after thinning)")
        .range(1, 20);
  }

  void open(const Params& p) override { s_ = p.settings<Settings>(); }

  void process(Context& ctx) override {
    LineArtResult result = line_art_edges(to_gray8(ctx.in<Image>("image").pixels), s_);
    if (cv::countNonZero(result.map.edges) == 0) {
      ctx.warn(
          std::string("no line pixels found (") +
          (result.polarity == Polarity::dark_lines ? "dark lines: nothing darker" : "bright lines: nothing brighter") +
          " than threshold " + std::to_string(s_.threshold) + ")");
    }
    ctx.out("edges", std::move(result.map));
  }

 private:
  Settings s_;
};

}  // namespace

void register_line_art(Registrar& r) { r.stage<LineArtStage>("edges.FromLineArt"); }

}  // namespace vp::edges
