#pragma once
// vp.HullSummary: what voxel.VisualHull reports per item in results.jsonl.
#include <string>
#include <vector>
#include <vp/payload.hpp>

#include "visual_hull.hpp"

namespace vp::voxel {

struct HullSummary {
  HullMeasures hull;
  double voxel = 0;  // the grid's, which leaves the stage as a payload of its own
  std::array<int, 3> grid{0, 0, 0};
  std::vector<std::string> views;  // named in the order of hull.reprojection_iou
};

inline void to_json(const HullSummary& summary, JsonWriter& out) {
  const HullMeasures& h = summary.hull;
  auto vec = [&](const char* name, const cv::Vec3d& v) {
    out.key(name);
    out.begin_array();
    for (int i = 0; i < 3; ++i) out.value(v[i]);
    out.end_array();
  };
  out.begin_object();
  vec("bbox_min", h.bounds.lo);
  vec("bbox_max", h.bounds.hi);
  out.field("voxels", static_cast<std::int64_t>(h.voxels));
  out.field("voxel_size", summary.voxel);
  out.key("grid");
  out.begin_array();
  for (int n : summary.grid) out.value(n);
  out.end_array();
  out.key("reprojection_iou");
  out.begin_object();
  double sum = 0;
  for (std::size_t i = 0; i < summary.views.size(); ++i) {
    out.field(summary.views[i], h.reprojection_iou[i]);
    sum += h.reprojection_iou[i];
  }
  out.end_object();
  out.field("mean_reprojection_iou", summary.views.empty() ? 0.0 : sum / static_cast<double>(summary.views.size()));
  out.key("timings_ms");
  out.begin_object();
  out.field("box", h.box_ms);
  out.field("carve", h.carve_ms);
  out.end_object();
  out.end_object();
}

}  // namespace vp::voxel

VP_PAYLOAD_TYPE(vp::voxel::HullSummary, "vp.HullSummary",
                "A visual hull's box (world units), voxel count, grid and each view's reprojection IoU");
