#pragma once
// A pipeline file as read from YAML, before it is checked against the registry: every name and
// value keeps the location it was written at, and variables are already substituted.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/diagnostics.hpp"
#include "registry/node_kind.hpp"

namespace vp::engine {

inline constexpr int kSchemaVersion = 1;

struct ParamSetting {
  std::string name;
  std::string text;  // the scalar's text, variables substituted
  bool scalar = true;
  // The text holds the placeholder of a variable `vpipe validate` or `graph` was not given a value
  // for: its value is not known, so only what does not depend on it is checked.
  bool placeholder = false;
  SourceLocation key_at, value_at;
};

struct Wire {
  std::string port;  // the consumer's input port
  SourceLocation port_at;
  std::string from_node, from_port;  // producer "stage.port"
  SourceLocation value_at;
};

struct NodeSpec {
  NodeKind kind = NodeKind::stage;
  std::string id;
  SourceLocation id_at;
  std::string type;
  SourceLocation type_at;
  SourceLocation at;  // the node's own mapping
  std::vector<Wire> inputs;
  std::vector<ParamSetting> params;
  std::string map;  // the id of the map the stage runs in, once per view; empty for none

  std::string label() const { return type.empty() ? id : id + " (" + type + ")"; }
};

// `- {id: each_view, map: source.views, stages: [...]}`: the stages listed under it run once per
// view of the set, and each view's value is `<id>.each`.
struct MapSpec {
  std::string id;
  SourceLocation id_at;
  SourceLocation at;
  Wire over;  // port "map"
};

// A variable a run will need a value for (`vpipe validate` and `graph` draw a placeholder).
struct NeededVariable {
  std::string name;
  std::string doc;
};

struct PipelineDocument {
  std::string file;
  std::string name;
  std::string doc;
  std::optional<NodeSpec> source;
  std::vector<NodeSpec> stages;  // in file order, those inside maps included
  std::vector<MapSpec> maps;
  std::vector<NodeSpec> sinks;
  std::vector<NeededVariable> needed;
};

struct ReadOptions {
  // Values from the command line: --input, --output and every --set key=value. A key of the form
  // `stage.param` sets that stage's parameter; any other key sets a variable.
  std::map<std::string, std::string> set;
  // For `vpipe validate` and `graph`: a variable without a value (${input}, ${output}, a required
  // one) becomes the placeholder <name>, and what a run will need is listed instead of an error.
  bool placeholders = false;
};

PipelineDocument parse_pipeline(const std::string& text, const std::string& file, const ReadOptions& options,
                                Diagnostics& diagnostics);
PipelineDocument read_pipeline_file(const std::string& path, const ReadOptions& options, Diagnostics& diagnostics);

}  // namespace vp::engine
