#pragma once
// vp.HullSummary: what voxel.VisualHull reports per item in results.jsonl.
#include <string>
#include <vector>
#include <vp/payload.hpp>

#include "visual_hull.hpp"

namespace vp::voxel {

struct HullSummary {
  Box bounds;
  std::size_t voxels = 0;
  double voxel = 0;
  std::array<int, 3> grid{0, 0, 0};
  std::vector<std::string> views;
  std::vector<double> reprojection_iou;  // per view
  double box_ms = 0, carve_ms = 0;
};

inline void to_json(const HullSummary& h, JsonWriter& out) {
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
  out.field("voxel_size", h.voxel);
  out.key("grid");
  out.begin_array();
  for (int n : h.grid) out.value(n);
  out.end_array();
  out.key("reprojection_iou");
  out.begin_object();
  double sum = 0;
  for (std::size_t i = 0; i < h.views.size(); ++i)
    out.field(h.views[i], h.reprojection_iou[i]), sum += h.reprojection_iou[i];
  out.end_object();
  out.field("mean_reprojection_iou", h.views.empty() ? 0.0 : sum / static_cast<double>(h.views.size()));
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
