#include "run/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include <vp/log.hpp>

namespace vp::engine {

ProgressMode progress_mode_for_stderr(bool quiet_mode) {
  if (quiet_mode) return ProgressMode::none;
  return ::isatty(STDERR_FILENO) ? ProgressMode::bar : ProgressMode::lines;
}

Progress::Progress(ProgressMode mode, std::size_t total)
    : mode_(mode), total_(total), start_(std::chrono::steady_clock::now()), last_draw_(start_) {
  next_line_at_ = std::max<std::size_t>(1, total_ / 10);
  if (mode_ == ProgressMode::bar) host_log::set_progress_line_active(true);
}

Progress::~Progress() { finish(); }

std::string Progress::rate_text(std::size_t done, std::size_t total, double seconds) {
  char buf[96];
  double rate = seconds > 0 ? static_cast<double>(done) / seconds : 0;
  if (done == 0 || rate <= 0) {
    std::snprintf(buf, sizeof buf, "-- items/s, ETA --");
    return buf;
  }
  long eta = std::lround(static_cast<double>(total > done ? total - done : 0) / rate);
  if (eta >= 3600) {
    std::snprintf(buf, sizeof buf, "%.1f items/s, ETA %ldh%02ldm", rate, eta / 3600, (eta / 60) % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%.1f items/s, ETA %ldm%02lds", rate, eta / 60, eta % 60);
  }
  return buf;
}

void Progress::update(std::size_t done, std::size_t failed) {
  if (mode_ == ProgressMode::none) return;
  auto now = std::chrono::steady_clock::now();
  if (mode_ == ProgressMode::bar) {
    if (now - last_draw_ < std::chrono::milliseconds(100) && done < total_) return;
  } else {
    // A line per tenth of the run, but none for runs short enough to need no progress report.
    if (done < next_line_at_ || now - last_draw_ < std::chrono::seconds(2)) return;
    while (next_line_at_ <= done) next_line_at_ += std::max<std::size_t>(1, total_ / 10);
  }
  last_draw_ = now;
  draw(done, failed);
}

void Progress::draw(std::size_t done, std::size_t failed) {
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string rate = rate_text(done, total_, seconds);
  std::string fails = failed > 0 ? ", " + std::to_string(failed) + " failed" : "";
  if (mode_ == ProgressMode::bar) {
    constexpr int kWidth = 30;
    int filled = total_ > 0 ? static_cast<int>(kWidth * done / total_) : kWidth;
    std::string bar(static_cast<std::size_t>(filled), '=');
    bar.resize(kWidth, ' ');
    std::fprintf(stderr, "\r\033[K[%s] %zu/%zu items%s  %s", bar.c_str(), done, total_, fails.c_str(), rate.c_str());
    std::fflush(stderr);
  } else {
    std::fprintf(stderr, "progress: %zu/%zu items%s, %s\n", done, total_, fails.c_str(), rate.c_str());
  }
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (mode_ == ProgressMode::bar) {
    std::fputc('\n', stderr);
    host_log::set_progress_line_active(false);
  }
}

}  // namespace vp::engine
