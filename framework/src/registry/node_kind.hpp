#pragma once
// The three kinds of pipeline node a plugin provides, and the section of a pipeline file each is
// listed under.
namespace vp::engine {

enum class NodeKind { source, stage, sink };

// "source", "stage", "sink".
const char* to_string(NodeKind kind);

}  // namespace vp::engine
