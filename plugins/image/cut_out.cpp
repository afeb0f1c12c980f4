// Example config:
//   - {id: page, type: io.ImageFile, params: {path: "${page}", mode: grayscale}}
//   - {id: regions, type: io.ImageFile, params: {path: "${mask}", mode: color}}
//   - id: drawing
//     type: image.CutOut
//     in: {image: page.image, mask: regions.image}
//     params: {colour: "00FF4A", margin: 4}
//
// One region of an image, cut out by a mask: a part's drawing out of a manual page whose regions
// are painted one colour each. Outside the region the pixels become the background; the result
// is cropped to the region's bounding box plus a margin.
#include <algorithm>
#include <cstdlib>
#include <opencv2/imgproc.hpp>

#include "stages.hpp"

namespace vp::image {

namespace {

// "00FF4A" or "#00FF4A" as BGR; false when it is neither.
bool parse_hex_colour(std::string text, cv::Vec3b& bgr) {
  if (!text.empty() && text[0] == '#') text.erase(0, 1);
  if (text.size() != 6 || text.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos) return false;
  const unsigned long rgb = std::strtoul(text.c_str(), nullptr, 16);
  bgr = cv::Vec3b(static_cast<uchar>(rgb & 0xFF), static_cast<uchar>((rgb >> 8) & 0xFF),
                  static_cast<uchar>((rgb >> 16) & 0xFF));
  return true;
}

class CutOut final : public Stage {
 public:
  struct Settings {
    std::string colour;
    int tolerance = 10, margin = 4, background = 255;
  };

  static void declare(Contract& c) {
    c.doc(
        "Cuts one region out of an image by a mask: where the mask has the given colour (a colour-coded region "
        "mask, such as a manual page's parts), or is non-zero (a single-channel mask). The rest becomes the "
        "background; the result is cropped to the region's bounding box plus a margin.");
    c.input<Image>("image", "The image (e.g. a manual page), 8-bit");
    c.input<Image>("mask", "Same size: colour-coded regions (BGR, read with mode: color) or a single-channel mask");
    c.output<Image>("image", "The region, cropped");
    c.output<Measurements>("region", "x, y, width, height of the crop in the image, and the region's pixels");
    c.param("colour", &Settings::colour, "",
            "The region's colour in a colour mask, as hex RGB (00FF4A); empty for a single-channel mask");
    c.param("tolerance", &Settings::tolerance, 10, "Largest difference per channel from the colour").range(0, 255);
    c.param("margin", &Settings::margin, 4, "Pixels kept around the region's bounding box").range(0, 10000);
    c.param("background", &Settings::background, 255, "The grey level outside the region").range(0, 255);
    c.rule<Settings>("the colour is six hex digits, or empty", [](const Settings& s) -> ParamProblem {
      cv::Vec3b unused;
      if (!s.colour.empty() && !parse_hex_colour(s.colour, unused))
        return {"colour", "must be six hex digits of RGB (as 00FF4A), got '" + s.colour + "'"};
      return {};
    });
  }

  void open(const Params& p) override {
    s_ = p.settings<Settings>();
    has_colour_ = parse_hex_colour(s_.colour, colour_);
  }

  void process(Context& ctx) override {
    const cv::Mat& image = ctx.in<Image>("image").pixels;
    const cv::Mat& mask = ctx.in<Image>("mask").pixels;
    if (image.empty() || image.depth() != CV_8U) throw Error("image.CutOut needs an 8-bit image");
    if (mask.size() != image.size()) {
      throw Error("the mask is " + std::to_string(mask.cols) + "x" + std::to_string(mask.rows) + ", the image " +
                  std::to_string(image.cols) + "x" + std::to_string(image.rows) + ": they must be the same size");
    }
    cv::Mat region;
    if (has_colour_) {
      if (mask.type() != CV_8UC3) throw Error("a colour to cut out needs a colour mask (read it with mode: color)");
      const cv::Scalar lo(std::max(0, colour_[0] - s_.tolerance), std::max(0, colour_[1] - s_.tolerance),
                          std::max(0, colour_[2] - s_.tolerance));
      const cv::Scalar hi(std::min(255, colour_[0] + s_.tolerance), std::min(255, colour_[1] + s_.tolerance),
                          std::min(255, colour_[2] + s_.tolerance));
      cv::inRange(mask, lo, hi, region);
    } else {
      if (mask.channels() != 1) throw Error("a colour mask needs the colour of the region to cut out (param colour)");
      region = mask != 0;
    }
    const int pixels = cv::countNonZero(region);
    if (pixels == 0) throw Error("the mask has no pixel of the region" + (has_colour_ ? " " + s_.colour : ""));
    const cv::Rect box =
        (cv::boundingRect(region) + cv::Size(2 * s_.margin, 2 * s_.margin) - cv::Point(s_.margin, s_.margin)) &
        cv::Rect({0, 0}, image.size());
    Image out;
    out.pixels = cv::Mat(box.size(), image.type(), cv::Scalar::all(s_.background));
    image(box).copyTo(out.pixels, region(box));
    ctx.out("image", std::move(out));
    ctx.out("region", Measurements{}
                          .add("x", box.x)
                          .add("y", box.y)
                          .add("width", box.width)
                          .add("height", box.height)
                          .add("pixels", pixels));
  }

 private:
  Settings s_;
  bool has_colour_ = false;
  cv::Vec3b colour_;
};

}  // namespace

void register_cut_out(Registrar& r) { r.stage<CutOut>("image.CutOut"); }

}  // namespace vp::image
