#pragma once
// What run made a sink's results, kept beside them so that --resume adds only to results of the
// same run: the same pipeline, the same parameters (every stage's, defaults included), the same
// plugin versions. The identity is text of `key<TAB>value` lines (RunOptions::identity); it is
// kept in `<results>.run`.
#include <filesystem>
#include <vp/export.hpp>
#include <vp/stage.hpp>

namespace vp {

// For a sink that keeps per-item results at `results`. A fresh run writes `<results>.run`. With
// --resume and earlier records: throws vp::Error saying what differs (at most five differences)
// when `<results>.run` holds another run, and warns when there is none to compare (results from
// before it was written); then writes this run's. Does nothing when the host gave no identity.
VP_API void keep_run_identity(const std::filesystem::path& results, const RunOptions& options,
                              bool has_earlier_records);

}  // namespace vp
