// Fuzz target: images as the image sources read them (header, pixel limit, then decoding), as
// PNG, JPEG or any other extension (OpenCV goes by the bytes).
#include <array>
#include <vp/stage.hpp>

#include "fuzz_file.hpp"
#include "image_read.hpp"

namespace {

// The one Context call read_image makes is warn().
class WarningsOnly final : public vp::Context {
 public:
  const vp::ItemSpec& item() const override { return item_; }
  const vp::View& view() const override { return view_; }
  const vp::Payload* find_input(std::string_view) const override { return nullptr; }
  std::vector<std::string> input_ports() const override { return {}; }
  void set_output(std::string_view, vp::Payload) override {}
  void warn(std::string) override {}
  const vp::Deadline& deadline() const override { return deadline_; }

 private:
  vp::ItemSpec item_;
  vp::View view_;
  vp::Deadline deadline_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The first byte: its high bit, strict; its value mod 6, the extension; its value / 6 mod 3, the mode.
  const bool strict = size == 0 || data[0] < 128;
  const vp::ReadMode mode =
      size == 0 ? vp::ReadMode::color
                : std::array{vp::ReadMode::color, vp::ReadMode::grayscale, vp::ReadMode::unchanged}[data[0] / 6 % 3];
  const std::string ext = vp::fuzz::fuzz_extension(data, size, {".png", ".jpg", ".bmp", ".tif", ".webp", ".pgm"});
  vp::fuzz::expect_named_errors_only(vp::fuzz::fuzz_file(data, size, ext), [&](const std::string& path) {
    WarningsOnly ctx;
    // A limit of 4 MP keeps each input's decode small; the limit itself is what is exercised.
    (void)vp::io::read_image(path, mode, {strict, 4e6}, ctx);
  });
  return 0;
}
