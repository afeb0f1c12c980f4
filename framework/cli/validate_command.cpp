#include <cstdio>
#include <nlohmann/json.hpp>

#include "commands.hpp"

namespace vp::cli {

int validate_command(const PipelineArgs& args, bool json) {
  engine::Diagnostics diagnostics;
  const LoadedPipeline loaded = load_pipeline(args, true, diagnostics, !json);
  const std::optional<engine::Plan>& plan = loaded.plan;
  if (json) {
    nlohmann::json out = {{"file", args.path}, {"valid", plan.has_value()}, {"diagnostics", nlohmann::json::array()}};
    for (const engine::Diagnostic& d : diagnostics.all()) {
      const char* severity = d.severity == engine::Diagnostic::Severity::error     ? "error"
                             : d.severity == engine::Diagnostic::Severity::warning ? "warning"
                                                                                   : "note";
      out["diagnostics"].push_back({{"severity", severity},
                                    {"file", d.where.file},
                                    {"line", d.where.line},
                                    {"column", d.where.column},
                                    {"stage", d.stage},
                                    {"message", d.message},
                                    {"text", d.format()}});
    }
    out["needs"] = nlohmann::json::array();
    if (plan) {
      for (const engine::NeededVariable& v : plan->needed)
        out["needs"].push_back({{"variable", v.name}, {"doc", v.doc}});
    }
    std::printf("%s\n", out.dump(2).c_str());
  } else if (plan) {
    std::string needs;
    for (const engine::NeededVariable& v : plan->needed)
      needs += (needs.empty() ? "" : " ") + ("--set " + v.name + "=...");
    std::printf("%s: ok (%zu stages, %zu sinks)%s\n", args.path.c_str(), plan->nodes.size(), plan->sinks.size(),
                needs.empty() ? "" : ("; a run needs " + needs).c_str());
  } else {
    std::fprintf(stderr, "%s: %zu error(s)\n", args.path.c_str(), diagnostics.error_count());
  }
  return plan ? kOk : kInvalid;
}

}  // namespace vp::cli
