#pragma once
// Host side of vp::log_info / vp::log_warning: where messages go and whether info is shown.
#include <string_view>

namespace vp::engine {

void set_quiet(bool quiet);
bool quiet();
// While a progress bar owns the terminal line, messages first clear it.
void set_progress_line_active(bool active);
// Prints an error line (never silenced).
void log_error(std::string_view message);

}  // namespace vp::engine
