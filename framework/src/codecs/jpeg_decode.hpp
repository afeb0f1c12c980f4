#pragma once
// JPEG files decoded through libjpeg with an error manager of our own, instead of cv::imread's:
// libjpeg prints its warnings about damaged data ("Corrupt JPEG data: 40 extraneous bytes before
// marker 0xc0", "Premature end of JPEG file") straight to stderr, and OpenCV's decoder leaves
// that in place. Here they are returned, for the reader to record or refuse. The pixels are
// cv::imread's: the same colour conversions and the same EXIF orientation applied.
#include <string>
#include <vector>

#include "imread_rules.hpp"

namespace vp::codecs {

// Whether `bytes` start like a JPEG file (FF D8 FF).
bool is_jpeg(const std::vector<unsigned char>& bytes);

// Decodes a JPEG as cv::imread(path, flags) would (flags IMREAD_COLOR, IMREAD_GRAYSCALE or
// IMREAD_UNCHANGED), within OpenCV's size limits (2^20 a side, 2^30 pixels, or
// OPENCV_IO_MAX_IMAGE_PIXELS), checked from the header before anything is allocated. Returns an
// empty matrix with the reason in `error` when libjpeg gives up or the image is over them.
cv::Mat decode_jpeg(const std::vector<unsigned char>& bytes, int flags, std::string& error, DecodeWarnings& warnings);

}  // namespace vp::codecs
