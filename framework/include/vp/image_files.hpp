#pragma once
// Reading and encoding image files. The SDK does it through OpenCV's imgcodecs, loaded the first
// time an image is read or written: on Debian imgcodecs pulls in some 120 libraries (GDAL,
// poppler, HDF5, MariaDB) and 0.13 s of start-up, which `vpipe validate` and every run that reads
// no image file should not pay. Plugins call these instead of linking imgcodecs themselves.
#include <opencv2/core.hpp>
#include <string>
#include <vector>
#include <vp/export.hpp>

namespace vp {

// How to decode: as 3-channel BGR, as one channel, or as stored (depth and alpha kept).
enum class ReadMode { color, grayscale, unchanged };

// The decoded pixels of an image file, or an empty matrix when the file is not a decodable image
// (cv::imread's contract; JPEG EXIF orientation is applied). Throws vp::Error, naming the file,
// when OpenCV throws, and when the codecs cannot be loaded.
VP_API cv::Mat decode_image_file(const std::string& path, ReadMode mode);

// Why a JPEG or PNG file looks cut short — "image '<path>' is truncated: ..." — or "" when it
// does not (or is of another format). cv::imread decodes a truncated JPEG as far as it goes and
// reports nothing but a line libjpeg prints to stderr; readers check this first.
VP_API std::string truncated_image_problem(const std::string& path);

// Encodes `image` in the format of `extension` (".png", ".jpg", ...) into `bytes`. Throws vp::Error
// with OpenCV's reason when the format or the image's depth and channels are not supported.
VP_API void encode_image(const cv::Mat& image, const std::string& extension, std::vector<unsigned char>& bytes);

}  // namespace vp
