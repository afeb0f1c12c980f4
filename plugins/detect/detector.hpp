#pragma once
// Two-stage part detection (paper 000, section III-B, Eq. 1 and 3), over the views of one query
// set:
//   coarse — each view's outline, turned onto each template's axis and scaled to the coarse frame,
//            aligned by a local search; cost1 = the chamfer cost both ways at the shared placement;
//            the k templates of lowest cost1 (fused over the views) are the candidates;
//   fine   — each view's edges warped towards each candidate by the quadrant-corner homography
//            into the fine frame, aligned again; cost2 = the chamfer cost both ways of all edges
//            (outline, creases, holes: what tells look-alike parts apart);
//   cost = α·cost1 + β·cost2 per view, fused over the views (the best view, or the mean); the
//   decision is the lowest, its robustness R = (cost_o − cost_m)/cost_m against the runner-up.
// Direct mode (the paper's Table I) skips the coarse stage: the fine stage against every
// template, cost = cost2. A decision whose cost is too high, or whose runner-up is too close, is
// "unknown": the object is none of the templates.
#include <limits>
#include <optional>
#include <string>
#include <vector>
#include <vp/vision/homography.hpp>

#include "part_templates.hpp"
#include "quadrant_homography.hpp"

namespace vp::detect {

enum class Fusion { best_view, mean };

struct DetectSettings {
  bool direct = false;
  int candidates = 3;  // k
  double alpha = 0.6, beta = 0.4;
  Fusion fusion = Fusion::best_view;
  bool mirror = false;        // also try each view mirrored (the coarse stage does, so candidates mode only)
  double max_cost = 0.28;     // above: unknown (calibrated on the example kit's distractors)
  double min_robustness = 0;  // below: unknown (look-alike parts are legitimately close: off by default)
  // With best-view fusion, skip the fine stage for views that cannot be their candidate's best
  // (exact: the same costs as aligning every view); off aligns every view.
  bool prune_views = true;
  geom::HomographyLimits homography_limits;
};

// One view of the query set, framed as the templates are.
struct QueryView {
  std::string name;
  PartShape shape;
  std::shared_ptr<const ShapeFrame> coarse, fine;
  std::shared_ptr<const geom::QuadrantShape> quadrant;  // its outline, as the homography's source
};
// Fields for a view's frames to be built into (reused by a stage from item to item), or null.
struct FrameStorage {
  std::shared_ptr<fdcm::DirectionalCosts> coarse, fine;
};
QueryView frame_view(std::string name, PartShape shape, const PartTemplates& templates, FrameStorage storage = {});

// A drawing's part shape framed with `templates`' settings, to be added to them.
PartTemplate frame_template(std::string part, std::string file, PartShape shape, const PartTemplates& templates);

constexpr double kNotComputed = std::numeric_limits<double>::quiet_NaN();

struct Score {
  int template_index = -1;
  double cost1 = kNotComputed, cost2 = kNotComputed, cost = kNotComputed;  // at `view` (best) or means
  int view = -1;                                                           // the view that gave the lowest cost
  Homography homography;      // that view's image onto the template's drawing, refined
  double iou = kNotComputed;  // that view's region warped onto the drawing's, against it
};

struct Decision {
  std::string part;  // the decision, or "unknown"
  std::string unknown_reason;
  Score best;                                                   // the lowest cost (also when unknown)
  double robustness = std::numeric_limits<double>::infinity();  // against the runner-up
  std::vector<Score> ranked;                                    // every template scored in the fine stage, best first
  std::vector<std::string> views;                               // the views' names
  bool direct = false;
  double coarse_ms = 0, fine_ms = 0;
  int fine_pairs = 0;  // (candidate, view) pairs the fine stage aligned
};

// Throws vp::Error when there is no view or no template.
Decision detect(const std::vector<QueryView>& views, const PartTemplates& templates, const DetectSettings& settings);

}  // namespace vp::detect
