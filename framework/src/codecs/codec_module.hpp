#pragma once
// The interface of the two image codec modules libvpipe loads when it first reads or writes an
// image file (vp/image_files.hpp), both in the vpipe folder beside libvpipe:
// - vp_codecs.so, vpipe's own: JPEG, PNG and PNM decoding and PNG encoding through libjpeg and
//   libpng (a few milliseconds to load);
// - vp_imgcodecs.so, OpenCV's imgcodecs for every other format: it links some 120 libraries and
//   takes 0.1 s to load, so it is loaded only when a file is in none of vp_codecs' formats.
// Each exports the three functions below, in C so that no C++ name mangling ties the versions. Both
// are built and installed with libvpipe, never on their own: the C++ types across are safe.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#define VP_CODECS_EXPORT extern "C" __attribute__((visibility("default")))

namespace vp::codecs {

enum CodecStatus : int {
  kDone = 0,     // decoded (an empty matrix: the file is no image the module can decode), or encoded
  kFailed = 1,   // the reason is in `error`
  kNotMine = 2,  // not a format of this module's: ask the next one
};

// vp_codecs_decode(path, imread flags, pixels, error, damage warnings, other warnings)
using DecodeFn = int (*)(const char*, int, cv::Mat*, std::string*, std::vector<std::string>*,
                         std::vector<std::string>*);
// vp_codecs_decode_bytes(the file's bytes, imread flags, pixels, error, damage warnings, other warnings)
using DecodeBytesFn = int (*)(const std::vector<unsigned char>*, int, cv::Mat*, std::string*, std::vector<std::string>*,
                              std::vector<std::string>*);
// vp_codecs_encode(extension with its dot, image, bytes, error)
using EncodeFn = int (*)(const char*, const cv::Mat*, std::vector<unsigned char>*, std::string*);

}  // namespace vp::codecs
