// Example config:
//   sinks:
//     - type: io.ImageWriter
//       in: {image: overlay.image}              # or, for a stage in a map: {views: overlay.image}
//       params: {dir: "${output}/overlays", suffix: "_overlay", format: png}
//
// Writes one image per successful item to <dir>/<item><suffix>.<format> (per view of a set of
// views: <dir>/<item>/<view><suffix>.<format>), each file atomically (a temporary file renamed
// into place), so an interrupted run never leaves a truncated image. An image it cannot write
// fails that item (the results record says why); the run goes on.

#include "stages.hpp"

namespace vp::io {

namespace {

class ImageWriter final : public Sink {
 public:
  struct Settings {
    std::string dir, suffix;
    std::string format = "png";
  };

  static void declare(Contract& c) {
    c.doc(
        "Writes an image per successful item to <dir>/<item><suffix>.<format>, or one per view to "
        "<dir>/<item>/<view><suffix>.<format>.");
    c.optional_input<Image>("image", "The image to write (8-bit for jpg; 8- or 16-bit for png and tiff)");
    c.optional_input<Views<Image>>("views", "Or: an image per view (the output of a stage in a map)");
    c.exactly_one_of({"image", "views"});
    c.required_param("dir", &Settings::dir, "Output folder (created if missing)");
    c.param("suffix", &Settings::suffix, "", "Appended to the item's (or view's) name");
    c.param("format", &Settings::format, "png", "File format").one_of({"png", "jpg", "tiff", "bmp", "pgm", "ppm"});
  }

  void open(const Params& p, const RunOptions&) override { s_ = p.settings<Settings>(); }

  void write(const Context& ctx, const ItemReport& report) override {
    if (report.status != ItemStatus::ok) return;
    const std::string& key = report.item.key;
    if (ctx.has("image")) {
      write_image(ctx.in<Image>("image"), path_inside(s_.dir, key + s_.suffix + "." + s_.format), key);
      return;
    }
    for (auto [view, image] : ctx.in<Views<Image>>("views")) {
      write_image(image, path_inside(s_.dir, std::filesystem::path(key) / (view.name + s_.suffix + "." + s_.format)),
                  key + "' view '" + view.name);
    }
  }

 private:
  void write_image(const Image& image, const std::filesystem::path& path, const std::string& what) const {
    if (image.pixels.empty()) throw Error("the image of item '" + what + "' is empty; nothing to write");
    std::vector<uchar> bytes;
    try {
      encode_image(image.pixels, "." + s_.format, bytes);
    } catch (const Error& e) {
      throw Error("cannot encode the " + std::string(depth_name(image.pixels.depth())) + " image of item '" + what +
                  "' as " + s_.format + ": " + e.what());
    }
    write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  }

  Settings s_;
};

}  // namespace

void register_image_writer(Registrar& r) { r.sink<ImageWriter>("io.ImageWriter"); }

}  // namespace vp::io
