#pragma once
// A PNG's chunks walked by their length fields (4-byte length, type, data, CRC) from the signature
// to IEND, without decoding: whether the file holds them all. Shared by the header checks before
// decoding (inspect_image_file) and the decoder, which refuses a chunk that runs past the file's
// end before libpng allocates what its length claims (a 64-byte file claimed a 1.7 GB tEXt).
#include <cstdint>
#include <string>
#include <vector>

namespace vp::codecs {

struct PngChunkWalk {
  bool reaches_iend = false;     // every chunk up to IEND is whole
  std::string cut_type;          // else the chunk that runs past the end ("" if cut between chunks)
  std::uint64_t cut_length = 0;  // the data length it claims
  std::uint64_t bytes_left = 0;  // and what the file holds from its data on
};

// Walks a file that starts with the PNG signature.
PngChunkWalk walk_png_chunks(const std::vector<unsigned char>& bytes);

}  // namespace vp::codecs
