#pragma once
// Reading and encoding image files, with cv::imread's pixels and cv::imencode's bytes. The SDK
// decodes JPEG, PNG and PNM files and encodes PNGs itself, through libjpeg and libpng, in a
// module loaded the first time an image is read or written; it loads OpenCV's imgcodecs only for
// a file in another format (BMP, TIFF, WebP, ...): on Debian imgcodecs pulls in some 120
// libraries (GDAL, poppler, HDF5, MariaDB) and 0.1 s of start-up, which `vpipe validate` and
// most runs should not pay. Plugins call these instead of linking imgcodecs themselves.
#include <opencv2/core.hpp>
#include <string>
#include <vector>
#include <vp/export.hpp>

namespace vp {

// How to decode: as 3-channel BGR, as one channel, or as stored (depth and alpha kept).
enum class ReadMode { color, grayscale, unchanged };

// What a decoder warned of while it decoded a file, each "image '<path>': <message>".
struct DecoderWarnings {
  // The data is damaged and the pixels past it guessed (JPEG): "Corrupt JPEG data: 40 extraneous
  // bytes before marker 0xc0", "Premature end of JPEG file".
  std::vector<std::string> damage;
  // Anything else: "Warning: unknown JFIF revision number 2.01", "tEXt: CRC error" (libpng drops
  // the chunk), a bad ICC profile, what OpenCV's other decoders log.
  std::vector<std::string> notes;
};

// The decoded pixels of an image file, or an empty matrix when the file is not a decodable image
// (cv::imread's contract and pixels; EXIF orientation is applied). Throws vp::Error, naming the
// file, when OpenCV throws, libjpeg or libpng gives up or the image is over the decoder's limits,
// and when the codecs cannot be loaded. The decoder's warnings go to `warnings`, never to the
// terminal (since ABI 2.3).
VP_API cv::Mat decode_image_file(const std::string& path, ReadMode mode, DecoderWarnings& warnings);
// The same, the warnings given to log_warning.
VP_API cv::Mat decode_image_file(const std::string& path, ReadMode mode);
// The same for an image file's bytes held in memory (a PNG inside a cache file); `what` names them
// in the error and the warnings, as "image '<path>'" names a file: "look 3 of cache 'c.bin'"
// (since ABI 2.4).
VP_API cv::Mat decode_image_bytes(const std::vector<unsigned char>& bytes, const std::string& what, ReadMode mode,
                                  DecoderWarnings& warnings);

// What a JPEG's or PNG's structure says before it is decoded: readers check both first.
struct ImageFileHeader {
  // Its width and height as its header states them (empty for other formats, or when it does
  // not say): a 160 KB file whose header claims 20000×30000 takes gigabytes to decode.
  cv::Size size;
  // Why it looks cut short — "image '<path>' is truncated: ..." — or "": cv::imread decodes a
  // truncated JPEG as far as it goes and reports nothing but a line libjpeg prints to stderr.
  std::string truncated;
};
VP_API ImageFileHeader inspect_image_file(const std::string& path);

// Encodes `image` in the format of `extension` (".png", ".jpg", ...) into `bytes`. Throws vp::Error
// with OpenCV's reason when the format or the image's depth and channels are not supported.
VP_API void encode_image(const cv::Mat& image, const std::string& extension, std::vector<unsigned char>& bytes);

}  // namespace vp
