#pragma once
// A pipeline file as read from YAML, before it is checked against the registry: every name and
// value keeps the location it was written at, and variables are already substituted.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/diagnostics.hpp"

namespace vp::engine {

inline constexpr int kSchemaVersion = 1;

enum class NodeRole { source, stage, sink };

struct ParamSetting {
  std::string name;
  std::string text;  // the scalar's text, variables substituted
  bool scalar = true;
  SourceLocation key_at, value_at;
};

struct Wire {
  std::string port;  // the consumer's input port
  SourceLocation port_at;
  std::string from_node, from_port;  // producer "stage.port"
  SourceLocation value_at;
};

struct NodeSpec {
  NodeRole role = NodeRole::stage;
  std::string id;
  SourceLocation id_at;
  std::string type;
  SourceLocation type_at;
  SourceLocation at;  // the node's own mapping
  std::vector<Wire> inputs;
  std::vector<ParamSetting> params;

  std::string label() const { return type.empty() ? id : id + " (" + type + ")"; }
};

struct PipelineDocument {
  std::string file;
  std::string name;
  std::string doc;
  std::optional<NodeSpec> source;
  std::vector<NodeSpec> stages;
  std::vector<NodeSpec> sinks;
};

struct ReadOptions {
  // Values from the command line: --input, --output and every --set key=value. A key of the form
  // `stage.param` sets that stage's parameter; any other key sets a variable.
  std::map<std::string, std::string> set;
  // For `vpipe validate`: ${input} and ${output} count as defined even when not given.
  bool io_placeholders = false;
};

PipelineDocument parse_pipeline(const std::string& text, const std::string& file, const ReadOptions& options,
                                Diagnostics& diagnostics);
PipelineDocument read_pipeline_file(const std::string& path, const ReadOptions& options, Diagnostics& diagnostics);

}  // namespace vp::engine
