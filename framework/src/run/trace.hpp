#pragma once
// --trace FILE: per-stage timings of every item as Chrome trace JSON (chrome://tracing, Perfetto).
// Streamed to FILE.partial as items finish, renamed to FILE when the run ends.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>
#include <vp/files.hpp>

namespace vp::engine {

struct TraceEvent {
  std::string stage;
  std::uint64_t start_us = 0, duration_us = 0;
  int thread = 0;
};

class TraceWriter {
 public:
  explicit TraceWriter(std::filesystem::path path);
  void add(const std::string& item, const std::vector<TraceEvent>& events);
  void finish();
  // Leaves FILE.partial: the run did not start.
  void abandon() { file_.abandon(); }

 private:
  PartialFile file_;
  bool first_ = true;
};

// A small, stable number for the calling thread (for trace rows).
int trace_thread_id();

}  // namespace vp::engine
