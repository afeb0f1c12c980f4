#pragma once
// Progress of a run: a bar (items done/total, items/s, ETA) on a terminal, a plain line every
// tenth of the run otherwise, nothing with --quiet.
#include <chrono>
#include <cstddef>
#include <string>

namespace vp::engine {

enum class ProgressMode { none, bar, lines };

// The mode for stderr: bar on a terminal, lines otherwise, none when quiet.
ProgressMode progress_mode_for_stderr(bool quiet);

class Progress {
 public:
  Progress(ProgressMode mode, std::size_t total);
  ~Progress();
  void update(std::size_t done, std::size_t failed);
  void finish();

  // "12.5 items/s, ETA 3m04s": exposed for tests.
  static std::string rate_text(std::size_t done, std::size_t total, double seconds);

 private:
  void draw(std::size_t done, std::size_t failed);

  ProgressMode mode_;
  std::size_t total_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::size_t next_line_at_ = 0;
  bool finished_ = false;
};

}  // namespace vp::engine
