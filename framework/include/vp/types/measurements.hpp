#pragma once
// vp.Measurements: named numbers a stage reports for an item (statistics, scores, counts).
#include <string>
#include <utility>
#include <vector>
#include <vp/export.hpp>
#include <vp/payload.hpp>

namespace vp {

struct Measurements {
  std::vector<std::pair<std::string, double>> values;  // in the order they were added

  Measurements& add(std::string name, double value) {
    values.emplace_back(std::move(name), value);
    return *this;
  }
};

VP_API void to_json(const Measurements& m, JsonWriter& out);

}  // namespace vp

VP_PAYLOAD_TYPE(vp::Measurements, "vp.Measurements", "Named numbers (statistics, scores, counts), in order");
