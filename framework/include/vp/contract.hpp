#pragma once
// A stage's declared contract: its doc, typed ports, parameters (each bound to a member of the
// stage's settings struct), the rules its settings must obey and how it may be scheduled.
// Declared once per stage type in a static `declare(vp::Contract&)`; the host uses it to validate
// pipelines before any image is read and to document the stage (`vpipe describe`).
//
//   struct Settings { int ksize = 0; double low = 50, high = 150; };
//   static void declare(vp::Contract& c) {
//     c.param("ksize", &Settings::ksize, 0, "Kernel size (odd); 0 = derived").range(0, 255);
//     c.param("low", &Settings::low, 50.0, "Low threshold").range(0, 1e4);
//     c.param("high", &Settings::high, 150.0, "High threshold").range(0, 1e4);
//     c.rule<Settings>("ksize is odd or 0", [](const Settings& s) -> vp::ParamProblem {
//       if (s.ksize % 2 == 0 && s.ksize != 0) return {"ksize", "must be odd or 0"};
//       return {};
//     });
//   }
//   void open(const vp::Params& p) override { settings_ = p.settings<Settings>(); }
#include <deque>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <typeinfo>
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
VP_API const char* to_string(Execution execution);

// What a rule found wrong: the parameter it is about (where `vpipe validate` points) and why.
struct ParamProblem {
  std::string param;
  std::string message;  // empty: no problem
  explicit operator bool() const { return !message.empty(); }
};

// The rule of kernel sizes: `size` of parameter `param` is odd, or 0 (derived from another setting).
inline ParamProblem odd_or_zero(const char* param, int size) {
  if (size != 0 && size % 2 == 0) return {param, "must be odd or 0, got " + std::to_string(size)};
  return {};
}

// A check over a stage's whole settings that ranges cannot express: odd sizes, ordered pairs,
// parameters that need each other. `vpipe validate` runs it on every stage's settings.
struct SettingsRule {
  std::string doc;
  std::function<ParamProblem(const Params& params)> check;
};

class VP_API Contract {
 public:
  Contract& doc(std::string text);

  template <PayloadType T>
  Contract& input(std::string name, std::string doc) {
    return add_input({std::move(name), type_info_of<T>().name, std::move(doc), true});
  }
  template <PayloadType T>
  Contract& optional_input(std::string name, std::string doc) {
    return add_input({std::move(name), type_info_of<T>().name, std::move(doc), false});
  }
  // Accept any number of inputs, of any type, under any port names (for sinks such as io.JsonLines).
  Contract& any_inputs(std::string doc);
  // Of these optional inputs, a pipeline connects exactly one (`vpipe validate` checks).
  Contract& exactly_one_of(std::vector<std::string> inputs);

  template <PayloadType T>
  Contract& output(std::string name, std::string doc) {
    return add_output({std::move(name), type_info_of<T>().name, std::move(doc), true});
  }

  // A parameter with a default, bound to `member` of the stage's settings struct S; its type
  // follows the member's (bool, an integer, a floating-point number or std::string).
  template <class S, class T>
  ParamSpec& param(std::string name, T S::*member, std::type_identity_t<T> default_value, std::string doc) {
    ParamSpec& spec = bind(std::move(name), member, std::move(doc));
    spec.default_value = stored(default_value);
    return spec;
  }
  // A parameter the pipeline must set.
  template <class S, class T>
  ParamSpec& required_param(std::string name, T S::*member, std::string doc) {
    return bind(std::move(name), member, std::move(doc));
  }
  // A string parameter naming one of `choices`, bound to a member holding the chosen value (an
  // enum, a flag): c.choice("polarity", &S::polarity, Polarity::automatic, {{"auto", Polarity::automatic}, ...}, doc).
  template <class S, class T>
  ParamSpec& choice(std::string name, T S::*member, std::type_identity_t<T> default_value,
                    std::vector<std::pair<std::string, T>> choices, std::string doc) {
    ParamSpec spec;
    spec.type = ParamType::string;
    spec.doc = std::move(doc);
    spec.settings_type = &typeid(S);
    for (const auto& [text, value] : choices) {
      spec.choices.push_back(text);
      if (value == default_value && !spec.default_value) spec.default_value = ParamValue(text);
    }
    if (!spec.default_value) throw Error("parameter '" + name + "': its default is not among its choices");
    spec.assign = [member, choices](void* settings, const ParamValue& value) {
      for (const auto& [text, v] : choices) {
        if (std::get<std::string>(value) == text) {
          static_cast<S*>(settings)->*member = v;
          return;
        }
      }
      throw Error("'" + std::get<std::string>(value) + "' is not among the values this parameter binds");
    };
    spec.name = std::move(name);
    return add_param(std::move(spec));
  }

  // A rule over the settings (see SettingsRule); `check` returns {} when they are sound.
  template <class S, class F>
  Contract& rule(std::string doc, F check) {
    return add_rule({std::move(doc), [check](const Params& p) -> ParamProblem { return check(p.settings<S>()); }});
  }

  Contract& serial();
  Contract& once_per_run();

  // Read side, used by the host and tools.
  const std::string& doc() const { return doc_; }
  const std::vector<PortSpec>& inputs() const { return inputs_; }
  const std::vector<PortSpec>& outputs() const { return outputs_; }
  const std::deque<ParamSpec>& params() const { return params_; }
  const std::vector<SettingsRule>& rules() const { return rules_; }
  const std::vector<std::vector<std::string>>& exclusive_inputs() const { return exclusive_inputs_; }
  Execution execution() const { return execution_; }
  bool accepts_any_inputs() const { return any_inputs_; }
  const std::string& any_inputs_doc() const { return any_inputs_doc_; }
  const PortSpec* find_input(std::string_view name) const;
  const PortSpec* find_output(std::string_view name) const;
  const ParamSpec* find_param(std::string_view name) const;

 private:
  template <class S, class T>
  ParamSpec& bind(std::string name, T S::*member, std::string doc) {
    ParamSpec spec;
    spec.type = param_type_of<T>();
    spec.doc = std::move(doc);
    spec.settings_type = &typeid(S);
    // What the member can hold bounds the value until a range narrows it.
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool> && sizeof(T) < sizeof(std::int64_t)) {
      spec.range(static_cast<double>(std::numeric_limits<T>::min()),
                 static_cast<double>(std::numeric_limits<T>::max()));
    } else if constexpr (std::is_same_v<T, float>) {
      spec.range(-std::numeric_limits<float>::max(), std::numeric_limits<float>::max());
    }
    spec.assign = [member, name](void* settings, const ParamValue& value) {
      static_cast<S*>(settings)->*member = param_value_as<T>(value, name);
    };
    spec.name = std::move(name);
    return add_param(std::move(spec));
  }
  template <class T>
  static ParamValue stored(const T& value) {
    if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::string>) {
      return ParamValue(value);
    } else if constexpr (std::is_integral_v<T>) {
      return ParamValue(static_cast<std::int64_t>(value));
    } else {
      return ParamValue(static_cast<double>(value));
    }
  }

  Contract& add_input(PortSpec port);
  Contract& add_output(PortSpec port);
  ParamSpec& add_param(ParamSpec spec);
  Contract& add_rule(SettingsRule rule);

  std::string doc_;
  std::vector<PortSpec> inputs_;
  std::vector<PortSpec> outputs_;
  std::deque<ParamSpec> params_;  // deque: param() hands out references that later params keep valid
  std::vector<SettingsRule> rules_;
  std::vector<std::vector<std::string>> exclusive_inputs_;
  Execution execution_ = Execution::per_worker;
  bool any_inputs_ = false;
  std::string any_inputs_doc_;
};

}  // namespace vp
