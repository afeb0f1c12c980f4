#include "run/log.hpp"

#include <atomic>
#include <cstdio>
#include <mutex>
#include <string>
#include <vp/stage.hpp>

namespace vp::engine {

namespace {
std::atomic<bool> g_quiet{false};
std::atomic<bool> g_bar{false};
std::mutex g_mutex;

void emit(const char* prefix, std::string_view message) {
  std::lock_guard lock(g_mutex);
  if (g_bar) std::fputs("\r\033[K", stderr);
  std::fprintf(stderr, "%s%.*s\n", prefix, static_cast<int>(message.size()), message.data());
}
}  // namespace

void set_quiet(bool q) { g_quiet = q; }
bool quiet() { return g_quiet; }
void set_progress_line_active(bool active) { g_bar = active; }
void log_error(std::string_view message) { emit("error: ", message); }

}  // namespace vp::engine

namespace vp {

void log_info(std::string_view message) {
  if (!engine::quiet()) engine::emit("", message);
}
void log_warning(std::string_view message) { engine::emit("warning: ", message); }

}  // namespace vp
