#pragma once
// Messages for the user. Stages and sinks call log_info and log_warning; the host decides where
// they go (stderr, above the progress bar) and whether information is shown (--quiet).
#include <string_view>
#include <vp/export.hpp>

namespace vp {

VP_API void log_info(std::string_view message);
VP_API void log_warning(std::string_view message);

// For the host program (vpipe, tests, benchmarks); plugins have no use for these.
namespace host_log {
VP_API void set_quiet(bool quiet);
VP_API bool quiet();
// While a progress bar owns the terminal line, messages first clear it.
VP_API void set_progress_line_active(bool active);
// An error line (never silenced).
VP_API void error(std::string_view message);
// A line for whoever investigates the host (which plugins were loaded, why the plugin cache was
// not used, when the image codecs were loaded), shown only when the environment variable VP_DEBUG
// is set and not empty, with the milliseconds since libvpipe was loaded.
VP_API void debug(std::string_view message);
}  // namespace host_log

}  // namespace vp
