// Example config:
//   - id: drawn
//     type: assembly.Draw
//     in: {views: source.views, cameras: cameras.cameras, state: state.state}
//     params: {assembly: "${assembly}", view: 0}
//
// The assembly graph and an item's state drawn over one of its views: each part's outline (the
// convex hull of its projected vertices), the contacts as lines between the parts' centres, and
// each part's verdict by colour.
#include <vtkPoints.h>

#include <opencv2/imgproc.hpp>
#include <vp/vision/cameras.hpp>

#include "assembly_model.hpp"
#include "assembly_state_payload.hpp"
#include "stage_inputs.hpp"
#include "stages.hpp"

namespace vp::assembly {

namespace {

// BGR: found present, found absent, and (with a truth) the two mistakes.
const cv::Scalar kPresent(80, 200, 80), kAbsent(150, 150, 150), kFalsePresent(0, 165, 255), kMissed(60, 60, 230);

class Draw final : public Stage {
 public:
  struct Settings {
    std::string assembly;
    int view = 0;
  };

  static void declare(Contract& c) {
    c.doc(
        "Draws the assembly graph and an item's state over one of its views: part outlines and the contacts between "
        "part centres, green for present, grey for absent, and with a truth orange for a part found present that is "
        "not, red for one missed.");
    c.input<Views<Image>>("views", "The item's photos (source.views)");
    c.input<Cameras>("cameras", "Their cameras (io.Cameras)");
    c.input<AssemblyState>("state", "The item's state (assembly.State)");
    c.optional_input<RigidPose>("pose", "The assembly's pose for this item, as assembly.State was given it");
    c.output<Image>("image", "The view with the graph and the state drawn over it");
    c.required_param("assembly", &Settings::assembly, "The assembly file assembly.State read")
        .must_exist(PathKind::file);
    c.param("view", &Settings::view, 0, "Which of the item's views to draw on (0: the first)").range(0, 65535);
  }

  void open(const Params& p) override {
    s_ = p.settings<Settings>();
    model_ = std::make_unique<AssemblyModel>(read_assembly(s_.assembly));
  }

  void process(Context& ctx) override {
    const AssemblyState& state = ctx.in<AssemblyState>("state");
    if (state.parts.size() != model_->parts.size()) {
      throw Error("assembly.Draw: the state has " + std::to_string(state.parts.size()) + " parts, " + s_.assembly +
                  " " + std::to_string(model_->parts.size()));
    }
    auto [listed, canvas] = voxel::view_to_draw_on(ctx.in<Views<Image>>("views"), static_cast<std::size_t>(s_.view),
                                                   ctx.in<Cameras>("cameras"), "assembly.Draw");
    const Camera camera = ctx.has("pose") ? seeing_posed(listed, *model_, ctx.in<RigidPose>("pose")) : listed;
    canvas *= 0.6;  // dimmed, so that the drawing stands out
    const cv::Matx34d P = camera.projection();
    // A point behind the camera is put far off the image rather than divided through.
    auto project = [&](const double X[3]) {
      const cv::Vec3d h = P * cv::Vec4d(X[0], X[1], X[2], 1);
      if (!(h[2] > 1e-9)) return cv::Point2f(-1e4f, -1e4f);
      return cv::Point2f(static_cast<float>(h[0] / h[2]), static_cast<float>(h[1] / h[2]));
    };
    std::vector<cv::Point2f> centres;
    for (std::size_t i = 0; i < model_->parts.size(); ++i) {
      vtkPoints* points = model_->parts[i].mesh.triangles->GetPoints();
      std::vector<cv::Point2f> projected;
      for (vtkIdType k = 0; k < points->GetNumberOfPoints(); ++k) projected.push_back(project(points->GetPoint(k)));
      std::vector<cv::Point2f> hull;
      cv::convexHull(projected, hull);
      std::vector<cv::Point> outline(hull.begin(), hull.end());
      const int p = static_cast<int>(i);
      const bool found = state.choice.state.contains(p);
      const bool right = !state.truth || state.truth->contains(p) == found;
      const cv::Scalar colour = right ? (found ? kPresent : kAbsent) : (found ? kFalsePresent : kMissed);
      cv::polylines(canvas, outline, true, colour, found ? 2 : 1, cv::LINE_AA);
      centres.push_back(project(model_->parts[i].mesh.centre.data()));
    }
    for (const auto& [a, b] : model_->graph.edges()) {
      cv::line(canvas, centres[static_cast<std::size_t>(a)], centres[static_cast<std::size_t>(b)],
               cv::Scalar(230, 230, 230), 1, cv::LINE_AA);
    }
    for (std::size_t i = 0; i < centres.size(); ++i) {
      const bool found = state.choice.state.contains(static_cast<int>(i));
      cv::circle(canvas, centres[i], 5, found ? kPresent : kAbsent, cv::FILLED, cv::LINE_AA);
      cv::putText(canvas, model_->parts[i].name, centres[i] + cv::Point2f(7, 4), cv::FONT_HERSHEY_SIMPLEX, 0.35,
                  cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    }
    ctx.out("image", Image{canvas});
  }

 private:
  Settings s_;
  std::unique_ptr<AssemblyModel> model_;
};

}  // namespace

void register_draw(Registrar& r) { r.stage<Draw>("assembly.Draw"); }

}  // namespace vp::assembly
