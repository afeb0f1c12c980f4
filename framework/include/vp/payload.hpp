#pragma once
// Payloads: the values that cross stage ports. A payload is an immutable, shared value that carries
// its type's description (name, doc, JSON writer, drawing), so that sinks and tools can write or
// draw any payload without a registry. Types are compared by name, not typeid, because plugins are
// loaded with RTLD_LOCAL and type_info objects are not shared between them.
//
// A C++ type becomes a payload type with VP_PAYLOAD_TYPE (at global scope) and a `to_json` found
// by argument-dependent lookup; a plugin registers it with `registrar.type<T>()` (the SDK's own
// types are registered by the host):
//
//   namespace my { struct Blob { int count; };
//                  inline void to_json(const Blob& b, vp::JsonWriter& j) {
//                    j.begin_object(); j.field("count", b.count); j.end_object(); } }
//   VP_PAYLOAD_TYPE(my::Blob, "my.Blob", "A count of blobs");
//
// A payload type is also drawable (so that `vpipe run --tap` can show it) when a `to_image` is
// found the same way: `void to_image(const my::Blob& b, cv::Mat& out)`, writing an 8-bit image
// with 1 channel or 3 (BGR). It may throw vp::Error to say why a value cannot be drawn. Declare it
// in the header that defines the type, before VP_PAYLOAD_TYPE, so that every file sees the same
// type: whether a type is drawable is decided where its description is made.
//
// Every payload type T comes with vp::Views<T> ("vp.Views<my.Blob>"): one value per view of a
// multi-view item, which is what a map over an item's views hands to the stages after it.
#include <concepts>
#include <cstring>
#include <iterator>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>
#include <vp/error.hpp>
#include <vp/item.hpp>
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
  { PayloadTraits<T>::name() } -> std::convertible_to<const char*>;
  { PayloadTraits<T>::doc() } -> std::convertible_to<const char*>;
}
&&requires(const T& value, JsonWriter& out) { to_json(value, out); };

template <class T>
concept Drawable = PayloadType<T> && requires(const T& value, cv::Mat& out) {
  to_image(value, out);
};

class Payload;
class ViewsBase;

// What a payload knows of its type. One per type per plugin (identical copies: the same header).
struct TypeInfo {
  const char* name = "";
  const char* doc = "";
  void (*to_json)(const void* value, JsonWriter& out) = nullptr;
  void (*draw)(const void* value, cv::Mat& out) = nullptr;  // null: the type has no to_image
  // For the type's vp.Views<T>: its description, and how the engine gathers per-view values of
  // the type into one. Null for a vp.Views<T> itself.
  const TypeInfo& (*views)() = nullptr;
  Payload (*collect)(std::vector<View> views, std::vector<Payload> values) = nullptr;
  // For a vp.Views<T>: T's description, and the set behind a value.
  const TypeInfo* element = nullptr;
  const ViewsBase& (*as_views)(const void* value) = nullptr;
};

template <PayloadType T>
const TypeInfo& type_info_of();

class Payload {
 public:
  Payload() = default;

  template <PayloadType T>
  static Payload make(T value) {
    return Payload(type_info_of<T>(), std::make_shared<const T>(std::move(value)));
  }
  template <PayloadType T>
  static Payload share(std::shared_ptr<const T> value) {
    return Payload(type_info_of<T>(), std::move(value));
  }

  bool empty() const { return data_ == nullptr; }
  const char* type() const { return info_ != nullptr ? info_->name : ""; }
  const TypeInfo* info() const { return info_; }
  const void* raw() const { return data_.get(); }

  // The value if it has type T, else nullptr.
  template <PayloadType T>
  const T* get() const {
    if (data_ == nullptr) return nullptr;
    const TypeInfo& want = type_info_of<T>();
    if (info_ != &want && std::strcmp(info_->name, want.name) != 0) return nullptr;
    return static_cast<const T*>(data_.get());
  }

 private:
  Payload(const TypeInfo& info, std::shared_ptr<const void> data) : info_(&info), data_(std::move(data)) {}
  const TypeInfo* info_ = nullptr;
  std::shared_ptr<const void> data_;
};

// Writes any payload as JSON through its own type's to_json (null for an empty payload).
inline void write_json(const Payload& payload, JsonWriter& out) {
  if (payload.empty()) {
    out.null();
  } else {
    payload.info()->to_json(payload.raw(), out);
  }
}

// The views of a vp.Views<T>, whatever T: what the engine reads without knowing T.
class ViewsBase {
 public:
  std::size_t size() const { return views_.size(); }
  bool empty() const { return views_.empty(); }
  const View& view(std::size_t i) const { return views_.at(i); }
  const std::vector<View>& views() const { return views_; }
  const Payload& payload(std::size_t i) const { return values_.at(i); }

 protected:
  std::vector<View> views_;
  std::vector<Payload> values_;  // values_[i] belongs to views_[i]
};

// One value of type T per view, in view order.
template <PayloadType T>
class Views final : public ViewsBase {
 public:
  using value_type = T;
  struct Entry {
    const View& view;
    const T& value;
  };

  void add(View view, T value) { add(std::move(view), Payload::make(std::move(value))); }
  void add(View view, Payload value) {
    if (value.get<T>() == nullptr) {
      throw Error(std::string("a view of a ") + type_info_of<Views>().name + " cannot hold a " + value.type());
    }
    views_.push_back(std::move(view));
    values_.push_back(std::move(value));
  }

  const T& operator[](std::size_t i) const { return *values_.at(i).template get<T>(); }
  Entry at(std::size_t i) const { return {view(i), (*this)[i]}; }

  // Yields an Entry by value: `for (auto [view, value] : set)`.
  class iterator {
   public:
    using iterator_category = std::input_iterator_tag;
    using value_type = Entry;
    using reference = Entry;
    using pointer = void;
    using difference_type = std::ptrdiff_t;
    iterator() = default;
    iterator(const Views* set, std::size_t i) : set_(set), i_(i) {}
    Entry operator*() const { return set_->at(i_); }
    iterator& operator++() {
      ++i_;
      return *this;
    }
    iterator operator++(int) {
      iterator before = *this;
      ++i_;
      return before;
    }
    bool operator==(const iterator& other) const { return set_ == other.set_ && i_ == other.i_; }

   private:
    const Views* set_ = nullptr;
    std::size_t i_ = 0;
  };
  iterator begin() const { return {this, 0}; }
  iterator end() const { return {this, size()}; }
};

template <class T>
inline constexpr bool is_views_v = false;
template <class T>
inline constexpr bool is_views_v<Views<T>> = true;

template <class T>
struct PayloadTraits<Views<T>> {
  static const char* name() {
    // Never freed: a type's name may be asked for while the process ends.
    static const std::string* text = new std::string(std::string("vp.Views<") + PayloadTraits<T>::name() + ">");
    return text->c_str();
  }
  static const char* doc() { return "One value per view of a multi-view item, in view order"; }
};

// [{"view": "cam0", "value": ...}, ...]
template <class T>
void to_json(const Views<T>& set, JsonWriter& out) {
  out.begin_array();
  for (std::size_t i = 0; i < set.size(); ++i) {
    out.begin_object();
    out.field("view", set.view(i).name);
    out.key("value");
    write_json(set.payload(i), out);
    out.end_object();
  }
  out.end_array();
}

template <PayloadType T>
const TypeInfo& type_info_of() {
  static const TypeInfo info = [] {
    TypeInfo t;
    t.name = PayloadTraits<T>::name();
    t.doc = PayloadTraits<T>::doc();
    t.to_json = [](const void* value, JsonWriter& out) { to_json(*static_cast<const T*>(value), out); };
    if constexpr (Drawable<T>) {
      t.draw = [](const void* value, cv::Mat& out) { to_image(*static_cast<const T*>(value), out); };
    }
    if constexpr (is_views_v<T>) {
      t.element = &type_info_of<typename T::value_type>();
      t.as_views = [](const void* value) -> const ViewsBase& { return *static_cast<const T*>(value); };
    } else {
      t.views = &type_info_of<Views<T>>;
      t.collect = [](std::vector<View> views, std::vector<Payload> values) {
        Views<T> set;
        for (std::size_t i = 0; i < views.size(); ++i) set.add(std::move(views[i]), std::move(values[i]));
        return Payload::make(std::move(set));
      };
    }
    return t;
  }();
  return info;
}

}  // namespace vp

#define VP_PAYLOAD_TYPE(CppType, Name, Doc)    \
  template <>                                  \
  struct vp::PayloadTraits<CppType> {          \
    static const char* name() { return Name; } \
    static const char* doc() { return Doc; }   \
  }
