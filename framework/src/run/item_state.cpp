#include "run/item_state.hpp"

namespace vp::engine {

const Payload* NodeContext::find_input(std::string_view port) const {
  for (const PortBinding& b : node_.inputs) {
    if (b.port == port) {
      const Payload& p = item_.values[static_cast<std::size_t>(b.slot)];
      return p.empty() ? nullptr : &p;
    }
  }
  return nullptr;
}

std::vector<std::string> NodeContext::input_ports() const {
  std::vector<std::string> names;
  for (const PortBinding& b : node_.inputs) names.push_back(b.port);
  return names;
}

void NodeContext::set_output(std::string_view port, Payload value) {
  for (const PortBinding& b : node_.outputs) {
    if (b.port != port) continue;
    const std::string& declared = slot_types_[static_cast<std::size_t>(b.slot)];
    if (value.empty()) throw Error("stage set output '" + std::string(port) + "' to an empty value");
    if (declared != value.type()) {
      throw Error("stage wrote a " + std::string(value.type()) + " to output '" + std::string(port) +
                  "', declared as " + declared);
    }
    item_.values[static_cast<std::size_t>(b.slot)] = std::move(value);
    return;
  }
  throw Error("stage wrote to output '" + std::string(port) + "', which its contract does not declare");
}

void NodeContext::warn(std::string message) { item_.warnings.push_back(node_.id + ": " + message); }

}  // namespace vp::engine
