#include <vp/error.hpp>

namespace vp {

Error::Error(const std::string& message) : std::runtime_error(message) {}
Error::~Error() = default;

}  // namespace vp
