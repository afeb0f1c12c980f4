#include "run/trace.hpp"

#include <atomic>
#include <nlohmann/json.hpp>

namespace vp::engine {

TraceWriter::TraceWriter(std::filesystem::path path) : file_(std::move(path)) {
  file_.write_line("{\"traceEvents\":[");
}

void TraceWriter::add(const std::string& item, const std::vector<TraceEvent>& events) {
  for (const TraceEvent& e : events) {
    nlohmann::json j = {{"name", e.stage},      {"cat", "stage"}, {"ph", "X"},       {"ts", e.start_us},
                        {"dur", e.duration_us}, {"pid", 1},       {"tid", e.thread}, {"args", {{"item", item}}}};
    file_.write_line((first_ ? "" : ",") + j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    first_ = false;
  }
}

void TraceWriter::finish() {
  file_.write_line("],\"displayTimeUnit\":\"ms\"}");
  file_.commit();
}

int trace_thread_id() {
  static std::atomic<int> next{0};
  thread_local int id = next++;
  return id;
}

}  // namespace vp::engine
