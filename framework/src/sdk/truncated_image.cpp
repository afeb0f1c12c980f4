// Whether a JPEG or PNG file was cut short. libjpeg decodes a truncated JPEG as far as it goes,
// greys the rest and only prints "Premature end of JPEG file" to stderr; cv::imread then returns
// the pixels as if nothing happened (84 of 120 truncated JPEGs of a test corpus were recorded
// `ok`). Walking the file's structure to its end marker tells without decoding.
#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>
#include <vp/image_files.hpp>

namespace vp {

namespace {

using Bytes = std::vector<unsigned char>;

std::string cut_short(const std::string& path, std::size_t size, const char* what) {
  return "image '" + path + "' is truncated: its " + std::to_string(size) + " bytes end before " + what;
}

// JPEG: SOI, then segments (FF marker, 2-byte length) up to each start of scan, whose
// entropy-coded data runs to the next marker that is neither a stuffed FF 00 nor a restart
// marker, and so on until EOI (FF D9).
bool jpeg_complete(const Bytes& b) {
  std::size_t i = 2;
  const std::size_t n = b.size();
  while (i < n) {
    if (b[i] != 0xFF) return true;      // not a marker: corrupt, which the decoder reports itself
    while (i < n && b[i] == 0xFF) ++i;  // fill bytes
    if (i >= n) return false;
    const unsigned marker = b[i++];
    if (marker == 0xD9) return true;
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;  // no length
    if (i + 2 > n) return false;
    const std::size_t length = (std::size_t{b[i]} << 8) | b[i + 1];
    if (length < 2) return true;  // corrupt
    i += length;
    if (marker != 0xDA) continue;
    while (i + 1 < n && !(b[i] == 0xFF && b[i + 1] != 0x00 && (b[i + 1] < 0xD0 || b[i + 1] > 0xD7))) ++i;
    if (i + 1 >= n) return false;
  }
  return false;
}

// PNG: the signature, then chunks (4-byte length, type, data, CRC) until IEND.
bool png_complete(const Bytes& b) {
  std::size_t i = 8;
  while (i + 8 <= b.size()) {
    const std::uint64_t length =
        (std::uint64_t{b[i]} << 24) | (std::uint64_t{b[i + 1]} << 16) | (std::uint64_t{b[i + 2]} << 8) | b[i + 3];
    const bool end = b[i + 4] == 'I' && b[i + 5] == 'E' && b[i + 6] == 'N' && b[i + 7] == 'D';
    if (i + 12 + length > b.size()) return false;
    if (end) return true;
    i += 12 + length;
  }
  return false;
}

}  // namespace

std::string truncated_image_problem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const Bytes b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (b.size() >= 2 && b[0] == 0xFF && b[1] == 0xD8 && !jpeg_complete(b))
    return cut_short(path, b.size(), "JPEG's end-of-image marker");
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (b.size() >= 8 && std::equal(kPng, kPng + 8, b.begin()) && !png_complete(b))
    return cut_short(path, b.size(), "PNG's IEND chunk");
  return {};
}

}  // namespace vp
