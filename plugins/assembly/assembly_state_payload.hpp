#pragma once
// vp.AssemblyState: which of an assembly's parts an item shows, with each part's evidence, and
// the accuracy against the ground truth where it is given.
#include <optional>
#include <string>
#include <vector>
#include <vp/payload.hpp>

#include "state_estimate.hpp"

namespace vp::assembly {

struct AssemblyState {
  std::vector<std::string> parts;  // the assembly's, in its file's order
  std::vector<PartEvidence> evidence;
  StateChoice choice;
  double presence = 0;  // the score above which a part counts as present
  std::optional<PartSet> truth;
  std::optional<double> accuracy;
};

inline void to_json(const AssemblyState& s, JsonWriter& out) {
  auto names = [&](const char* key, auto keep) {
    out.key(key);
    out.begin_array();
    for (std::size_t p = 0; p < s.parts.size(); ++p) {
      if (keep(static_cast<int>(p))) out.value(s.parts[p]);
    }
    out.end_array();
  };
  out.begin_object();
  names("present", [&](int p) { return s.choice.state.contains(p); });
  names("absent", [&](int p) { return !s.choice.state.contains(p); });
  out.key("scores");
  out.begin_object();
  for (std::size_t p = 0; p < s.parts.size(); ++p) out.field(s.parts[p], s.evidence[p].score);
  out.end_object();
  out.field("presence", s.presence);
  out.field("objective", s.choice.objective);
  out.field("exact", s.choice.exact);
  out.field("states_compared", s.choice.compared);
  if (s.accuracy) {
    out.field("accuracy", *s.accuracy);
    names("misclassified", [&](int p) { return s.choice.state.contains(p) != s.truth->contains(p); });
  }
  out.end_object();
}

}  // namespace vp::assembly

VP_PAYLOAD_TYPE(vp::assembly::AssemblyState, "vp.AssemblyState",
                "An assembly's parts judged present or absent (a valid, connected state), with each part's evidence");
