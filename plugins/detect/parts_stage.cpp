// Example config:
//   - id: detect
//     type: detect.Parts
//     in: {edges: edges.edges, contours: contour.contour, templates: templates.templates}   # per view, gathered
//     params: {mode: candidates, candidates: 3, alpha: 0.6, beta: 0.4, fusion: best_view}
//
// Which manual drawing a query set of photos shows: paper 000's two-stage matching (coarse cost1
// on outlines → k candidates → fine cost2 after the quadrant-corner homography; cost =
// α·cost1 + β·cost2) over every view of the set, the views fused. `mode: direct` runs the fine
// stage against every template instead (the paper's Table I). A view whose outline is not closed
// is left out (and named); the item fails only when no view is usable.
#include <tbb/parallel_for.h>
#include <optional>
#include <vp/recycling_pool.hpp>
#include <vp/types/image.hpp>

#include "stages.hpp"

namespace vp::detect {

namespace {

class Parts final : public Stage {
 public:
  // The parameters fill the detector's own settings (its homography limits keep their defaults).
  using Settings = DetectSettings;

  static void declare(Contract& c) {
    c.doc(
        "Decides which template (manual drawing) a query set of views shows, or 'unknown': coarse chamfer costs on "
        "outlines pick k candidates, the fine stage warps each view onto each candidate by the quadrant-corner "
        "homography and costs all edges; cost = alpha*cost1 + beta*cost2, fused over the views.");
    c.input<vp::Views<EdgeMap>>("edges", "Every view's edges (a map over the set's views)");
    c.input<vp::Views<Contour>>("contours", "Every view's outer contour, in the same order");
    c.input<PartTemplates>("templates", "The drawings to choose among (detect.Templates)");
    c.optional_input<vp::Views<Image>>(
        "images",
        "Every view's photo (vp.Views<vp.Image>): inside the part, edges a global threshold "
        "missed are found again with the part's own contrast");
    c.output<PartDetection>("detection", "The decision, its costs, robustness, IoU, candidates and deciding view");
    c.choice("mode", &Settings::direct, false, {{"candidates", false}, {"direct", true}},
             "candidates: coarse stage, then the fine stage on the k best (Table II); direct: the fine stage on "
             "every template (Table I)");
    c.param("candidates", &Settings::candidates, 3, "k: templates the coarse stage passes on").range(1, 1000);
    c.param("alpha", &Settings::alpha, 0.6, "Weight of cost1 (coarse) in the cost").range(0, 1);
    c.param("beta", &Settings::beta, 0.4, "Weight of cost2 (fine) in the cost").range(0, 1);
    c.choice("fusion", &Settings::fusion, Fusion::best_view, {{"best_view", Fusion::best_view}, {"mean", Fusion::mean}},
             "How the views' costs of a template are fused: the lowest, or the mean");
    c.param("mirror", &Settings::mirror, false,
            "Also match each view mirrored (parts made in mirror pairs); the coarse stage tries it, so candidates mode "
            "only");
    c.param("max_cost", &Settings::max_cost, 0.28, "A decision costing more is 'unknown'").range(0, 10);
    c.param("min_robustness", &Settings::min_robustness, 0.0,
            "A decision whose runner-up costs less than (1 + this) times as much is 'unknown'")
        .range(0, 100);
  }

  void open(const Params& p) override { settings_ = p.settings<Settings>(); }

  void process(Context& ctx) override {
    const auto& edges = ctx.in<vp::Views<EdgeMap>>("edges");
    const auto& contours = ctx.in<vp::Views<Contour>>("contours");
    const PartTemplates& templates = ctx.in<PartTemplates>("templates");
    if (edges.size() != contours.size()) {
      throw Error("detect.Parts: " + std::to_string(edges.size()) + " views of edges but " +
                  std::to_string(contours.size()) + " of contours");
    }
    const vp::Views<Image>* images = ctx.has("images") ? &ctx.in<vp::Views<Image>>("images") : nullptr;
    if (images != nullptr && images->size() != edges.size()) {
      throw Error("detect.Parts: " + std::to_string(edges.size()) + " views of edges but " +
                  std::to_string(images->size()) + " images");
    }
    PartDetection out;
    // Each view framed on its own core (two fields each, built into this instance's memory of the
    // items before: one pool per view position, so the parallel views never share one).
    if (pools_.size() < edges.size()) pools_.resize(edges.size());
    std::vector<FrameStorage> storage(edges.size());
    for (std::size_t i = 0; i < edges.size(); ++i) {
      storage[i] = {pools_[i].coarse.reusable(), pools_[i].fine.reusable()};
      if (!storage[i].coarse) {
        storage[i].coarse = pools_[i].coarse.keep(
            std::make_shared<fdcm::DirectionalCosts>(ShapeFrame::field_settings(templates.coarse)));
      }
      if (!storage[i].fine) {
        storage[i].fine =
            pools_[i].fine.keep(std::make_shared<fdcm::DirectionalCosts>(ShapeFrame::field_settings(templates.fine)));
      }
    }
    // A view that fails is left out, named.
    std::vector<std::optional<QueryView>> framed(edges.size());
    std::vector<std::string> errors(edges.size());
    tbb::parallel_for(std::size_t{0}, edges.size(), [&](std::size_t i) {
      try {
        PartShape shape = part_shape(edges[i], contours[i]);
        if (images != nullptr) add_inner_edges(shape, (*images)[i].pixels);
        framed[i] = frame_view(edges.view(i).name, std::move(shape), templates, std::move(storage[i]));
      } catch (const Error& e) {
        errors[i] = edges.view(i).path + ": " + e.what();
      }
    });
    std::vector<QueryView> views;
    for (std::size_t i = 0; i < edges.size(); ++i) {
      if (framed[i]) views.push_back(std::move(*framed[i]));
      if (!errors[i].empty()) out.view_errors.push_back(errors[i]);
    }
    if (views.empty()) {
      std::string why;
      for (const std::string& e : out.view_errors) why += "\n  " + e;
      throw Error("no view of the query set has a usable outline:" + why);
    }
    out.decision = detect(views, templates, settings_);
    for (const PartTemplate& t : templates.templates) out.parts.push_back(t.part);
    ctx.out("detection", std::move(out));
  }

 private:
  struct ViewPools {
    RecyclingPool<fdcm::DirectionalCosts> coarse{1}, fine{1};
  };
  DetectSettings settings_;
  std::vector<ViewPools> pools_;
};

}  // namespace

void register_parts(Registrar& r) { r.stage<Parts>("detect.Parts"); }

}  // namespace vp::detect
