// Example config:
//   sinks:
//     - type: io.ImageWriter
//       in: {image: overlay.image}
//       params: {dir: "${output}/overlays", suffix: "_overlay", format: png}
//
// Writes one image per successful item to <dir>/<item><suffix>.<format>, each file atomically
// (a temporary file renamed into place), so an interrupted run never leaves a truncated image.
// An image it cannot write fails that item (the results record says why); the run goes on.
#include <algorithm>
#include <opencv2/imgcodecs.hpp>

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
    c.doc("Writes an image per successful item to <dir>/<item><suffix>.<format>.");
    c.input<Image>("image", "The image to write (8-bit for jpg; 8- or 16-bit for png and tiff)");
    c.required_param("dir", &Settings::dir, "Output folder (created if missing)");
    c.param("suffix", &Settings::suffix, "", "Appended to the item's name");
    c.param("format", &Settings::format, "png", "File format").one_of({"png", "jpg", "tiff", "bmp", "pgm", "ppm"});
  }

  void open(const Params& p, const RunOptions&) override { s_ = p.settings<Settings>(); }

  void write(const Context& ctx, const ItemReport& report) override {
    if (report.status != ItemStatus::ok) return;
    const Image& image = ctx.in<Image>("image");
    const std::filesystem::path path = path_inside(s_.dir, report.item.key + s_.suffix + "." + s_.format);
    if (image.pixels.empty()) throw Error("the image of item '" + report.item.key + "' is empty; nothing to write");
    std::vector<uchar> bytes;
    bool ok = false;
    try {
      ok = cv::imencode("." + s_.format, image.pixels, bytes);
    } catch (const cv::Exception& e) {
      throw Error("cannot encode the " + std::string(depth_name(image.pixels.depth())) + " image of item '" +
                  report.item.key + "' as " + s_.format + ": " + e.err);
    }
    if (!ok) throw Error("cannot encode the image of item '" + report.item.key + "' as " + s_.format);
    write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  }

 private:
  Settings s_;
};

}  // namespace

void register_image_writer(Registrar& r) { r.sink<ImageWriter>("io.ImageWriter"); }

}  // namespace vp::io
