#include <cstdio>
#include <nlohmann/json.hpp>

#include "commands.hpp"

namespace vp::cli {

int validate_command(const PipelineArgs& args, bool json) {
  auto registry = load_registry(!json);
  engine::Diagnostics diagnostics;
  std::optional<engine::Plan> plan = load_plan(*registry, args, true, diagnostics, !json);
  if (json) {
    nlohmann::json out = {{"file", args.path}, {"valid", plan.has_value()}, {"diagnostics", nlohmann::json::array()}};
    for (const engine::Diagnostic& d : diagnostics.all()) {
      out["diagnostics"].push_back(
          {{"severity", d.severity == engine::Diagnostic::Severity::error ? "error" : "warning"},
           {"file", d.where.file},
           {"line", d.where.line},
           {"column", d.where.column},
           {"stage", d.stage},
           {"message", d.message},
           {"text", d.format()}});
    }
    std::printf("%s\n", out.dump(2).c_str());
  } else if (plan) {
    std::printf("%s: ok (%zu stages, %zu sinks)\n", args.path.c_str(), plan->nodes.size(), plan->sinks.size());
  } else {
    std::fprintf(stderr, "%s: %zu error(s)\n", args.path.c_str(), diagnostics.error_count());
  }
  return plan ? kOk : kInvalid;
}

}  // namespace vp::cli
