#include <algorithm>
#include <vp/contract.hpp>

namespace vp {

const char* to_string(Execution execution) {
  switch (execution) {
    case Execution::per_worker: return "per worker (items in parallel)";
    case Execution::serial: return "serial (one instance, items in input order)";
    case Execution::once_per_run: return "once per run (outputs shared by all items)";
  }
  return "?";
}

namespace {
template <class Spec>
const Spec* find_named(const auto& specs, std::string_view name) {
  auto it = std::find_if(specs.begin(), specs.end(), [&](const Spec& s) { return s.name == name; });
  return it == specs.end() ? nullptr : &*it;
}
}  // namespace

Contract& Contract::doc(std::string text) {
  doc_ = std::move(text);
  return *this;
}

Contract& Contract::any_inputs(std::string doc) {
  any_inputs_ = true;
  any_inputs_doc_ = std::move(doc);
  return *this;
}

Contract& Contract::exactly_one_of(std::vector<std::string> inputs) {
  for (const std::string& name : inputs) {
    const PortSpec* port = find_input(name);
    if (port == nullptr || port->required) {
      throw Error("exactly_one_of: '" + name + "' is not an optional input declared before it");
    }
  }
  exclusive_inputs_.push_back(std::move(inputs));
  return *this;
}

Contract& Contract::add_input(PortSpec port) {
  if (find_input(port.name) != nullptr) throw Error("input port '" + port.name + "' declared twice");
  inputs_.push_back(std::move(port));
  return *this;
}

Contract& Contract::add_output(PortSpec port) {
  if (find_output(port.name) != nullptr) throw Error("output port '" + port.name + "' declared twice");
  outputs_.push_back(std::move(port));
  return *this;
}

ParamSpec& Contract::add_param(ParamSpec spec) {
  if (find_param(spec.name) != nullptr) throw Error("parameter '" + spec.name + "' declared twice");
  for (const ParamSpec& other : params_) {
    if (*other.settings_type != *spec.settings_type) {
      throw Error("parameter '" + spec.name + "' is bound to another settings struct than '" + other.name + "'");
    }
  }
  params_.push_back(std::move(spec));
  return params_.back();
}

Contract& Contract::add_rule(SettingsRule rule) {
  rules_.push_back(std::move(rule));
  return *this;
}

Contract& Contract::serial() {
  execution_ = Execution::serial;
  return *this;
}
Contract& Contract::once_per_run() {
  execution_ = Execution::once_per_run;
  return *this;
}

const PortSpec* Contract::find_input(std::string_view name) const { return find_named<PortSpec>(inputs_, name); }
const PortSpec* Contract::find_output(std::string_view name) const { return find_named<PortSpec>(outputs_, name); }
const ParamSpec* Contract::find_param(std::string_view name) const { return find_named<ParamSpec>(params_, name); }

}  // namespace vp
