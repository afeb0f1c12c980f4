#pragma once
// Stage parameters. A stage declares each one once in its Contract, bound to a member of its
// settings struct (type, default, range, doc); the host parses the pipeline file, checks every
// value against the declaration and the stage's rules, and hands the stage a complete Params in
// open(), from which `params.settings<S>()` gives the filled struct. Stages never see YAML.
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeinfo>
#include <utility>
#include <variant>
#include <vector>
#include <vp/error.hpp>
#include <vp/export.hpp>

namespace vp {

enum class ParamType { boolean, integer, real, string };
VP_API const char* to_string(ParamType type);

using ParamValue = std::variant<bool, std::int64_t, double, std::string>;
VP_API std::string to_string(const ParamValue& value);

// What a path parameter must name when the run starts; `vpipe validate` checks it.
enum class PathKind { none, file, folder, file_or_folder };
VP_API const char* to_string(PathKind kind);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::string;
  std::optional<ParamValue> default_value;  // none: the pipeline must set it
  std::optional<double> min, max;           // inclusive bounds for integer and real parameters
  std::vector<std::string> choices;         // allowed values of a string parameter, if not empty
  PathKind path = PathKind::none;           // a string parameter naming a file or folder that must exist
  std::string doc;
  // Stores a checked value into the member of the settings struct it is bound to.
  std::function<void(void* settings, const ParamValue& value)> assign;
  const std::type_info* settings_type = nullptr;

  ParamSpec& range(double lo, double hi) {
    min = lo;
    max = hi;
    return *this;
  }
  ParamSpec& at_least(double lo) {
    min = lo;
    return *this;
  }
  ParamSpec& one_of(std::vector<std::string> allowed) {
    choices = std::move(allowed);
    return *this;
  }
  ParamSpec& must_exist(PathKind kind) {
    path = kind;
    return *this;
  }
};

// The values of a stage's parameters, every one checked and the defaults filled in.
class VP_API Params {
 public:
  Params() = default;
  Params(std::map<std::string, ParamValue, std::less<>> values, const std::deque<ParamSpec>* specs)
      : values_(std::move(values)), specs_(specs) {}

  // The stage's settings struct with every bound parameter's value in its member.
  template <class S>
  S settings() const;

  const std::map<std::string, ParamValue, std::less<>>& values() const { return values_; }

 private:
  std::map<std::string, ParamValue, std::less<>> values_;
  const std::deque<ParamSpec>* specs_ = nullptr;
};

// The ParamType a settings member of type T holds.
template <class T>
constexpr ParamType param_type_of() {
  if constexpr (std::is_same_v<T, bool>) {
    return ParamType::boolean;
  } else if constexpr (std::is_integral_v<T>) {
    return ParamType::integer;
  } else if constexpr (std::is_floating_point_v<T>) {
    return ParamType::real;
  } else {
    static_assert(std::is_same_v<T, std::string>,
                  "a parameter binds to a bool, integer, floating-point or std::string member");
    return ParamType::string;
  }
}

// The value as the member's type T (an integer parameter may fill a floating-point member).
template <class T>
T param_value_as(const ParamValue& v, std::string_view name) {
  if constexpr (std::is_same_v<T, bool>) {
    if (auto* b = std::get_if<bool>(&v)) return *b;
  } else if constexpr (std::is_integral_v<T>) {
    if (auto* i = std::get_if<std::int64_t>(&v)) {
      if (!std::in_range<T>(*i)) {
        throw Error("parameter '" + std::string(name) + "' = " + std::to_string(*i) +
                    " does not fit its member's type");
      }
      return static_cast<T>(*i);
    }
  } else if constexpr (std::is_floating_point_v<T>) {
    if (auto* d = std::get_if<double>(&v)) return static_cast<T>(*d);
    if (auto* i = std::get_if<std::int64_t>(&v)) return static_cast<T>(*i);
  } else {
    if (auto* s = std::get_if<std::string>(&v)) return *s;
  }
  throw Error("parameter '" + std::string(name) + "' holds " + to_string(v) + ", which its member cannot take");
}

template <class S>
S Params::settings() const {
  S settings{};
  if (specs_ == nullptr) return settings;
  for (const ParamSpec& spec : *specs_) {
    if (!spec.assign) continue;
    if (*spec.settings_type != typeid(S)) {
      throw Error("parameter '" + spec.name + "' is bound to a member of another settings type than the one asked for");
    }
    if (auto it = values_.find(spec.name); it != values_.end()) spec.assign(&settings, it->second);
  }
  return settings;
}

}  // namespace vp
