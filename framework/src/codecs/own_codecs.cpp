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

namespace {

// Decodes the bytes of a JPEG, a PNG or a PNM as cv::imread would; kNotMine for anything else.
int decode(const std::vector<unsigned char>& bytes, int flags, cv::Mat& out, std::string& error,
           std::vector<std::string>& damage, std::vector<std::string>& notes) {
  try {
    if (is_pnm(bytes)) {
      out = decode_pnm(bytes, flags, error);
      return error.empty() ? kDone : kFailed;
    }
    DecodeWarnings warnings;
    if (is_jpeg(bytes)) {
      out = decode_jpeg(bytes, flags, error, warnings);
    } else if (is_png(bytes)) {
      out = decode_png(bytes, flags, error, warnings);
    } else {
      return kNotMine;
    }
    damage = std::move(warnings.damage);
    notes = std::move(warnings.notes);
    return out.empty() ? kFailed : kDone;
  } catch (const std::exception& e) {  // out of memory, or an OpenCV error converting pixels
    error = e.what();
    return kFailed;
  }
}

}  // namespace

// Decodes `path` if it is a JPEG, a PNG or a PNM, read whole only when its first 32 bytes say so.
VP_CODECS_EXPORT int vp_codecs_decode(const char* path, int flags, cv::Mat* out, std::string* error,
                                      std::vector<std::string>* damage, std::vector<std::string>* notes) {
  try {
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> bytes(32);
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    bytes.resize(static_cast<std::size_t>(in.gcount()));
    if (!is_jpeg(bytes) && !is_png(bytes) && !is_pnm(bytes)) return kNotMine;
    in.clear();
    // The rest in one read where the size is known (a byte at a time through a stream iterator
    // took 2 ms for a 2 MB edge map, 4 times OpenCV's whole decode), else as it comes (a pipe).
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(static_cast<std::streamoff>(bytes.size()));
    if (size > static_cast<std::streamoff>(bytes.size()) && in) {
      const std::size_t head = bytes.size();
      bytes.resize(static_cast<std::size_t>(size));
      in.read(reinterpret_cast<char*>(bytes.data() + head), static_cast<std::streamsize>(bytes.size() - head));
      bytes.resize(head + static_cast<std::size_t>(in.gcount()));
    } else {
      in.clear();
      bytes.insert(bytes.end(), std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    return decode(bytes, flags, *out, *error, *damage, *notes);
  } catch (const std::exception& e) {  // out of memory reading it
    *error = e.what();
    return kFailed;
  }
}

VP_CODECS_EXPORT int vp_codecs_decode_bytes(const std::vector<unsigned char>* bytes, int flags, cv::Mat* out,
                                            std::string* error, std::vector<std::string>* damage,
                                            std::vector<std::string>* notes) {
  return decode(*bytes, flags, *out, *error, *damage, *notes);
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
