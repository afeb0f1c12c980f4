#include "stages.hpp"

VP_PLUGIN("lines", "0.1.0", "Straight line segments fitted to edge maps", registrar) {
  registrar.type<vp::LineSet>();
  vp::lines::register_fit(registrar);
}
