#include "pipeline/suggest.hpp"

#include <algorithm>
#include <cctype>

namespace vp::engine {

namespace {
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      bool same =
          std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::string closest_match(std::string_view name, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = 0;
  for (const std::string& c : candidates) {
    std::size_t d = edit_distance(name, c);
    // "Canny" for "edges.Canny": a type named without its namespace.
    if (std::size_t dot = c.rfind('.'); dot != std::string::npos && name.find('.') == std::string_view::npos) {
      d = std::min(d, edit_distance(name, std::string_view(c).substr(dot + 1)));
    }
    if (best.empty() || d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  // A typo changes a few characters; beyond a third of the name it is a different name.
  std::size_t limit = std::max<std::size_t>(2, name.size() / 3);
  return (!best.empty() && best_distance <= limit && best_distance < name.size()) ? best : std::string();
}

std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates) {
  std::string best = closest_match(name, candidates);
  return best.empty() ? std::string() : "; did you mean '" + best + "'?";
}

const std::string& Suggestions::did_you_mean(const std::string& name) {
  if (auto it = answered_.find(name); it != answered_.end()) return it->second;
  if (answered_.size() >= budget_) return none_;
  return answered_.emplace(name, engine::did_you_mean(name, candidates_)).first->second;
}

}  // namespace vp::engine
