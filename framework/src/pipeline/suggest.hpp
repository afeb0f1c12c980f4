#pragma once
// "Did you mean" suggestions for misspelled names.
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace vp::engine {

// The candidate closest to `name` by edit distance (case-insensitive), if it is close enough to
// be a plausible typo; else empty. A name without a dot is also compared with the part of each
// candidate after its last dot, so "Canny" finds "edges.Canny".
std::string closest_match(std::string_view name, const std::vector<std::string>& candidates);

// "; did you mean 'x'?" or "" — ready to append to a message.
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

// did_you_mean against one long list (every stage id of a pipeline) for many names: each name's
// answer is worked out once, and only the first `budget` names get one. Ten thousand errors
// against ten thousand ids thus cost linear time, not a hundred million edit distances.
class Suggestions {
 public:
  explicit Suggestions(std::vector<std::string> candidates, std::size_t budget = 100)
      : candidates_(std::move(candidates)), budget_(budget) {}
  const std::string& did_you_mean(const std::string& name);

 private:
  std::vector<std::string> candidates_;
  std::size_t budget_;
  std::unordered_map<std::string, std::string> answered_;
  std::string none_;
};

}  // namespace vp::engine
