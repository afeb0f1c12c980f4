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
  struct Settings {
    double dim = 0.35;
  };

  static void declare(Contract& c) {
    c.doc("Draws a contour (coloured by orientation) over its edge map (grey) and, if given, the dimmed image.");
    c.input<Contour>("contour", "The contour to draw");
    c.optional_input<EdgeMap>("edges", "All edges, drawn in grey under the contour");
    c.optional_input<Image>("image",
                            "Background (the contour's size; 1, 3 or 4 channels of 8U, 16U or 32F 0..1), dimmed");
    c.output<Image>("image", "8-bit BGR drawing, the contour's size");
    c.param("dim", &Settings::dim, 0.35, "Brightness kept of the background image").range(0.0, 1.0);
  }

  void open(const Params& p) override { dim_ = p.settings<Settings>().dim; }

  void process(Context& ctx) override {
    const Contour& contour = ctx.in<Contour>("contour");
    if (std::string problem = contour_problem(contour); !problem.empty()) throw Error(problem);
    cv::Mat canvas = cv::Mat::zeros(contour.size, CV_8UC3);
    if (ctx.has("image")) {
      const cv::Mat& background = ctx.in<Image>("image").pixels;
      if (background.size() != contour.size)
        throw Error("input 'image' is " + size_text(background.size()) + ", the contour " + size_text(contour.size));
      canvas = dimmed_bgr(background, dim_);
    }
    if (ctx.has("edges")) {
      const EdgeMap& edges = ctx.in<EdgeMap>("edges");
      if (std::string problem = edge_map_problem(edges); !problem.empty()) throw Error(problem);
      if (edges.edges.size() != contour.size)
        throw Error("input 'edges' is " + size_text(edges.edges.size()) + ", the contour " + size_text(contour.size));
      canvas.setTo(cv::Scalar(110, 110, 110), edges.edges);
    }
    for (std::size_t i = 0; i < contour.points.size(); ++i) {
      canvas.at<cv::Vec3b>(contour.points[i]) = vision::orientation_colour(contour.orientations[i]);
    }
    ctx.out("image", Image{std::move(canvas)});
  }

 private:
  // The background as 8-bit BGR at `dim` of its brightness.
  static cv::Mat dimmed_bgr(const cv::Mat& image, double dim) {
    const int channels = image.channels();
    if (channels != 1 && channels != 3 && channels != 4)
      throw Error("input 'image' has " + std::to_string(channels) + " channels (1, 3 or 4)");
    double scale = dim;
    switch (image.depth()) {
      case CV_8U: break;
      case CV_16U: scale /= 257.0; break;
      case CV_32F: scale *= 255.0; break;
      default: throw Error(std::string("input 'image' has depth ") + depth_name(image.depth()) + " (8U, 16U or 32F)");
    }
    cv::Mat depth8, bgr;
    image.convertTo(depth8, CV_8U, scale);
    if (channels == 3) return depth8;
    cv::cvtColor(depth8, bgr, channels == 1 ? cv::COLOR_GRAY2BGR : cv::COLOR_BGRA2BGR);
    return bgr;
  }
  static std::string size_text(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }
  double dim_ = 0.35;
};

}  // namespace

void register_draw(Registrar& r) { r.stage<DrawStage>("contour.Draw"); }

}  // namespace vp::contour
