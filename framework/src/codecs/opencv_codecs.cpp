// The image codecs module: libvpipe dlopens it the first time an image file is read or written
// (see vp/image_files.hpp), so that only then is OpenCV's imgcodecs and all it links loaded.
// Its two functions are its whole interface, in C so that no C++ name mangling ties the versions.
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#define VP_CODECS_EXPORT extern "C" __attribute__((visibility("default")))

// Returns false and sets `error` when OpenCV throws; an undecodable file is an empty `out`.
VP_CODECS_EXPORT bool vp_codecs_decode_file(const char* path, int flags, cv::Mat* out, std::string* error) {
  try {
    *out = cv::imread(path, flags);
    return true;
  } catch (const cv::Exception& e) {
    *error = e.err;
    return false;
  }
}

VP_CODECS_EXPORT bool vp_codecs_encode(const char* extension, const cv::Mat* image, std::vector<unsigned char>* bytes,
                                       std::string* error) {
  try {
    if (cv::imencode(extension, *image, *bytes)) return true;
    *error = "OpenCV cannot encode it";
  } catch (const cv::Exception& e) {
    *error = e.err;
  }
  return false;
}
