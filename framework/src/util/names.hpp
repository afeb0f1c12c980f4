#pragma once
// Names a user writes (stage and map ids, plugin names), checked by hand rather than by std::regex:
// libstdc++'s matcher recurses once per character, and a 50,000-character id overflowed the stack.
#include <string>
#include <string_view>

namespace vp::engine {

// Longer than any name a pipeline or a plugin needs, short enough for every message that quotes it.
constexpr std::size_t kMaxNameLength = 128;

inline bool is_ascii_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
inline bool is_ascii_digit(char c) { return c >= '0' && c <= '9'; }

// [A-Za-z_][A-Za-z0-9_-]*: a stage's or a map's id.
inline bool is_stage_id(std::string_view s) {
  if (s.empty() || !(is_ascii_letter(s[0]) || s[0] == '_')) return false;
  for (const char c : s) {
    if (!is_ascii_letter(c) && !is_ascii_digit(c) && c != '_' && c != '-') return false;
  }
  return true;
}

// [a-z][a-z0-9_]*: a plugin's name (its library, namespace and folder).
inline bool is_plugin_name(std::string_view s) {
  if (s.empty() || s[0] < 'a' || s[0] > 'z') return false;
  for (const char c : s) {
    if (!((c >= 'a' && c <= 'z') || is_ascii_digit(c) || c == '_')) return false;
  }
  return true;
}

// The name as a message may quote it: its first 40 characters and its length when it is longer.
inline std::string shown_name(std::string_view s) {
  if (s.size() <= 40) return std::string(s);
  return std::string(s.substr(0, 40)) + "... (" + std::to_string(s.size()) + " characters)";
}

}  // namespace vp::engine
