#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace vp::engine {

inline std::string join(const std::vector<std::string>& parts, std::string_view separator = ", ") {
  std::string out;
  for (const std::string& p : parts) {
    if (!out.empty()) out += separator;
    out += p;
  }
  return out;
}

}  // namespace vp::engine
