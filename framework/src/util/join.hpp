#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace vp::engine {

// The parts with `separator` between them, each between `quote`s (for 'a', 'b').
inline std::string join(const std::vector<std::string>& parts, std::string_view separator = ", ",
                        std::string_view quote = "") {
  std::string out;
  for (const std::string& p : parts) {
    if (!out.empty()) out += separator;
    out.append(quote).append(p).append(quote);
  }
  return out;
}

}  // namespace vp::engine
