// Example config:
//   - id: overlay
//     type: detect.Draw
//     in: {views: source.views, detection: detect.detection, templates: templates.templates}
//
// The deciding view with the matched drawing warped onto it (its lines through the inverse of the
// detection's homography): green for a decision, red for "unknown" (then the nearest drawing),
// with the part's name and cost, and the drawing's four quadrant corners (Fig. 4) as yellow rings
// where the homography puts them.
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <vp/types/image.hpp>

#include "stages.hpp"

namespace vp::detect {

namespace {

class Draw final : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Draws the matched drawing over the deciding view, warped by the detection's homography.");
    c.input<vp::Views<Image>>("views", "The query set's images");
    c.input<PartDetection>("detection", "detect.Parts' decision");
    c.input<PartTemplates>("templates", "The drawings it chose among");
    c.output<Image>("image", "The deciding view with the drawing over it");
  }

  void process(Context& ctx) override {
    const auto& views = ctx.in<vp::Views<Image>>("views");
    const PartDetection& detection = ctx.in<PartDetection>("detection");
    const PartTemplates& templates = ctx.in<PartTemplates>("templates");
    const Decision& d = detection.decision;
    const std::string& view_name = d.views.at(static_cast<std::size_t>(d.best.view));
    const Image* image = nullptr;
    for (std::size_t i = 0; i < views.size(); ++i) {
      if (views.view(i).name == view_name) image = &views[i];
    }
    if (image == nullptr) throw Error("detect.Draw: the deciding view '" + view_name + "' is not among the images");
    cv::Mat out;
    if (image->pixels.channels() == 1) {
      cv::cvtColor(image->pixels, out, cv::COLOR_GRAY2BGR);
    } else {
      out = image->pixels.clone();
    }
    out = out * 0.6;  // dimmed, so that the lines stand out
    const PartTemplate& t = templates.templates.at(static_cast<std::size_t>(d.best.template_index));
    const cv::Matx33d to_view = d.best.homography.H.inv();
    const bool unknown = d.part == "unknown";
    const cv::Vec3b colour = unknown ? cv::Vec3b(40, 40, 255) : cv::Vec3b(60, 255, 60);
    for (const cv::Point2f& p : t.shape.edges.points) {
      const cv::Vec3d q = to_view * cv::Vec3d(p.x, p.y, 1);
      if (q[2] <= 0) continue;
      const cv::Point at(static_cast<int>(std::lround(q[0] / q[2])), static_cast<int>(std::lround(q[1] / q[2])));
      if (at.inside(cv::Rect({0, 0}, out.size()))) cv::circle(out, at, 1, colour, cv::FILLED);
    }
    // The drawing's four quadrant corners (paper 000, Fig. 4) where the final H puts them, whichever
    // start it was refined from.
    if (t.quadrant && t.quadrant->quadrants.problem.empty()) {
      for (const cv::Point2f& corner : t.quadrant->quadrants.points) {
        const cv::Vec3d q = to_view * cv::Vec3d(corner.x, corner.y, 1);
        if (q[2] > 0)
          cv::circle(out, cv::Point2d(q[0] / q[2], q[1] / q[2]), 6, cv::Scalar(0, 220, 255), 2, cv::LINE_AA);
      }
    }
    char label[160];
    std::snprintf(label, sizeof label, "%s%s%s  cost %.3f", d.part.c_str(), unknown ? " - nearest " : "",
                  unknown ? t.part.c_str() : "", d.best.cost);
    cv::putText(out, label, {8, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(colour), 2, cv::LINE_AA);
    ctx.out("image", Image{out});
  }
};

}  // namespace

void register_draw(Registrar& r) { r.stage<Draw>("detect.Draw"); }

}  // namespace vp::detect
