#pragma once
// A PBM, PGM or PPM file's header (P1 to P6), read as OpenCV 4.6's PxMDecoder reads it. Shared by
// the PNM decoder (pnm_decode.cpp) and the header checks before decoding (inspect_image_file),
// which take the size from it for the sources' max_pixels.
#include <cstddef>
#include <vector>

namespace vp::codecs {

// Whether `bytes` start like a PBM, PGM or PPM file: "P1" to "P6" and a blank.
bool is_pnm(const std::vector<unsigned char>& bytes);

// A file's bytes read as OpenCV's RLByteStream reads them: reading past the end is an error.
struct PnmReader {
  const std::vector<unsigned char>& bytes;
  std::size_t at = 0;

  int next();  // throws std::runtime_error("PNM: the file ends early")
};

// OpenCV's ReadNumber: skips blanks and '#' comments, reads up to `max_digits` digits (0: all)
// and, unless it stopped there, swallows the one byte after them, whatever it is. Throws
// std::runtime_error on a byte that is none of those, a number over INT_MAX, or the file's end.
int read_pnm_number(PnmReader& in, int max_digits = 0);

struct PnmHeader {
  int kind = 0;  // the digit after 'P'
  int width = 0, height = 0, maxval = 0;
  [[nodiscard]] bool bitmap() const { return kind == 1 || kind == 4; }
  [[nodiscard]] bool binary() const { return kind >= 4; }
  [[nodiscard]] int channels() const { return kind == 3 || kind == 6 ? 3 : 1; }
  [[nodiscard]] bool wide() const { return maxval > 255; }  // 16-bit samples
};

// Reads the header of a file is_pnm() took, leaving `in` where the samples start. Throws
// std::runtime_error as read_pnm_number does, and on a maximum over 65535.
PnmHeader read_pnm_header(PnmReader& in);

}  // namespace vp::codecs
