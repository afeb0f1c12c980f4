#include "pipeline/param_values.hpp"

#include <strings.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "pipeline/suggest.hpp"
#include "util/join.hpp"

namespace vp::engine {

namespace {

// Shortest text that reads back as the same number: 1048576, not 1.04858e+06.
std::string number_text(double v) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : vp::to_string(ParamValue(v));
}

}  // namespace

std::string range_text(const ParamSpec& spec) {
  if (!spec.min && !spec.max) return {};
  std::string lo = spec.min ? number_text(*spec.min) : "-inf";
  std::string hi = spec.max ? number_text(*spec.max) : "inf";
  return "[" + lo + ", " + hi + "]";
}

std::string param_text(const ParamValue& value) {
  if (const auto* s = std::get_if<std::string>(&value)) return *s;
  if (const auto* d = std::get_if<double>(&value)) return number_text(*d);
  return vp::to_string(value);
}

std::string parse_param(const ParamSpec& spec, const std::string& text, ParamValue& out) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  switch (spec.type) {
    case ParamType::boolean: {
      auto is = [&](const char* word) { return ::strcasecmp(text.c_str(), word) == 0; };
      if (is("true") || is("yes") || is("on")) {
        out = true;
      } else if (is("false") || is("no") || is("off")) {
        out = false;
      } else {
        return "expected true or false, got '" + text + "'";
      }
      return {};
    }
    case ParamType::integer: {
      std::int64_t v = 0;
      auto [end, ec] = std::from_chars(first, last, v);
      if (ec != std::errc() || end != last || text.empty()) return "expected an integer, got '" + text + "'";
      if ((spec.min && static_cast<double>(v) < *spec.min) || (spec.max && static_cast<double>(v) > *spec.max)) {
        return "value " + text + " is out of range " + range_text(spec);
      }
      out = v;
      return {};
    }
    case ParamType::real: {
      double v = 0;
      auto [end, ec] = std::from_chars(first, last, v);
      if (ec != std::errc() || end != last || text.empty()) return "expected a number, got '" + text + "'";
      if (!std::isfinite(v)) return "expected a finite number, got '" + text + "'";
      if ((spec.min && v < *spec.min) || (spec.max && v > *spec.max))
        return "value " + text + " is out of range " + range_text(spec);
      out = v;
      return {};
    }
    case ParamType::string:
      if (!spec.choices.empty() && std::find(spec.choices.begin(), spec.choices.end(), text) == spec.choices.end()) {
        return "'" + text + "' is not one of: " + join(spec.choices) + did_you_mean(text, spec.choices);
      }
      out = text;
      return {};
  }
  return "unknown parameter type";
}

}  // namespace vp::engine
