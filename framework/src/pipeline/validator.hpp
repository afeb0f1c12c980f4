#pragma once
// Checks a pipeline document against the registry and builds the execution plan. Reports every
// error (unknown types, ports and parameters with suggestions; type mismatches; missing inputs;
// duplicate ids; bad parameter values; cycles) before any item is read.
#include <optional>

#include "pipeline/plan.hpp"

namespace vp::engine {

std::optional<Plan> validate(const PipelineDocument& doc, const Registry& registry, Diagnostics& diagnostics);

}  // namespace vp::engine
