#include <malloc.h>

#include <cstdlib>
#include <cstring>
#include <vp/recycling_pool.hpp>

namespace vp {

bool pools_enabled() {
  static const bool enabled = [] {
    const char* env = std::getenv("VP_POOLS");
    return env == nullptr || std::strcmp(env, "off") != 0;
  }();
  return enabled;
}

void keep_freed_memory_for_reuse() {
  if (!pools_enabled()) return;
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // the most glibc's own adaptive threshold rises to
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace vp
