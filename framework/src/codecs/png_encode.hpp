#pragma once
// PNG files encoded through libpng rather than cv::imencode, so that writing overlays and taps
// does not load OpenCV's imgcodecs. The bytes are imencode's: OpenCV 4.6's PngEncoder settings
// (the Sub filter, zlib's fastest level, run-length strategy) with the same libpng and zlib.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace vp::codecs {

// Whether encode_png takes `image`: 1, 3 (BGR) or 4 (BGRA) channels, of any depth (other depths
// than 8- and 16-bit are saturated to 8-bit first, as imencode does).
bool png_encodes(const cv::Mat& image);

// Encodes `image` as a PNG into `bytes`. Returns false with libpng's reason in `error`.
bool encode_png(const cv::Mat& image, std::vector<unsigned char>& bytes, std::string& error);

}  // namespace vp::codecs
