#pragma once
// The io plugin's node types; each source file registers its own.
#include <string>
#include <utility>
#include <vector>
#include <vp/vp.hpp>

namespace vp::io {

void register_image_folder(Registrar& r);
void register_image_file(Registrar& r);
void register_json_lines(Registrar& r);
void register_image_writer(Registrar& r);

// The `mode` parameter's choices.
inline const std::vector<std::pair<std::string, ReadMode>> kReadModes{
    {"color", ReadMode::color}, {"grayscale", ReadMode::grayscale}, {"unchanged", ReadMode::unchanged}};

// What io.ImageFolder lists by default: photos, not the .pgm/.ppm edge maps and templates that
// often sit beside them (list those with `pattern`).
inline constexpr const char* kPhotoPatterns = "*.png;*.jpg;*.jpeg;*.bmp;*.tif;*.tiff;*.webp";

// Reads an image file; throws vp::Error naming the file when it is missing, unreadable or not a
// decodable image. A JPEG or PNG cut short is an error too when `strict`, else a warning of the
// item's (`ctx`) and decoded as far as it goes.
Image read_image(const std::string& path, ReadMode mode, bool strict, Context& ctx);

inline constexpr const char* kStrictDoc =
    "A JPEG or PNG cut short (no end marker) is an error; false: a warning in the record, decoded as far as it goes";

}  // namespace vp::io
