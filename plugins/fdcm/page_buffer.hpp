#pragma once
// An uninitialised buffer of 16-bit values for the field's tens of megabytes, backed by transparent huge pages
// where the kernel offers them: first touching 65 MB in 4 KiB pages costs 16,000 page faults
// (over 100 ms on a virtual machine), in 2 MiB pages 33. It only grows, so a field rebuilt for the
// next query of the same size touches no new memory.
#include <cstddef>
#include <cstdint>

namespace vp::fdcm {

class PageBuffer {
 public:
  PageBuffer() = default;
  ~PageBuffer();
  PageBuffer(const PageBuffer&) = delete;
  PageBuffer& operator=(const PageBuffer&) = delete;
  PageBuffer(PageBuffer&& other) noexcept;
  PageBuffer& operator=(PageBuffer&& other) noexcept;

  // At least `count` elements; the contents are undefined after a growth.
  void reserve(std::size_t count);
  [[nodiscard]] std::uint16_t* data() { return data_; }
  [[nodiscard]] const std::uint16_t* data() const { return data_; }

 private:
  std::uint16_t* data_ = nullptr;
  std::size_t capacity_ = 0;  // elements
};

}  // namespace vp::fdcm
