// Example config:
//   - id: overlay
//     type: contour.Draw
//     in: {contour: contour.contour, edges: edges.edges, image: source.image}
//
// The picture of the paper's Fig. 3 b-c in one image: the photo dimmed, all edges in grey, the
// outer contour coloured by orientation.
#include <opencv2/imgproc.hpp>

#include "stages.hpp"

namespace vp::contour {

namespace {

class DrawStage final : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Draws a contour (coloured by orientation) over its edge map (grey) and, if given, the dimmed image.");
    c.input<Contour>("contour", "The contour to draw");
    c.optional_input<EdgeMap>("edges", "All edges, drawn in grey under the contour");
    c.optional_input<Image>("image", "Background (8-bit, 1 or 3 channels, the contour's size), dimmed");
    c.output<Image>("image", "8-bit BGR drawing, the contour's size");
    c.param("dim", 0.35, "Brightness kept of the background image").range(0.0, 1.0);
  }

  void open(const Params& p) override { dim_ = p.get<double>("dim"); }

  void process(Context& ctx) override {
    const Contour& contour = ctx.in<Contour>("contour");
    cv::Mat canvas = cv::Mat::zeros(contour.size, CV_8UC3);
    if (ctx.has("image")) {
      const cv::Mat& background = ctx.in<Image>("image").pixels;
      if (background.size() != contour.size) throw Error("input 'image' is " + size_text(background.size()) + ", the contour " + size_text(contour.size));
      if (background.depth() != CV_8U || (background.channels() != 1 && background.channels() != 3)) {
        throw Error("input 'image' must be 8-bit with 1 or 3 channels");
      }
      cv::Mat colour;
      if (background.channels() == 1) cv::cvtColor(background, colour, cv::COLOR_GRAY2BGR);
      else colour = background;
      colour.convertTo(canvas, CV_8UC3, dim_);
    }
    if (ctx.has("edges")) {
      const EdgeMap& edges = ctx.in<EdgeMap>("edges");
      if (edges.edges.size() != contour.size) throw Error("input 'edges' is " + size_text(edges.edges.size()) + ", the contour " + size_text(contour.size));
      canvas.setTo(cv::Scalar(110, 110, 110), edges.edges);
    }
    for (std::size_t i = 0; i < contour.points.size(); ++i) {
      canvas.at<cv::Vec3b>(contour.points[i]) = vision::orientation_colour(contour.orientations[i]);
    }
    ctx.out("image", Image{std::move(canvas), contour.path, contour.view});
  }

 private:
  static std::string size_text(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }
  double dim_ = 0.35;
};

}  // namespace

void register_draw(Registrar& r) { r.stage<DrawStage>("contour.Draw"); }

}  // namespace vp::contour
