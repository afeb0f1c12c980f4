#pragma once
// The assembly plugin's node types; each source file registers its own.
#include <vp/vp.hpp>

namespace vp::assembly {

void register_state(Registrar& r);
void register_draw(Registrar& r);

}  // namespace vp::assembly
