// Example config:
//   - id: drawn
//     type: voxel.DrawHull
//     in: {grid: hull.grid, views: source.views, cameras: cameras.cameras}
//     params: {view: 0}
//
// The hull drawn over one of the item's photos: its voxels' projection tinted red, its outline
// in red, so that a user sees at a glance where it is wider than the object.
#include <opencv2/imgproc.hpp>

#include "stages.hpp"
#include "visual_hull.hpp"

namespace vp::voxel {

namespace {

class DrawHull final : public Stage {
 public:
  struct Settings {
    int view = 0;
  };

  static void declare(Contract& c) {
    c.doc("Draws a hull's voxels (their projected squares, tinted, with their outline) over one of the item's views.");
    c.input<VoxelGrid>("grid", "The hull's occupancy (voxel.VisualHull)");
    c.input<Views<Image>>("views", "The item's photos (source.views)");
    c.input<Cameras>("cameras", "Their cameras (io.Cameras)");
    c.output<Image>("image", "The view with the hull drawn over it");
    c.param("view", &Settings::view, 0, "Which of the item's views to draw on (0: the first)").range(0, 65535);
  }

  void open(const Params& p) override { s_ = p.settings<Settings>(); }

  void process(Context& ctx) override {
    auto [camera, canvas] = view_to_draw_on(ctx.in<Views<Image>>("views"), static_cast<std::size_t>(s_.view),
                                            ctx.in<Cameras>("cameras"), "voxel.DrawHull");
    const cv::Mat inside = project_hull(ctx.in<VoxelGrid>("grid"), camera, canvas.size());
    cv::Mat tinted = canvas.clone();
    tinted.setTo(cv::Scalar(40, 40, 230), inside);
    cv::addWeighted(canvas, 0.6, tinted, 0.4, 0, canvas);
    std::vector<std::vector<cv::Point>> outline;
    cv::findContours(inside, outline, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    cv::drawContours(canvas, outline, -1, cv::Scalar(40, 40, 255), 2, cv::LINE_AA);
    ctx.out("image", Image{canvas});
  }

 private:
  Settings s_;
};

}  // namespace

void register_draw_hull(Registrar& r) { r.stage<DrawHull>("voxel.DrawHull"); }

}  // namespace vp::voxel
