// Example config:
//   - id: state
//     type: assembly.State
//     in: {silhouettes: silhouette.image, cameras: cameras.cameras}   # silhouette: a stage in a map over the views
//     params: {assembly: "${assembly}", evidence: hull, misses: 1, presence: 0.9, truth: "${truth}"}
//
// Which of an assembly's parts a set of calibrated views shows (paper 001, without its networks):
// the views' silhouettes pooled over a grid about the assembly, each part scored by the evidence
// over its own voxels (state_estimate.hpp), and the best valid (connected) state; with a truth
// file, the paper's assembly accuracy.
#include <yaml-cpp/yaml.h>

#include <map>
#include <vp/vision/cameras.hpp>
#include <vp/vision/rigid_pose.hpp>
#include <vp/vision/voxel_grid.hpp>

#include "assembly_model.hpp"
#include "assembly_state_payload.hpp"
#include "part_voxels.hpp"
#include "stage_inputs.hpp"
#include "stages.hpp"
#include "valid_states.hpp"

namespace vp::assembly {

namespace {

// The items of a truth file, each mapped to the parts present, [name, ...].
std::map<std::string, PartSet> truth_of(const YAML::Node& root, const std::string& file, const AssemblyGraph& graph) {
  if (!root.IsMap()) throw Error("truth file " + file + ": must map item names to lists of present parts");
  std::map<std::string, PartSet> out;
  for (const auto& item : root) {
    const std::string where = "truth file " + file + ":" + std::to_string(item.second.Mark().line + 1) + ": ";
    if (!item.first.IsScalar()) throw Error(where + "an item's name must be text");
    if (!item.second.IsSequence()) throw Error(where + "item '" + item.first.Scalar() + "' must list its parts");
    PartSet present;
    for (const YAML::Node& name : item.second) {
      const int p = name.IsScalar() ? graph.find(name.Scalar()) : -1;
      if (p < 0) throw Error(where + "'" + (name.IsScalar() ? name.Scalar() : "?") + "' is no part of the assembly");
      present.insert(p);
    }
    out[item.first.Scalar()] = present;
  }
  return out;
}

// The truth file's items, or none when no file is given.
std::map<std::string, PartSet> read_truth(const std::string& file, const AssemblyGraph& graph) {
  if (file.empty()) return {};
  try {
    return truth_of(YAML::LoadFile(file), file, graph);
  } catch (const YAML::Exception& e) {  // malformed, or a node of another shape than the checks expect
    throw Error("truth file " + file + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

class State final : public Stage {
 public:
  struct Settings {
    std::string assembly, truth;
    int resolution = 96, misses = 1;
    double presence = 0.9;
    Evidence evidence = Evidence::hull;
    std::int64_t exact_limit = 1'000'000;
  };

  static void declare(Contract& c) {
    c.doc(
        "Which parts of an assembly calibrated views show: their silhouettes pooled over a grid about the assembly, "
        "each part scored over its own voxels — the fraction inside all but `misses` of the silhouettes that see them "
        "(hull), or their mean (the paper's averaged per-view confidences) — and the valid (connected) state that "
        "best keeps the parts scoring above `presence`: every valid state compared when they are few enough, else a "
        "greedy search. With a truth file, the accuracy (the fraction of parts classified right).");
    c.input<Views<Image>>("silhouettes", "One silhouette per view: 255 (8-bit) or 1.0 (float) on the assembly");
    c.input<Cameras>("cameras", "The views' cameras, matched by view name (io.Cameras)");
    c.optional_input<RigidPose>("pose",
                                "The assembly frame's pose in the world for this item (geom.RigidRansac), instead of "
                                "the assembly file's `pose`");
    c.output<AssemblyState>("state", "present, absent, scores per part, accuracy and misclassified with a truth");
    c.output<VoxelGrid>("evidence", "The mean-pooled silhouettes over the assembly's grid");
    c.required_param("assembly", &Settings::assembly, "The assembly file: parts, meshes, contacts (docs/multiview.md)")
        .must_exist(PathKind::file);
    c.param("truth", &Settings::truth, "",
            "A YAML file mapping item names to the parts present, for the accuracy; empty: none")
        .must_exist(PathKind::file);
    c.param("resolution", &Settings::resolution, 96, "Voxels along the assembly's longest side").range(4, 512);
    c.choice("evidence", &Settings::evidence, Evidence::hull, {{"hull", Evidence::hull}, {"mean", Evidence::mean}},
             "A part's score: the fraction of its voxels inside all but `misses` silhouettes (hull), or the mean "
             "over its voxels of the fraction of silhouettes they are inside (mean, the paper's)");
    c.param("misses", &Settings::misses, 1, "hull: the silhouettes a present part's voxel may fall outside of")
        .range(0, 1000);
    c.param("presence", &Settings::presence, 0.9, "A part scoring above this is present").range(0.0, 1.0);
    c.param("exact_limit", &Settings::exact_limit, std::int64_t{1'000'000},
            "Compare every valid state when there are at most this many; else search greedily")
        .range(std::int64_t{1}, std::int64_t{1'000'000'000});
  }

  void open(const Params& p) override {
    s_ = p.settings<Settings>();
    model_ = std::make_unique<AssemblyModel>(read_assembly(s_.assembly));
    truth_ = read_truth(s_.truth, model_->graph);
    // Whether every valid state can be compared depends on the graph alone: counted once.
    exact_ = for_each_valid_state_within(
                 model_->graph, [](const PartSet&) {}, s_.exact_limit)
                 .has_value();
    voxel::Box box = model_->box();
    const double pad = std::max({box.hi[0] - box.lo[0], box.hi[1] - box.lo[1], box.hi[2] - box.lo[2]}) * 0.02;
    box.lo -= cv::Vec3d::all(pad);
    box.hi += cv::Vec3d::all(pad);
    grid_ = voxel::grid_over(box, s_.resolution);
    for (const Part& part : model_->parts) {
      voxels_.push_back(part_voxels(part.mesh, grid_));
      if (voxels_.back().empty()) {
        throw Error("assembly.State: part '" + part.name + "' of " + s_.assembly + " has no voxel on the grid");
      }
    }
  }

  void process(Context& ctx) override {
    const auto& images = ctx.in<Views<Image>>("silhouettes");
    std::vector<voxel::FeatureView> views =
        voxel::views_with_cameras(images, ctx.in<Cameras>("cameras"), "assembly.State");
    if (ctx.has("pose")) {
      // The grid and the parts' voxels stay where the file put the assembly; the cameras move.
      for (voxel::FeatureView& v : views) v.camera = seeing_posed(v.camera, *model_, ctx.in<RigidPose>("pose"));
    }
    VoxelGrid evidence = voxel::back_project(grid_, views, voxel::Pooling::mean);
    AssemblyState state;
    for (const Part& part : model_->parts) state.parts.push_back(part.name);
    state.evidence = part_evidence(evidence, voxels_, {s_.evidence, s_.misses});
    std::vector<double> scores;
    for (const PartEvidence& e : state.evidence) scores.push_back(e.score);
    state.presence = s_.presence;
    state.choice = best_valid_state(model_->graph, scores, s_.presence, exact_ ? s_.exact_limit : 0);
    if (!s_.truth.empty()) {
      if (const auto it = truth_.find(ctx.item().key); it != truth_.end()) {
        state.truth = it->second;
        state.accuracy = assembly_accuracy(state.choice.state, it->second, model_->graph.size());
      } else {
        ctx.warn("assembly.State: " + s_.truth + " gives no truth for item '" + ctx.item().key + "'");
      }
    }
    ctx.out("state", std::move(state));
    ctx.out("evidence", std::move(evidence));
  }

 private:
  Settings s_;
  std::unique_ptr<AssemblyModel> model_;
  std::map<std::string, PartSet> truth_;
  bool exact_ = true;
  voxel::GridSpec grid_;
  std::vector<std::vector<std::uint32_t>> voxels_;
};

}  // namespace

void register_state(Registrar& r) { r.stage<State>("assembly.State"); }

}  // namespace vp::assembly
