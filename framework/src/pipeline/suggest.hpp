#pragma once
// "Did you mean" suggestions for misspelled names.
#include <string>
#include <string_view>
#include <vector>

namespace vp::engine {

// The candidate closest to `name` by edit distance (case-insensitive), if it is close enough to
// be a plausible typo; else empty. A name without a dot is also compared with the part of each
// candidate after its last dot, so "Canny" finds "edges.Canny".
std::string closest_match(std::string_view name, const std::vector<std::string>& candidates);

// "; did you mean 'x'?" or "" — ready to append to a message.
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace vp::engine
