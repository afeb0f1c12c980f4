#pragma once
// What cv::imread does around its decoders, which ours (jpeg_decode.hpp, png_decode.hpp) must do
// alike so that their pixels are its pixels: its size limits and its EXIF orientation. And what
// ours return where OpenCV's print: the library's warnings.
#include <cstddef>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace vp::codecs {

// What a decoding library warned of: damage (the pixels past it are guessed) and anything else
// (a metadata chunk it ignored, a bad colour profile), each message once and a few at most.
struct DecodeWarnings {
  std::vector<std::string> damage;
  std::vector<std::string> notes;
};

// Adds `message` to `list` unless it is there already or the list is full (a library may repeat
// one warning per scan line). Never throws: it is called from C libraries' callbacks.
void keep_warning(std::vector<std::string>& list, const char* message) noexcept;

// OpenCV's limits on what it decodes (validateInputImageSize): 2^20 a side and 2^30 pixels, or
// OPENCV_IO_MAX_IMAGE_PIXELS. Returns "" when `width` x `height` is within them, else the error.
std::string over_opencv_limits(unsigned long width, unsigned long height);

// The orientation (1 to 8) an EXIF block gives from its TIFF header on, or 1.
int exif_orientation(const unsigned char* tiff, std::size_t size);

// Turns `image` upright as OpenCV's ApplyExifOrientation does.
void apply_orientation(cv::Mat& image, int orientation);

}  // namespace vp::codecs
