#pragma once
// The dnn plugin's node types; each source file registers its own.
#include <vp/vp.hpp>

namespace vp::dnn {

void register_feature(Registrar& r);

}  // namespace vp::dnn
