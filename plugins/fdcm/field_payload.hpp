#pragma once
// fdcm.DirectionalField: a query's directional distance field as it travels from the fdcm.Field
// stage to fdcm.Match, with the query's edges, from which the matcher builds the field of each
// scaled query. The field itself is built by its first reader: fdcm.Match, beside the scaled ones.
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vp/payload.hpp>

#include "field.hpp"

namespace vp::fdcm {

struct QueryField {
  std::shared_ptr<const LazyField> field;  // at the query's own scale, built by its first reader
  std::shared_ptr<const QueryEdges> edges;
};

inline void to_json(const QueryField& f, JsonWriter& out) {
  out.begin_object();
  if (f.field) {
    out.field("width", f.field->size().width);
    out.field("height", f.field->size().height);
    out.field("channels", f.field->settings().channels);
    out.field("truncation", f.field->settings().truncation);
    out.field("direction_cost", f.field->settings().direction_cost);
    out.field("edge_pixels", static_cast<std::int64_t>(f.field->edge_pixels()));
    out.field("bytes", static_cast<std::int64_t>(f.field->bytes()));
  }
  out.end_object();
}

// The field's cheapest channel at every pixel, 0 (black, on an edge) to τ (white).
inline void to_image(const QueryField& f, cv::Mat& out) {
  if (!f.field) throw Error("empty directional field");
  const DirectionalField& d = f.field->get();
  out.create(d.size(), CV_8UC1);
  const double cap = d.settings().truncation * d.unit();
  for (int y = 0; y < out.rows; ++y) {
    for (int x = 0; x < out.cols; ++x) {
      std::uint32_t best = UINT32_MAX;
      for (int c = 0; c < d.settings().channels; ++c) best = std::min(best, d.cost_at(c, x, y));
      out.at<uchar>(y, x) = cv::saturate_cast<uchar>(255.0 * best / cap);
    }
  }
}

}  // namespace vp::fdcm

VP_PAYLOAD_TYPE(vp::fdcm::QueryField, "fdcm.DirectionalField",
                "A query's directional distance field (orientation channels, truncated distances, prefix sums along "
                "each channel's lines)");
