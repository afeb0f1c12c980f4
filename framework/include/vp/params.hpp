#pragma once
// Stage parameters. A stage declares each one in its Contract (type, default, range, doc); the host
// parses the pipeline file, checks every value against the declaration and hands the stage a
// complete, host-owned Params in open(). Stages never see YAML.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>
#include <vp/error.hpp>
#include <vp/export.hpp>

namespace vp {

enum class ParamType { boolean, integer, real, string };
const char* to_string(ParamType type);

using ParamValue = std::variant<bool, std::int64_t, double, std::string>;
std::string to_string(const ParamValue& value);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::string;
  std::optional<ParamValue> default_value;  // none: the pipeline must set it
  std::optional<double> min, max;           // inclusive bounds for integer and real parameters
  std::vector<std::string> choices;         // allowed values of a string parameter, if not empty
  std::string doc;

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
};

class VP_API Params {
 public:
  Params() = default;
  explicit Params(std::map<std::string, ParamValue, std::less<>> values) : values_(std::move(values)) {}

  bool has(std::string_view name) const { return values_.find(name) != values_.end(); }

  // The value of a declared parameter. T is bool, int, std::int64_t, double or std::string; an
  // integer parameter may be read as double. Throws vp::Error for an undeclared name.
  template <class T>
  T get(std::string_view name) const;

  const std::map<std::string, ParamValue, std::less<>>& values() const { return values_; }

 private:
  const ParamValue& find(std::string_view name) const;
  std::map<std::string, ParamValue, std::less<>> values_;
};

template <class T>
T Params::get(std::string_view name) const {
  const ParamValue& v = find(name);
  if constexpr (std::is_same_v<T, bool>) {
    if (auto* b = std::get_if<bool>(&v)) return *b;
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (auto* s = std::get_if<std::string>(&v)) return *s;
  } else if constexpr (std::is_floating_point_v<T>) {
    if (auto* d = std::get_if<double>(&v)) return static_cast<T>(*d);
    if (auto* i = std::get_if<std::int64_t>(&v)) return static_cast<T>(*i);
  } else if constexpr (std::is_integral_v<T>) {
    if (auto* i = std::get_if<std::int64_t>(&v)) {
      if (!std::in_range<T>(*i))
        throw Error("parameter '" + std::string(name) + "' = " + std::to_string(*i) +
                    " does not fit the stage's integer type");
      return static_cast<T>(*i);
    }
  }
  throw Error("parameter '" + std::string(name) + "' read with the wrong C++ type (it holds " + to_string(v) + ")");
}

}  // namespace vp
