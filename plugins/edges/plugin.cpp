#include "stages.hpp"

VP_PLUGIN("edges", "0.1.0", "Edge maps with orientations: Canny edges of photos, line art and ready-made edge maps",
          registrar) {
  registrar.type<vp::EdgeMap>();
  vp::edges::register_canny(registrar);
  vp::edges::register_line_art(registrar);
}
