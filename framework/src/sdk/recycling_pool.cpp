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

}  // namespace vp
