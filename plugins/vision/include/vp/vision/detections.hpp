#pragma once
// vp.Detections: where templates were found in a query image, best first — what the chamfer
// matcher reports and later stages (homography, viewpoint voting) refine.
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>
#include <vp/payload.hpp>

namespace vp {

struct Detection {
  cv::Rect box;             // the placed template's bounding box in the query
  double cost = 0;          // matching cost (fdcm: mean truncated directional chamfer distance / tau, in [0, 1])
  int template_index = -1;  // index in the template set
  std::string template_name;
  double scale = 1, aspect = 1, angle = 0;  // the template's scale, width/height stretch, in-plane turn (degrees)
  cv::Matx23d to_query;                     // maps a template point (its own pixel frame) onto the query
  bool mirrored = false;                    // the template was mirrored left to right first
};

struct TemplateDetections {
  int template_index = -1;
  std::string template_name;
  std::vector<Detection> detections;  // best first
};

struct Detections {
  std::vector<Detection> detections;             // over all templates, best first, after suppression
  std::vector<TemplateDetections> per_template;  // each template's own best, in template order
  cv::Size size;                                 // the query image's size
};

inline void detection_to_json(const Detection& d, JsonWriter& out) {
  out.begin_object();
  out.field("x", d.box.x);
  out.field("y", d.box.y);
  out.field("w", d.box.width);
  out.field("h", d.box.height);
  out.field("cost", d.cost);
  out.field("template", d.template_name);
  out.field("template_index", d.template_index);
  out.field("scale", d.scale);
  out.field("aspect", d.aspect);
  out.field("angle", d.angle);
  out.field("mirrored", d.mirrored);
  out.end_object();
}

inline void to_json(const Detections& all, JsonWriter& out) {
  out.begin_object();
  out.key("detections");
  out.begin_array();
  for (const Detection& d : all.detections) detection_to_json(d, out);
  out.end_array();
  out.key("per_template");
  out.begin_array();
  for (const TemplateDetections& t : all.per_template) {
    out.begin_object();
    out.field("template", t.template_name);
    out.field("template_index", t.template_index);
    out.key("best");
    out.begin_array();
    for (const Detection& d : t.detections) detection_to_json(d, out);
    out.end_array();
    out.end_object();
  }
  out.end_array();
  out.field("width", all.size.width);
  out.field("height", all.size.height);
  out.end_object();
}

// The boxes on black, the query's size: the best in green, the others in orange, each with its
// cost (fdcm.Draw draws the templates over the query itself).
inline void to_image(const Detections& all, cv::Mat& out) {
  if (all.size.width <= 0 || all.size.height <= 0) throw Error("the detections have no query size");
  out = cv::Mat::zeros(all.size, CV_8UC3);
  for (std::size_t i = all.detections.size(); i-- > 0;) {  // the best drawn last, on top
    const Detection& d = all.detections[i];
    const cv::Scalar colour = i == 0 ? cv::Scalar(60, 230, 60) : cv::Scalar(0, 140, 255);
    cv::rectangle(out, d.box, colour, 2);
    char label[32];
    std::snprintf(label, sizeof label, "%.3f", d.cost);
    cv::putText(out, label, d.box.tl() + cv::Point(3, 14), cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1, cv::LINE_AA);
  }
}

}  // namespace vp

VP_PAYLOAD_TYPE(vp::Detections, "vp.Detections",
                "Template detections in a query image, best first: box, cost, template, scale, aspect, angle, and each "
                "template's own best");
