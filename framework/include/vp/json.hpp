#pragma once
// A streaming JSON writer interface. Payload types describe themselves through it, so that sinks
// and tools can serialise any payload without the SDK exposing a JSON library.
#include <cstdint>
#include <string>
#include <string_view>
#include <vp/export.hpp>

namespace vp {

class VP_API JsonWriter {
 public:
  virtual ~JsonWriter();
  virtual void begin_object() = 0;
  virtual void end_object() = 0;
  virtual void begin_array() = 0;
  virtual void end_array() = 0;
  virtual void key(std::string_view name) = 0;
  virtual void value(std::string_view text) = 0;
  virtual void value(double number) = 0;  // NaN and infinities are written as null, integral values as integers
  virtual void value(std::int64_t number) = 0;
  virtual void value(bool flag) = 0;
  virtual void null() = 0;

  void value(const char* text) { value(std::string_view(text)); }
  void value(const std::string& text) { value(std::string_view(text)); }
  void value(int number) { value(static_cast<std::int64_t>(number)); }
  template <class T>
  void field(std::string_view name, const T& v) {
    key(name);
    value(v);
  }
};

// A JsonWriter that builds compact JSON text in memory.
class VP_API JsonText final : public JsonWriter {
 public:
  JsonText();
  ~JsonText() override;
  JsonText(const JsonText&) = delete;
  JsonText& operator=(const JsonText&) = delete;

  void begin_object() override;
  void end_object() override;
  void begin_array() override;
  void end_array() override;
  void key(std::string_view name) override;
  using JsonWriter::value;
  void value(std::string_view text) override;
  void value(double number) override;
  void value(std::int64_t number) override;
  void value(bool flag) override;
  void null() override;

  // The finished document (throws vp::Error if objects or arrays are left open).
  std::string str() const;

 private:
  struct State;
  State* state_;
};

}  // namespace vp
