// JsonText builds an nlohmann::ordered_json tree behind the SDK's JsonWriter interface, so plugins
// get correct escaping and number formatting without depending on a JSON library themselves, and
// keys stay in the order they were written.
#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>
#include <vp/error.hpp>
#include <vp/json.hpp>

namespace vp {

JsonWriter::~JsonWriter() = default;

struct JsonText::State {
  nlohmann::ordered_json root;
  std::vector<nlohmann::ordered_json*> open;  // containers being filled, innermost last
  std::string pending_key;
  bool has_key = false;
  bool has_root = false;

  nlohmann::ordered_json& place(nlohmann::ordered_json v) {
    if (open.empty()) {
      if (has_root) throw Error("JSON writer: a second top-level value");
      has_root = true;
      root = std::move(v);
      return root;
    }
    nlohmann::ordered_json& parent = *open.back();
    if (parent.is_object()) {
      if (!has_key) throw Error("JSON writer: a value inside an object without a key");
      has_key = false;
      return parent[pending_key] = std::move(v);
    }
    parent.push_back(std::move(v));
    return parent.back();
  }
  void close(bool object) {
    if (open.empty() || open.back()->is_object() != object) throw Error("JSON writer: unbalanced end");
    open.pop_back();
  }
};

JsonText::JsonText() : state_(new State) {}
JsonText::~JsonText() { delete state_; }

void JsonText::begin_object() { state_->open.push_back(&state_->place(nlohmann::ordered_json::object())); }
void JsonText::end_object() { state_->close(true); }
void JsonText::begin_array() { state_->open.push_back(&state_->place(nlohmann::ordered_json::array())); }
void JsonText::end_array() { state_->close(false); }
void JsonText::key(std::string_view name) {
  if (state_->open.empty() || !state_->open.back()->is_object()) throw Error("JSON writer: a key outside an object");
  state_->pending_key.assign(name);
  state_->has_key = true;
}
void JsonText::value(std::string_view text) { state_->place(std::string(text)); }
void JsonText::value(double number) {
  constexpr double kExactIntegers = 9007199254740992.0;  // 2^53
  if (!std::isfinite(number)) {
    state_->place(nullptr);
  } else if (number == std::trunc(number) && std::fabs(number) < kExactIntegers) {
    state_->place(static_cast<std::int64_t>(number));  // 240, not 240.0
  } else {
    state_->place(number);
  }
}
void JsonText::value(std::int64_t number) { state_->place(number); }
void JsonText::value(bool flag) { state_->place(flag); }
void JsonText::null() { state_->place(nullptr); }

std::string JsonText::str() const {
  if (!state_->open.empty()) throw Error("JSON writer: unclosed object or array");
  // Replace invalid UTF-8 (for example from file names) rather than throwing mid-run.
  return state_->root.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

}  // namespace vp
