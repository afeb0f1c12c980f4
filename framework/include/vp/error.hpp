#pragma once
// The one exception type stages throw for a failure they can explain. The engine turns it into an
// error record for the item (or a run error, when thrown from open()) naming the stage.
#include <stdexcept>
#include <string>
#include <vp/export.hpp>

namespace vp {

class VP_API Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message);
  ~Error() override;
};

}  // namespace vp
