#include "png_chunks.hpp"

namespace vp::codecs {

PngChunkWalk walk_png_chunks(const std::vector<unsigned char>& b) {
  PngChunkWalk walk;
  std::size_t i = 8;
  while (i + 8 <= b.size()) {
    const std::uint64_t length =
        (std::uint64_t{b[i]} << 24) | (std::uint64_t{b[i + 1]} << 16) | (std::uint64_t{b[i + 2]} << 8) | b[i + 3];
    const std::string type(b.begin() + static_cast<long>(i) + 4, b.begin() + static_cast<long>(i) + 8);
    if (i + 12 + length > b.size()) {
      walk.cut_type = type;
      walk.cut_length = length;
      walk.bytes_left = b.size() - i - 8;
      return walk;
    }
    if (type == "IEND") {
      walk.reaches_iend = true;
      return walk;
    }
    i += 12 + length;
  }
  return walk;
}

}  // namespace vp::codecs
