#include <vp/vision/cameras.hpp>

#include "stages.hpp"

VP_PLUGIN("io", "0.1.0", "Image-folder source, single-image resource, camera files, JSON-lines results and image sinks",
          registrar) {
  registrar.type<vp::Cameras>();
  vp::io::register_image_folder(registrar);
  vp::io::register_image_file(registrar);
  vp::io::register_json_lines(registrar);
  vp::io::register_image_writer(registrar);
  vp::io::register_cameras(registrar);
}
