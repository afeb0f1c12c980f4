#include <vp/types/image.hpp>
#include <vp/types/measurements.hpp>

namespace vp {

const char* depth_name(int cv_depth) {
  switch (cv_depth) {
    case CV_8U: return "8U";
    case CV_8S: return "8S";
    case CV_16U: return "16U";
    case CV_16S: return "16S";
    case CV_32S: return "32S";
    case CV_32F: return "32F";
    case CV_64F: return "64F";
    case CV_16F: return "16F";
    default: return "?";
  }
}

void to_json(const Image& image, JsonWriter& out) {
  out.begin_object();
  out.field("width", image.pixels.cols);
  out.field("height", image.pixels.rows);
  out.field("channels", image.pixels.channels());
  out.field("depth", depth_name(image.pixels.depth()));
  if (!image.path.empty()) out.field("path", image.path);
  if (!image.view.empty()) out.field("view", image.view);
  out.end_object();
}

void to_json(const ImageSet& set, JsonWriter& out) {
  out.begin_array();
  for (const Image& view : set.views) to_json(view, out);
  out.end_array();
}

void to_json(const Measurements& m, JsonWriter& out) {
  out.begin_object();
  for (const auto& [name, value] : m.values) out.field(name, value);
  out.end_object();
}

}  // namespace vp
