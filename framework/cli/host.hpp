#pragma once
// What every vpipe command needs: the registry with the plugins found on the search path, the
// pipeline read and validated against it, and the exit codes.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/plan.hpp"
#include "registry/registry.hpp"

namespace vp::cli {

enum ExitCode : int {
  kOk = 0,
  kItemsFailed = 1,   // the run finished but some items failed
  kInvalid = 2,       // bad command line, invalid pipeline, or a run that could not start
  kInterrupted = 130  // stopped by SIGINT/SIGTERM
};

// Loads the plugins. Rejected plugins are reported on stderr unless `report_rejected` is false
// (`vpipe plugins` lists them).
std::unique_ptr<engine::Registry> load_registry(bool report_rejected);

struct PipelineArgs {
  std::string path;
  std::optional<std::string> input, output;
  std::vector<std::string> sets;  // "key=value"
};

// Reads and validates the pipeline, printing every diagnostic. Empty on error. With
// `placeholders` (validate, graph), variables without a value are drawn as <name> and noted.
std::optional<engine::Plan> load_plan(const engine::Registry& registry, const PipelineArgs& args, bool placeholders,
                                      engine::Diagnostics& diagnostics, bool print);

}  // namespace vp::cli
