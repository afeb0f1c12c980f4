#pragma once
// A stage's declared contract: its doc, typed ports, parameters and how it may be scheduled.
// Declared once per stage type in a static `declare(vp::Contract&)`; the host uses it to validate
// pipelines before any image is read and to document the stage (`vpipe describe`).
#include <deque>
#include <string>
#include <string_view>
#include <vector>
#include <vp/export.hpp>
#include <vp/params.hpp>
#include <vp/payload.hpp>

namespace vp {

struct PortSpec {
  std::string name;
  std::string type;  // registered payload type name, e.g. "vp.Image"
  std::string doc;
  bool required = true;
};

enum class Execution {
  per_worker,    // one instance per worker; items run concurrently (the default)
  serial,        // one instance; sees the items that reach it one at a time, in input order
  once_per_run,  // runs once before the items; its outputs are shared read-only by all of them
};
const char* to_string(Execution execution);

class VP_API Contract {
 public:
  Contract& doc(std::string text);

  template <PayloadType T>
  Contract& input(std::string name, std::string doc) {
    return add_input({std::move(name), PayloadTraits<T>::name, std::move(doc), true});
  }
  template <PayloadType T>
  Contract& optional_input(std::string name, std::string doc) {
    return add_input({std::move(name), PayloadTraits<T>::name, std::move(doc), false});
  }
  // Accept any number of inputs, of any type, under any port names (for sinks such as io.JsonLines).
  Contract& any_inputs(std::string doc);

  template <PayloadType T>
  Contract& output(std::string name, std::string doc) {
    return add_output({std::move(name), PayloadTraits<T>::name, std::move(doc), true});
  }

  // Parameters with a default; the type follows the default's C++ type.
  ParamSpec& param(std::string name, bool default_value, std::string doc);
  ParamSpec& param(std::string name, int default_value, std::string doc);
  ParamSpec& param(std::string name, double default_value, std::string doc);
  ParamSpec& param(std::string name, const char* default_value, std::string doc);
  // A parameter the pipeline must set.
  ParamSpec& required_param(std::string name, ParamType type, std::string doc);

  Contract& serial();
  Contract& once_per_run();

  // Read side, used by the host and tools.
  const std::string& doc() const { return doc_; }
  const std::vector<PortSpec>& inputs() const { return inputs_; }
  const std::vector<PortSpec>& outputs() const { return outputs_; }
  const std::deque<ParamSpec>& params() const { return params_; }
  Execution execution() const { return execution_; }
  bool accepts_any_inputs() const { return any_inputs_; }
  const std::string& any_inputs_doc() const { return any_inputs_doc_; }
  const PortSpec* find_input(std::string_view name) const;
  const PortSpec* find_output(std::string_view name) const;
  const ParamSpec* find_param(std::string_view name) const;

 private:
  Contract& add_input(PortSpec port);
  Contract& add_output(PortSpec port);
  ParamSpec& add_param(ParamSpec spec);

  std::string doc_;
  std::vector<PortSpec> inputs_;
  std::vector<PortSpec> outputs_;
  std::deque<ParamSpec> params_;  // deque: param() hands out references that later params keep valid
  Execution execution_ = Execution::per_worker;
  bool any_inputs_ = false;
  std::string any_inputs_doc_;
};

}  // namespace vp
