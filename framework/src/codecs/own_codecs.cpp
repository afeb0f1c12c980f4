// vp_codecs.so, vpipe's own image codecs module (codec_module.hpp): JPEGs, PNGs and PNMs decoded
// and PNGs encoded through libjpeg and libpng with handlers of our own, so that what the libraries
// say lands in the caller's lists instead of on stderr, and without OpenCV's imgcodecs.
#include <cctype>
#include <fstream>
#include <iterator>

#include "codec_module.hpp"
#include "jpeg_decode.hpp"
#include "png_decode.hpp"
#include "png_encode.hpp"
#include "pnm_decode.hpp"

using namespace vp::codecs;

// Decodes `path` as cv::imread would if it is a JPEG, a PNG or a PNM; kNotMine otherwise (read
// from its first 32 bytes). kFailed with the reason in `error` when the library gives up.
VP_CODECS_EXPORT int vp_codecs_decode(const char* path, int flags, cv::Mat* out, std::string* error,
                                      std::vector<std::string>* damage, std::vector<std::string>* notes) {
  try {
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> bytes(32);
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    bytes.resize(static_cast<std::size_t>(in.gcount()));
    const bool jpeg = is_jpeg(bytes), png = is_png(bytes), pnm = is_pnm(bytes);
    if (!jpeg && !png && !pnm) return kNotMine;
    in.clear();
    bytes.insert(bytes.end(), std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    DecodeWarnings warnings;
    if (pnm) {
      *out = decode_pnm(bytes, flags, *error);
      return error->empty() ? kDone : kFailed;
    }
    *out = jpeg ? decode_jpeg(bytes, flags, *error, warnings) : decode_png(bytes, flags, *error, warnings);
    *damage = std::move(warnings.damage);
    *notes = std::move(warnings.notes);
    return out->empty() ? kFailed : kDone;
  } catch (const std::exception& e) {  // out of memory, or an OpenCV error converting pixels
    *error = e.what();
    return kFailed;
  }
}

// Encodes PNGs of 1, 3 or 4 channels; kNotMine for other formats and channel counts.
VP_CODECS_EXPORT int vp_codecs_encode(const char* extension, const cv::Mat* image, std::vector<unsigned char>* bytes,
                                      std::string* error) {
  std::string format = extension;
  for (char& c : format) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (format != ".png" || !png_encodes(*image)) return kNotMine;
  try {
    return encode_png(*image, *bytes, *error) ? kDone : kFailed;
  } catch (const std::exception& e) {
    *error = e.what();
    return kFailed;
  }
}
