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
  static void declare(Contract& c) {
    c.doc("Writes an image per successful item to <dir>/<item><suffix>.<format>.");
    c.input<Image>("image", "The image to write (8-bit for jpg; 8- or 16-bit for png and tiff)");
    c.required_param("dir", ParamType::string, "Output folder (created if missing)");
    c.param("suffix", "", "Appended to the item's name");
    c.param("format", "png", "File format").one_of({"png", "jpg", "tiff", "bmp", "pgm", "ppm"});
  }

  void open(const Params& p, const RunOptions&) override {
    dir_ = p.get<std::string>("dir");
    suffix_ = p.get<std::string>("suffix");
    format_ = p.get<std::string>("format");
  }

  void write(const Context& ctx, const ItemReport& report) override {
    if (report.status != ItemStatus::ok) return;
    const Image& image = ctx.in<Image>("image");
    std::filesystem::path name = report.item.key + suffix_ + "." + format_;
    if (name.is_absolute() || std::any_of(name.begin(), name.end(), [](const auto& part) { return part == ".."; })) {
      throw Error("item name '" + report.item.key + "' would write outside '" + dir_ + "'");
    }
    if (image.pixels.empty()) throw Error("the image of item '" + report.item.key + "' is empty; nothing to write");
    std::filesystem::path path = std::filesystem::path(dir_) / name;
    std::vector<uchar> bytes;
    bool ok = false;
    try {
      ok = cv::imencode("." + format_, image.pixels, bytes);
    } catch (const cv::Exception& e) {
      throw Error("cannot encode the " + std::string(depth_name(image.pixels.depth())) + " image of item '" +
                  report.item.key + "' as " + format_ + ": " + e.err);
    }
    if (!ok) throw Error("cannot encode the image of item '" + report.item.key + "' as " + format_);
    write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  }

 private:
  std::string dir_, suffix_, format_;
};

}  // namespace

void register_image_writer(Registrar& r) { r.sink<ImageWriter>("io.ImageWriter"); }

}  // namespace vp::io
