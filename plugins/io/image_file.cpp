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
  struct Settings {
    std::string path;
    ReadMode mode = ReadMode::color;
    bool strict = true;
    double max_pixels = ReadLimits{}.max_pixels;
  };

  static void declare(Contract& c) {
    c.doc("Reads one image file once per run; every item sees the same image (for templates, masks, references).");
    c.output<Image>("image", "The image");
    c.required_param("path", &Settings::path, "The image file").must_exist(PathKind::file);
    c.choice("mode", &Settings::mode, ReadMode::color, kReadModes,
             "How the image is read: color (8-bit BGR), grayscale (8-bit) or unchanged");
    declare_read_limits<Settings>(c);
    c.once_per_run();
  }

  void open(const Params& p) override { s_ = p.settings<Settings>(); }

  void process(Context& ctx) override {
    ctx.out("image", read_image(s_.path, s_.mode, {s_.strict, s_.max_pixels}, ctx));
  }

 private:
  Settings s_;
};

}  // namespace

void register_image_file(Registrar& r) { r.stage<ImageFile>("io.ImageFile"); }

}  // namespace vp::io
