#pragma once
// vp.TemplateSet: shapes to look for, each as line segments with where it came from and what it
// shows (a part, a viewpoint on its view sphere) — what the chamfer matcher searches the query
// for. Provided by the `fdcm` plugin (fdcm.Templates).
#include <array>
#include <optional>
#include <string>
#include <vector>
#include <vp/payload.hpp>
#include <vp/vision/line_set.hpp>

namespace vp {

// The camera's place on a template's view sphere (degrees; paper 000, section IV): azimuth θ about
// the model's up axis, elevation φ above its horizontal plane, and the roll ψ about the viewing
// direction. `rotation` (row-major) maps model coordinates to the camera's (OpenCV's frame: x
// right, y down, z forward) for a camera looking at the model's centre.
struct Viewpoint {
  double theta = 0, phi = 0, psi = 0;
  std::optional<std::array<double, 9>> rotation;
};

struct LineTemplate {
  LineSet lines;     // in the template's own pixel frame; lines.size is its drawing's size
  std::string file;  // the file it was read from
  std::string name;  // defaults to the file's stem
  std::string part;  // part id, if the metadata gives one
  std::optional<Viewpoint> viewpoint;
  std::vector<cv::Point2f> silhouette;  // the outline of what the view covers, when known (a rendered view's)
};

struct TemplateSet {
  std::vector<LineTemplate> templates;
  std::string source;                 // the folder, list or file they were loaded from
  std::vector<std::string> warnings;  // what loading them noticed (a filled region outlined), file first
};

inline void to_json(const TemplateSet& set, JsonWriter& out) {
  out.begin_object();
  out.field("source", set.source);
  out.key("templates");
  out.begin_array();
  for (const LineTemplate& t : set.templates) {
    out.begin_object();
    out.field("name", t.name);
    out.field("file", t.file);
    if (!t.part.empty()) out.field("part", t.part);
    out.field("segments", static_cast<std::int64_t>(t.lines.segments.size()));
    out.field("width", t.lines.size.width);
    out.field("height", t.lines.size.height);
    if (t.viewpoint) {
      out.field("theta", t.viewpoint->theta);
      out.field("phi", t.viewpoint->phi);
      out.field("psi", t.viewpoint->psi);
      if (t.viewpoint->rotation) {
        out.key("R");
        out.begin_array();
        for (double r : *t.viewpoint->rotation) out.value(r);
        out.end_array();
      }
    }
    out.end_object();
  }
  out.end_array();
  out.end_object();
}

}  // namespace vp

VP_PAYLOAD_TYPE(
    vp::TemplateSet, "vp.TemplateSet",
    "Template shapes as line segments, each with its file, name, part id and optional viewpoint (theta, phi, psi)");
