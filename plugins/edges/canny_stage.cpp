// Example config:
//   - id: edges
//     type: edges.Canny
//     in: {image: source.image}
//     params: {sigma: 1.4, median: 3, low: 40, high: 120}
//
// The paper's edge step (section III-A): grayscale, Gaussian, optional median against
// salt-and-pepper noise, Canny. Each edge pixel keeps the orientation of its edge. `colour: true`
// takes a colour photo's gradient from the channel that changes most at each pixel instead of
// the grey level (a part and a background of one brightness but of different hues).
#include <cstdio>

#include "canny.hpp"
#include "gray8.hpp"
#include "stages.hpp"

namespace vp::edges {

namespace {

class CannyStage final : public Stage {
 public:
  using Settings = CannySettings;

  static void declare(Contract& c) {
    c.doc(
        "Canny edges of a photo, after Gaussian and optional median smoothing, with each edge pixel's orientation "
        "(from the same Sobel gradient, turned along the edge, in [0, pi)).");
    c.input<Image>("image", "1, 3 or 4 channels of 8U, 16U (scaled to 8 bits) or 32F (0..1)");
    c.output<EdgeMap>("edges", "The edge map with orientations");
    c.output<Measurements>("stats", "low and high thresholds used, edge_pixels");
    c.param("sigma", &Settings::sigma, 1.0, "Gaussian standard deviation in pixels; 0 = no Gaussian").range(0.0, 50.0);
    c.param("ksize", &Settings::gaussian_ksize, 0, "Gaussian kernel size (odd); 0 = derived from sigma").range(0, 255);
    c.param("median", &Settings::median_ksize, 0, "Median filter size after the Gaussian (odd; 0 = none)")
        .range(0, 255);
    c.param("low", &Settings::low, 50.0, "Canny low threshold on the gradient magnitude").range(0.0, 10000.0);
    c.param("high", &Settings::high, 150.0, "Canny high threshold on the gradient magnitude").range(0.0, 10000.0);
    c.param("l2_gradient", &Settings::l2_gradient, true, "Gradient magnitude sqrt(gx^2 + gy^2) instead of |gx| + |gy|");
    c.param("auto_threshold", &Settings::auto_threshold, false,
            "Derive low/high from the smoothed image's median m: (1 -/+ auto_spread) * m");
    c.param("auto_spread", &Settings::auto_spread, 0.33, "Spread around the median for auto_threshold").range(0.0, 1.0);
    c.param("colour", &Settings::colour, false,
            "A colour image's gradient from the channel that changes most at each pixel, not from its grey level");
    c.rule<Settings>("ksize is odd or 0", [](const Settings& s) { return odd_or_zero("ksize", s.gaussian_ksize); });
    c.rule<Settings>("median is odd or 0", [](const Settings& s) { return odd_or_zero("median", s.median_ksize); });
    c.rule<Settings>("ksize needs a Gaussian (sigma > 0)", [](const Settings& s) -> ParamProblem {
      if (s.gaussian_ksize != 0 && s.sigma == 0) return {"ksize", "is set but 'sigma' is 0 (no Gaussian)"};
      return {};
    });
    c.rule<Settings>("low is not above high (unless auto_threshold)", [](const Settings& s) -> ParamProblem {
      if (!s.auto_threshold && s.low > s.high) {
        char text[96];
        std::snprintf(text, sizeof text, "%g is above 'high' (%g)", s.low, s.high);
        return {"low", text};
      }
      return {};
    });
  }

  void open(const Params& p) override { s_ = p.settings<Settings>(); }

  void process(Context& ctx) override {
    const cv::Mat& pixels = ctx.in<Image>("image").pixels;
    CannyResult result = canny_edges(s_.colour ? to_8bit(pixels) : to_gray8(pixels), s_);
    const int count = cv::countNonZero(result.map.edges);
    if (count == 0) {
      char thresholds[96];
      std::snprintf(thresholds, sizeof thresholds, "low %g, high %g%s", result.low, result.high,
                    s_.auto_threshold ? ", from the median level" : "");
      ctx.warn(std::string("no edges found: a uniform image, or thresholds (") + thresholds + ") above every gradient");
    }
    ctx.out("stats", Measurements{}.add("low", result.low).add("high", result.high).add("edge_pixels", count));
    ctx.out("edges", std::move(result.map));
  }

 private:
  Settings s_;
};

}  // namespace

void register_canny(Registrar& r) { r.stage<CannyStage>("edges.Canny"); }

}  // namespace vp::edges
