#pragma once
// Payloads: the values that cross stage ports. A payload is an immutable, shared value tagged with
// a registered type name (for example "vp.Image"). Names, not typeid, identify types, because
// plugins are loaded with RTLD_LOCAL and type_info objects are not shared between them.
//
// A C++ type becomes a payload type with VP_PAYLOAD_TYPE (at global scope) and a `to_json` found
// by argument-dependent lookup; a plugin registers it with `registrar.type<T>()` (the SDK's own
// types are registered by the host):
//
//   namespace my { struct Blob { int count; };
//                  inline void to_json(const Blob& b, vp::JsonWriter& j) { j.begin_object(); j.field("count", b.count);
//                  j.end_object(); } }
//   VP_PAYLOAD_TYPE(my::Blob, "my.Blob", "A count of blobs");
//
// A payload type is also drawable (so that `vpipe run --tap` can show it) when a `to_image` is
// found the same way: `void to_image(const my::Blob& b, cv::Mat& out)`, writing an 8-bit image
// with 1 channel or 3 (BGR). It may throw vp::Error to say why a value cannot be drawn.
#include <concepts>
#include <cstring>
#include <memory>
#include <string>
#include <vp/error.hpp>
#include <vp/json.hpp>

// Declared only: the concept below names cv::Mat without making every user of this header include
// OpenCV.
namespace cv {
class Mat;
}

namespace vp {

// Specialised by VP_PAYLOAD_TYPE for each payload type.
template <class T>
struct PayloadTraits;

template <class T>
concept PayloadType = requires {
  { PayloadTraits<T>::name } -> std::convertible_to<const char*>;
  { PayloadTraits<T>::doc } -> std::convertible_to<const char*>;
}
&&requires(const T& value, JsonWriter& out) { to_json(value, out); };

// What the registry knows about a payload type.
struct TypeInfo {
  const char* name;
  const char* doc;
  void (*to_json)(const void* value, JsonWriter& out);
};

template <PayloadType T>
TypeInfo type_info_of() {
  return TypeInfo{PayloadTraits<T>::name, PayloadTraits<T>::doc,
                  [](const void* value, JsonWriter& out) { to_json(*static_cast<const T*>(value), out); }};
}

template <class T>
concept Drawable = PayloadType<T> && requires(const T& value, cv::Mat& out) {
  to_image(value, out);
};

// Draws a value of a drawable type (passed as the payload's raw pointer) into `out`.
using DrawFn = void (*)(const void* value, cv::Mat& out);

template <Drawable T>
DrawFn draw_fn_of() {
  return [](const void* value, cv::Mat& out) { to_image(*static_cast<const T*>(value), out); };
}

class Payload {
 public:
  Payload() = default;

  template <PayloadType T>
  static Payload make(T value) {
    return Payload(PayloadTraits<T>::name, std::make_shared<const T>(std::move(value)));
  }
  template <PayloadType T>
  static Payload share(std::shared_ptr<const T> value) {
    return Payload(PayloadTraits<T>::name, std::move(value));
  }

  bool empty() const { return data_ == nullptr; }
  const char* type() const { return type_; }
  const void* raw() const { return data_.get(); }

  // The value if it has type T, else nullptr.
  template <PayloadType T>
  const T* get() const {
    if (data_ == nullptr || std::strcmp(type_, PayloadTraits<T>::name) != 0) return nullptr;
    return static_cast<const T*>(data_.get());
  }

 private:
  Payload(const char* type, std::shared_ptr<const void> data) : type_(type), data_(std::move(data)) {}
  const char* type_ = "";
  std::shared_ptr<const void> data_;
};

// Writes any payload as JSON through its registered type's to_json.
void write_json(const Payload& payload, JsonWriter& out);

}  // namespace vp

#define VP_PAYLOAD_TYPE(CppType, Name, Doc)   \
  template <>                                 \
  struct vp::PayloadTraits<CppType> {         \
    static constexpr const char* name = Name; \
    static constexpr const char* doc = Doc;   \
  }
