// Example config:
//   - id: overlay
//     type: fdcm.Draw
//     in: {image: source.image, detections: match.detections, templates: templates.templates}
//     params: {show: 5}
//
// The query with the best detections' templates drawn where they matched, best in green.
#include <opencv2/imgproc.hpp>

#include "gray8.hpp"
#include "stages.hpp"

namespace vp::fdcm {

namespace {

class DrawStage final : public Stage {
 public:
  struct Settings {
    int show = 5;
    double dim = 0.5;
  };

  static void declare(Contract& c) {
    c.doc(
        "Draws the matched templates over the dimmed query: the best in green, the others in orange, with box and "
        "cost.");
    c.input<Image>("image", "The query image (any layout edges.Canny accepts)");
    c.input<Detections>("detections", "What fdcm.Match found");
    c.input<TemplateSet>("templates", "The templates the detections refer to");
    c.output<Image>("image", "8-bit BGR drawing, the query's size");
    c.param("show", &Settings::show, 5, "How many detections to draw, best first").range(0, 1000);
    c.param("dim", &Settings::dim, 0.5, "Brightness kept of the query").range(0.0, 1.0);
  }

  void open(const Params& p) override { s_ = p.settings<Settings>(); }

  void process(Context& ctx) override {
    const Image& query = ctx.in<Image>("image");
    const Detections& found = ctx.in<Detections>("detections");
    const TemplateSet& templates = ctx.in<TemplateSet>("templates");
    cv::Mat gray = edges::to_gray8(query.pixels), canvas;
    gray.convertTo(gray, CV_8U, s_.dim);
    cv::cvtColor(gray, canvas, cv::COLOR_GRAY2BGR);
    const int n = std::min<int>(s_.show, static_cast<int>(found.detections.size()));
    for (int i = n - 1; i >= 0; --i) {  // best drawn last, on top
      const Detection& d = found.detections[static_cast<std::size_t>(i)];
      if (d.template_index < 0 || d.template_index >= static_cast<int>(templates.templates.size())) {
        throw Error("detection refers to template " + std::to_string(d.template_index) + ", the set has " +
                    std::to_string(templates.templates.size()));
      }
      const cv::Scalar colour = i == 0 ? cv::Scalar(60, 230, 60) : cv::Scalar(0, 140, 255);
      cv::rectangle(canvas, d.box, colour * 0.6, 1);
      for (const LineSegment& s : templates.templates[static_cast<std::size_t>(d.template_index)].lines.segments) {
        const cv::Vec3d a = {s.a.x, s.a.y, 1}, b = {s.b.x, s.b.y, 1};
        const cv::Vec2d pa = d.to_query * a, pb = d.to_query * b;
        cv::line(canvas, cv::Point(cvRound(pa[0]), cvRound(pa[1])), cv::Point(cvRound(pb[0]), cvRound(pb[1])), colour,
                 2, cv::LINE_AA);
      }
      char label[64];
      std::snprintf(label, sizeof label, "%.3f", d.cost);
      cv::putText(canvas, label, d.box.tl() + cv::Point(2, 14), cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1, cv::LINE_AA);
    }
    ctx.out("image", Image{std::move(canvas)});
  }

 private:
  Settings s_;
};

}  // namespace

void register_draw(Registrar& r) { r.stage<DrawStage>("fdcm.Draw"); }

}  // namespace vp::fdcm
