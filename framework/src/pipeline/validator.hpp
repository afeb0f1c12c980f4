#pragma once
// Checks a pipeline document against the registry and builds the execution plan. Reports every
// error (unknown types, ports and parameters with suggestions; type mismatches; missing inputs;
// duplicate ids; bad parameter values; cycles) before any item is read.
#include <optional>

#include "pipeline/plan.hpp"

namespace vp::engine {

std::optional<Plan> validate(const PipelineDocument& doc, const Registry& registry, Diagnostics& diagnostics);

// Parses a parameter's text as its declared type and checks range and choices. Returns an error
// message, or empty on success with `out` set.
std::string parse_param(const ParamSpec& spec, const std::string& text, ParamValue& out);

}  // namespace vp::engine
