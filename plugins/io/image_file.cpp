// Example config:
//   - id: reference
//     type: io.ImageFile
//     params: {path: "${template}", mode: grayscale}
//
// Reads one image once per run and shares it with every item (a template, a mask, a reference).
#include "stages.hpp"

namespace vp::io {

namespace {

class ImageFile final : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Reads one image file once per run; every item sees the same image (for templates, masks, references).");
    c.output<Image>("image", "The image");
    c.required_param("path", ParamType::string, "The image file");
    c.param("mode", "color", "How the image is read: color (8-bit BGR), grayscale (8-bit) or unchanged")
        .one_of(kReadModes);
    c.once_per_run();
  }

  void open(const Params& p) override {
    path_ = p.get<std::string>("path");
    flags_ = imread_flags(p.get<std::string>("mode"));
  }

  void process(Context& ctx) override { ctx.out("image", read_image(path_, "", flags_)); }

 private:
  std::string path_;
  int flags_ = 0;
};

}  // namespace

void register_image_file(Registrar& r) { r.stage<ImageFile>("io.ImageFile"); }

}  // namespace vp::io
