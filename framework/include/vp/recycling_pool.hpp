#pragma once
// Large buffers a stage reuses from item to item instead of allocating afresh: a fresh buffer of
// tens of megabytes costs its page faults and the kernel's zeroing on first touch (a 32.6 MB FDCM
// field builds in 20.7 ms into warm memory, 28.4 ms into fresh), while a reused one is already
// mapped. The stage hands the object to a payload through a shared_ptr and takes it back for a
// later item once the last reader has released that payload.
//
//   std::shared_ptr<Field> field = pool_.reusable();
//   if (field) field->rebuild(...); else field = pool_.keep(std::make_shared<Field>(...));
//   ctx.out("field", FieldPayload{field});
#include <atomic>
#include <cstddef>
#include <memory>
#include <vector>
#include <vp/export.hpp>

namespace vp {

// Whether pools keep objects (the default). VP_POOLS=off in the environment turns every pool off,
// so that each item allocates afresh: for comparing memory use, or ruling reuse out of a bug.
VP_API bool pools_enabled();

// Memory freed by one item is the next item's. glibc's allocator by default maps large blocks
// afresh and unmaps them on free until its adaptive threshold has risen, and trims freed memory
// off each arena's top, so the items of a steady run paid page faults and zeroing for megabytes
// again, the more as values are released mid-item. After this call (vpipe run makes it; so do
// benchmarks that time what a run does), blocks up to 32 MiB come from the heap from the start,
// and freed memory stays mapped for reuse: the process keeps at most what its peak used. Larger
// blocks (a field's) are mapped, and their stages pool them. With VP_POOLS=off, glibc's defaults.
VP_API void keep_freed_memory_for_reuse();

// Kept by one stage instance. An instance serves one item at a time, so the pool takes no lock;
// the payloads holding its objects may be read and released on any thread. It holds at most as
// many objects as were held by payloads at once (items in flight bound that), and at most `limit`.
template <class T>
class RecyclingPool {
 public:
  explicit RecyclingPool(std::size_t limit = 8) : limit_(limit) {}

  // An object no payload holds any more, to be refilled in place; nullptr when every kept object
  // is still held (or pools are off): then make one and keep() it.
  std::shared_ptr<T> reusable() {
    for (const std::shared_ptr<T>& kept : kept_) {
      if (kept.use_count() == 1) {
        // The last reader's release happened before this reuse: its reads see the old contents.
        std::atomic_thread_fence(std::memory_order_acquire);
        return kept;
      }
    }
    return nullptr;
  }

  // Keeps `made` for later items (unless the pool is full or pools are off) and returns it.
  std::shared_ptr<T> keep(std::shared_ptr<T> made) {
    if (pools_enabled() && kept_.size() < limit_) kept_.push_back(made);
    return made;
  }

  [[nodiscard]] std::size_t size() const { return kept_.size(); }

 private:
  std::size_t limit_;
  std::vector<std::shared_ptr<T>> kept_;
};

}  // namespace vp
