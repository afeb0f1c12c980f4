#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <vp/log.hpp>

namespace vp {

namespace {
std::atomic<bool> g_quiet{false};
std::atomic<bool> g_bar{false};
std::mutex g_mutex;
// When libvpipe was loaded, nearly when the process started (only its libraries load before).
const std::chrono::steady_clock::time_point g_loaded = std::chrono::steady_clock::now();

void emit(const char* prefix, std::string_view message) {
  std::lock_guard lock(g_mutex);
  if (g_bar) std::fputs("\r\033[K", stderr);
  std::fprintf(stderr, "%s%.*s\n", prefix, static_cast<int>(message.size()), message.data());
}
}  // namespace

void log_info(std::string_view message) {
  if (!g_quiet) emit("", message);
}
void log_warning(std::string_view message) { emit("warning: ", message); }

namespace host_log {
void set_quiet(bool quiet) { g_quiet = quiet; }
bool quiet() { return g_quiet; }
void set_progress_line_active(bool active) { g_bar = active; }
void error(std::string_view message) { emit("error: ", message); }
void debug(std::string_view message) {
  static const bool enabled = [] {
    const char* env = std::getenv("VP_DEBUG");
    return env != nullptr && *env != '\0';
  }();
  if (!enabled) return;
  // The time since start-up, so that the lines show where it goes.
  char prefix[48];
  std::snprintf(prefix, sizeof prefix, "debug: [%.1f ms] ",
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - g_loaded).count());
  emit(prefix, message);
}
}  // namespace host_log

}  // namespace vp
