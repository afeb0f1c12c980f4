#include "imread_rules.hpp"

#include <algorithm>
#include <cstdlib>

namespace vp::codecs {

namespace {
constexpr std::size_t kMaxWarnings = 8;
}

void keep_warning(std::vector<std::string>& list, const char* message) noexcept {
  try {
    const std::string text = message;
    if (list.size() < kMaxWarnings && std::find(list.begin(), list.end(), text) == list.end()) list.push_back(text);
  } catch (...) {  // out of memory for a message: the decoding goes on without it
  }
}

std::string over_opencv_limits(unsigned long width, unsigned long height) {
  static const double max_pixels = [] {
    const char* env = std::getenv("OPENCV_IO_MAX_IMAGE_PIXELS");
    return env != nullptr && std::atof(env) > 0 ? std::atof(env) : double(1 << 30);
  }();
  if (width <= (1ul << 20) && height <= (1ul << 20) && double(width) * double(height) <= max_pixels) return {};
  return "its header says " + std::to_string(width) + "x" + std::to_string(height) +
         " pixels, over the decoder's limit (2^20 a side, 2^30 pixels or OPENCV_IO_MAX_IMAGE_PIXELS)";
}

int exif_orientation(const unsigned char* tiff, std::size_t size) {
  if (tiff == nullptr || size < 8) return 1;
  const bool little = tiff[0] == 'I' && tiff[1] == 'I';
  if (!little && !(tiff[0] == 'M' && tiff[1] == 'M')) return 1;
  auto u16 = [&](std::size_t at) {
    return little ? static_cast<unsigned>(tiff[at] | tiff[at + 1] << 8)
                  : static_cast<unsigned>(tiff[at] << 8 | tiff[at + 1]);
  };
  auto u32 = [&](std::size_t at) {
    return little ? static_cast<std::size_t>(u16(at)) | static_cast<std::size_t>(u16(at + 2)) << 16
                  : static_cast<std::size_t>(u16(at)) << 16 | static_cast<std::size_t>(u16(at + 2));
  };
  const std::size_t ifd = u32(4);
  if (ifd > size || size - ifd < 2) return 1;
  const std::size_t entries = u16(ifd);
  for (std::size_t e = 0; e < entries && ifd + 2 + 12 * (e + 1) <= size; ++e) {
    const std::size_t at = ifd + 2 + 12 * e;
    if (u16(at) == 0x0112 && u16(at + 2) == 3) {  // Orientation, a SHORT
      const unsigned value = u16(at + 8);
      return value >= 1 && value <= 8 ? static_cast<int>(value) : 1;
    }
  }
  return 1;
}

void apply_orientation(cv::Mat& image, int orientation) {
  switch (orientation) {
    case 2: cv::flip(image, image, 1); break;
    case 3: cv::flip(image, image, -1); break;
    case 4: cv::flip(image, image, 0); break;
    case 5: cv::transpose(image, image); break;
    case 6: cv::transpose(image, image), cv::flip(image, image, 1); break;
    case 7: cv::transpose(image, image), cv::flip(image, image, -1); break;
    case 8: cv::transpose(image, image), cv::flip(image, image, 0); break;
    default: break;
  }
}

}  // namespace vp::codecs
