#include "page_buffer.hpp"

#include <cstdlib>
#include <new>
#include <utility>
#ifdef __linux__
#include <sys/mman.h>
#endif

namespace vp::fdcm {

namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
}

PageBuffer::~PageBuffer() { std::free(data_); }

PageBuffer::PageBuffer(PageBuffer&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)), capacity_(std::exchange(other.capacity_, 0)) {}

PageBuffer& PageBuffer::operator=(PageBuffer&& other) noexcept {
  if (this != &other) {
    std::free(data_);
    data_ = std::exchange(other.data_, nullptr);
    capacity_ = std::exchange(other.capacity_, 0);
  }
  return *this;
}

void PageBuffer::reserve(std::size_t count) {
  if (count <= capacity_) return;
  const std::size_t bytes = (count * sizeof(std::uint16_t) + kHugePage - 1) / kHugePage * kHugePage;
  void* memory = std::aligned_alloc(kHugePage, bytes);
  if (memory == nullptr) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
  madvise(memory, bytes, MADV_HUGEPAGE);  // advice only: without huge pages it still works
#endif
  std::free(data_);
  data_ = static_cast<std::uint16_t*>(memory);
  capacity_ = bytes / sizeof(std::uint16_t);
}

}  // namespace vp::fdcm
