#include "run/item_state.hpp"

namespace vp::engine {

namespace {
const View kNoView{};
}  // namespace

const View& NodeContext::view() const {
  if (view_ != nullptr) return *view_->view;
  return item_.spec.views.empty() ? kNoView : item_.spec.views.front();
}

Payload& NodeContext::slot(const PortBinding& b) const {
  auto i = static_cast<std::size_t>(b.slot);
  return b.local ? view_->values[i] : item_.values[i];
}

const std::string& NodeContext::slot_type(const PortBinding& b) const {
  auto i = static_cast<std::size_t>(b.slot);
  return b.local ? plan_.maps[static_cast<std::size_t>(node_.map)].local_types[i] : plan_.slot_types[i];
}

const Payload* NodeContext::find_input(std::string_view port) const {
  for (const PortBinding& b : node_.inputs) {
    if (b.port == port) {
      const Payload& p = slot(b);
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
    const std::string& declared = slot_type(b);
    if (value.empty()) throw Error("stage set output '" + std::string(port) + "' to an empty value");
    if (declared != value.type()) {
      throw Error("stage wrote a " + std::string(value.type()) + " to output '" + std::string(port) +
                  "', declared as " + declared);
    }
    slot(b) = std::move(value);
    return;
  }
  throw Error("stage wrote to output '" + std::string(port) + "', which its contract does not declare");
}

std::string NodeContext::stage_name() const { return view_ != nullptr ? node_.id + "/" + view_->view->name : node_.id; }

void NodeContext::warn(std::string message) {
  (view_ != nullptr ? static_cast<Outcome&>(*view_) : item_).warnings.push_back(stage_name() + ": " + message);
}

}  // namespace vp::engine
