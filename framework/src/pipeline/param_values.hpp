#pragma once
// Parameter values as text: parsing what a pipeline file says against a ParamSpec, and printing
// values and ranges for messages and docs.
#include <string>
#include <vp/params.hpp>

namespace vp::engine {

// Parses `text` as the parameter's declared type and checks its range and choices. Returns an
// error message, or empty on success with `out` set.
std::string parse_param(const ParamSpec& spec, const std::string& text, ParamValue& out);

// A value as it would be written in a pipeline file (exact: parse_param reads it back unchanged).
std::string param_text(const ParamValue& value);

// "[0.01, 100]", "[0, inf]"; empty when the parameter has no bounds.
std::string range_text(const ParamSpec& spec);

}  // namespace vp::engine
