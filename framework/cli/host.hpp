#pragma once
// What every vpipe command needs: the registry with the plugins found on the search path, the
// pipeline read and validated against it, and the exit codes.
#include <map>
#include <memory>
#include <optional>
#include <set>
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

// A registry with every plugin on the search path. Rejected plugins are reported on stderr unless
// `report_rejected` is false (`vpipe plugins` lists them).
std::unique_ptr<engine::Registry> load_registry(bool report_rejected);

// A registry with only the plugins that `names` (stage or payload types) need, found through the
// plugin cache; every plugin when one of the names is unknown.
std::unique_ptr<engine::Registry> load_registry_for(const std::set<std::string, std::less<>>& names,
                                                    bool report_rejected);

struct PipelineArgs {
  std::string path;
  std::optional<std::string> input, output;
  std::vector<std::string> sets;  // "key=value"
};

struct LoadedPipeline {
  std::unique_ptr<engine::Registry> registry;  // the plugins its stages need; the plan points into it
  std::optional<engine::Plan> plan;            // empty on error
};

// Reads the pipeline, loads the plugins its stages need and validates it, printing every
// diagnostic (and rejected plugins) when `print`. With `placeholders` (validate, graph), variables
// without a value are drawn as <name> and noted.
LoadedPipeline load_pipeline(const PipelineArgs& args, bool placeholders, engine::Diagnostics& diagnostics, bool print);

}  // namespace vp::cli
