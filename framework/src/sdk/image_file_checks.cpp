// What a JPEG, PNG or PNM file's structure says before it is decoded: whether it was cut short
// (JPEG, PNG), and its size. libjpeg decodes a truncated JPEG as far as it goes, greys the rest
// and only prints "Premature end of JPEG file" to stderr; cv::imread then returns the pixels as
// if nothing happened (84 of 120 truncated JPEGs of a test corpus were recorded `ok`). And a
// 160 KB JPEG whose header says 20000×30000 took 188 s and 10 GB to decode.
#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>
#include <vp/image_files.hpp>

#include "../codecs/png_chunks.hpp"
#include "../codecs/pnm_header.hpp"

namespace vp {

namespace {

using Bytes = std::vector<unsigned char>;

std::string cut_short(const std::string& path, std::size_t size, const char* what) {
  return "image '" + path + "' is truncated: its " + std::to_string(size) + " bytes end before " + what;
}

// Whether a JPEG reaches its end, noting the first frame's size on the way: SOI, then segments
// (FF marker, 2-byte length) up to each start of scan, whose entropy-coded data runs to the next
// marker that is neither a stuffed FF 00 nor a restart marker, and so on until EOI (FF D9).
// Bytes where a marker should be are skipped to the next FF, as libjpeg does (with a warning):
// the size of a frame behind them is the one it decodes.
bool walk_jpeg(const Bytes& b, cv::Size& size) {
  std::size_t i = 2;
  const std::size_t n = b.size();
  while (i < n) {
    while (i < n && b[i] != 0xFF) ++i;  // extraneous bytes
    while (i < n && b[i] == 0xFF) ++i;  // fill bytes
    if (i >= n) return false;
    const unsigned marker = b[i++];
    if (marker == 0xD9) return true;
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;  // no length
    if (i + 2 > n) return false;
    const std::size_t length = (std::size_t{b[i]} << 8) | b[i + 1];
    if (length < 2) {  // libjpeg reads on after the length (or gives up, in a marker it must read)
      i += 2;
      continue;
    }
    const bool frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (frame && size.empty() && i + 7 <= n) size = cv::Size((b[i + 5] << 8) | b[i + 6], (b[i + 3] << 8) | b[i + 4]);
    i += length;
    if (marker != 0xDA) continue;
    while (i + 1 < n && !(b[i] == 0xFF && b[i + 1] != 0x00 && (b[i + 1] < 0xD0 || b[i + 1] > 0xD7))) ++i;
    if (i + 1 >= n) return false;
  }
  return false;
}

Bytes read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

std::uint32_t big_endian32(const Bytes& b, std::size_t i) {
  return (std::uint32_t{b[i]} << 24) | (std::uint32_t{b[i + 1]} << 16) | (std::uint32_t{b[i + 2]} << 8) | b[i + 3];
}

}  // namespace

ImageFileHeader inspect_image_file(const std::string& path) {
  const Bytes b = read_file(path);
  ImageFileHeader h;
  if (b.size() >= 2 && b[0] == 0xFF && b[1] == 0xD8 && !walk_jpeg(b, h.size)) {
    h.truncated = cut_short(path, b.size(), "JPEG's end-of-image marker");
  }
  if (b.size() >= 8 && std::equal(kPng, kPng + 8, b.begin())) {
    if (b.size() >= 24 && b[12] == 'I' && b[13] == 'H' && b[14] == 'D' && b[15] == 'R') {
      h.size = cv::Size(static_cast<int>(std::min<std::uint32_t>(big_endian32(b, 16), 1u << 30)),
                        static_cast<int>(std::min<std::uint32_t>(big_endian32(b, 20), 1u << 30)));
    }
    if (!codecs::walk_png_chunks(b).reaches_iend) h.truncated = cut_short(path, b.size(), "PNG's IEND chunk");
  }
  if (codecs::is_pnm(b)) {
    try {
      codecs::PnmReader in{b};
      const codecs::PnmHeader pnm = codecs::read_pnm_header(in);
      h.size = cv::Size(pnm.width, pnm.height);
    } catch (const std::runtime_error&) {  // a malformed header: the decoder says why
    }
  }
  return h;
}

}  // namespace vp
