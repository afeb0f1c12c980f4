#pragma once
// vp.PartDetection: which manual drawing a query set shows (or "unknown"), with the costs of both
// stages, the robustness, the IoU, the candidates and the view that decided.
#include <vp/payload.hpp>

#include "detector.hpp"

namespace vp::detect {

struct PartDetection {
  Decision decision;
  std::vector<std::string> parts;        // the templates' parts, by template index
  std::vector<std::string> view_errors;  // views left out, each with why
};

inline void to_json(const PartDetection& p, JsonWriter& out) {
  const Decision& d = p.decision;
  auto part_of = [&](const Score& s) { return p.parts.at(static_cast<std::size_t>(s.template_index)); };
  out.begin_object();
  out.field("part", d.part);
  out.field("nearest", part_of(d.best));
  if (!d.unknown_reason.empty()) out.field("unknown_because", d.unknown_reason);
  out.field("mode", d.direct ? "direct" : "candidates");
  out.field("cost1", d.best.cost1);
  out.field("cost2", d.best.cost2);
  out.field("cost", d.best.cost);
  out.field("robustness", d.robustness);
  out.field("iou", d.best.iou);
  out.field("view", d.views.at(static_cast<std::size_t>(d.best.view)));
  out.key("H");
  out.begin_array();
  for (int i = 0; i < 9; ++i) out.value(d.best.homography.H.val[i]);
  out.end_array();
  out.field("homography", d.best.homography.method);
  if (!d.best.homography.fallback.empty()) out.field("homography_fallback", d.best.homography.fallback);
  out.key("candidates");
  out.begin_array();
  for (const Score& s : d.ranked) {
    out.begin_object();
    out.field("part", part_of(s));
    out.field("cost1", s.cost1);
    out.field("cost2", s.cost2);
    out.field("cost", s.cost);
    out.field("iou", s.iou);
    out.field("view", d.views.at(static_cast<std::size_t>(s.view)));
    out.end_object();
  }
  out.end_array();
  if (!p.view_errors.empty()) {
    out.key("view_errors");
    out.begin_array();
    for (const std::string& e : p.view_errors) out.value(e);
    out.end_array();
  }
  out.field("coarse_ms", d.coarse_ms);
  out.field("fine_ms", d.fine_ms);
  out.end_object();
}

}  // namespace vp::detect

VP_PAYLOAD_TYPE(vp::detect::PartDetection, "vp.PartDetection",
                "A query set's part (or unknown) with cost1, cost2, cost, robustness, IoU, the homography (H, the "
                "deciding view onto the drawing), the candidates and the deciding view");
