#pragma once
// The manual's drawings the detector chooses among, each prepared once per run: its part shape,
// its outline in the coarse frame and its edges in the fine frame.
#include <memory>
#include <string>
#include <vector>
#include <vp/payload.hpp>

#include "part_shape.hpp"
#include "quadrant_homography.hpp"
#include "shape_frame.hpp"

namespace vp::detect {

struct PartTemplate {
  std::string part;  // what a decision for it answers: the file's stem
  std::string file;
  PartShape shape;
  std::shared_ptr<const ShapeFrame> coarse, fine;
  std::shared_ptr<const geom::QuadrantShape> quadrant;  // its outline, as the homography's target
};

struct PartTemplates {
  std::vector<PartTemplate> templates;
  // The query's views are framed the same way. The coarse stage costs outlines only: 64 of their
  // points tell shapes apart at 150 px; the fine stage needs more, for holes and creases.
  FrameSettings coarse{.size = 150, .max_points = 64};
  FrameSettings fine{.size = 400, .max_points = 240};
  geom::CornerSettings corners;  // and their quadrant corners found so
  std::string source;
  std::vector<std::string> skipped;  // drawings left out, each with its file and why
};

inline void to_json(const PartTemplates& set, JsonWriter& out) {
  out.begin_object();
  out.field("source", set.source);
  out.key("parts");
  out.begin_array();
  for (const PartTemplate& t : set.templates) out.value(t.part);
  out.end_array();
  if (!set.skipped.empty()) {
    out.key("skipped");
    out.begin_array();
    for (const std::string& s : set.skipped) out.value(s);
    out.end_array();
  }
  out.end_object();
}

}  // namespace vp::detect

VP_PAYLOAD_TYPE(vp::detect::PartTemplates, "vp.PartTemplates",
                "Manual drawings of parts, prepared for two-stage detection: each part's outline and edges, framed");
