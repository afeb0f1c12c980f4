// Example config:
//   - id: overlay
//     type: pose.Draw
//     in: {image: source.image, pose: pose.pose}
//
// The best view's drawing placed over the query, in green, with its viewpoint and cost.
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <vp/types/image.hpp>

#include "stages.hpp"

namespace vp::pose {

namespace {

class Draw final : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Draws the best view's lines over the query, with its viewpoint (theta, phi, psi) and cost.");
    c.input<Image>("image", "The query image");
    c.input<PoseEstimate>("pose", "pose.Search's estimate for it");
    c.output<Image>("image", "The query with the best view's lines over it");
  }

  void process(Context& ctx) override {
    const Image& image = ctx.in<Image>("image");
    const PoseEstimate& pose = ctx.in<PoseEstimate>("pose");
    cv::Mat out;
    if (image.pixels.channels() == 1) {
      cv::cvtColor(image.pixels, out, cv::COLOR_GRAY2BGR);
    } else {
      out = image.pixels.clone();
    }
    out = out * 0.6;  // dimmed, so that the lines stand out
    for (const LineSegment& s : pose.drawing.segments) {
      cv::line(out, s.a, s.b, cv::Scalar(60, 255, 60), 1, cv::LINE_AA);
    }
    char label[160];
    std::snprintf(label, sizeof label, "theta %.0f phi %.0f psi %.0f  cost %.3f", pose.theta, pose.phi, pose.psi,
                  pose.cost);
    cv::putText(out, label, {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(60, 255, 60), 1, cv::LINE_AA);
    ctx.out("image", Image{out});
  }
};

}  // namespace

void register_draw(Registrar& r) { r.stage<Draw>("pose.Draw"); }

}  // namespace vp::pose
