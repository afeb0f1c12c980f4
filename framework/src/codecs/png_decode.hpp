#pragma once
// PNG files decoded through libpng with handlers of our own, instead of cv::imread's: under
// OpenCV's decoder libpng prints its errors and warnings ("libpng error: Read Error", "libpng
// warning: iCCP: known incorrect sRGB profile") straight to stderr. Here they are returned. The
// pixels are cv::imread's: libpng is asked for the same transformations OpenCV 4.6 asks for, and
// the same EXIF orientation is applied.
#include <string>
#include <vector>

#include "imread_rules.hpp"

namespace vp::codecs {

// Whether `bytes` start with the PNG signature.
bool is_png(const std::vector<unsigned char>& bytes);

// Decodes a PNG as cv::imread(path, flags) would (flags IMREAD_COLOR, IMREAD_GRAYSCALE or
// IMREAD_UNCHANGED), within OpenCV's size limits, checked from the header before anything is
// allocated. Returns an empty matrix with the reason in `error` when libpng gives up (a cut file,
// a bad checksum on image data) or the image is over them. libpng's warnings go to
// `warnings.notes`: none of them means guessed pixels, since libpng stops at damaged image data.
cv::Mat decode_png(const std::vector<unsigned char>& bytes, int flags, std::string& error, DecodeWarnings& warnings);

}  // namespace vp::codecs
