#include "jpeg_decode.hpp"

#include <algorithm>
#include <csetjmp>
#include <cstdio>  // before jpeglib.h, which needs FILE
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <jpeglib.h>
// after jpeglib.h: the warning codes
#include <jerror.h>

namespace vp::codecs {

namespace {

struct ErrorManager {
  jpeg_error_mgr pub;
  std::jmp_buf give_up;
  DecodeWarnings* warnings;
};

// The warnings that mean the pixels past them are guessed.
bool is_damage(int code) {
  switch (code) {
    case JWRN_ARITH_BAD_CODE:
    case JWRN_BOGUS_PROGRESSION:
    case JWRN_EXTRANEOUS_DATA:
    case JWRN_HIT_MARKER:
    case JWRN_HUFF_BAD_CODE:
    case JWRN_JPEG_EOF:
    case JWRN_MUST_RESYNC: return true;
    default: return false;
  }
}

std::string message_of(j_common_ptr info) {
  char text[JMSG_LENGTH_MAX];
  (*info->err->format_message)(info, text);
  return text;
}

[[noreturn]] void on_error(j_common_ptr info) { std::longjmp(reinterpret_cast<ErrorManager*>(info->err)->give_up, 1); }

// Level -1 is a warning; others are trace messages. Nothing may be thrown through libjpeg's frames.
void on_message(j_common_ptr info, int level) noexcept {
  if (level >= 0) return;
  auto* manager = reinterpret_cast<ErrorManager*>(info->err);
  ++manager->pub.num_warnings;
  char text[JMSG_LENGTH_MAX];
  (*info->err->format_message)(info, text);
  keep_warning(is_damage(manager->pub.msg_code) ? manager->warnings->damage : manager->warnings->notes, text);
}

void never_print(j_common_ptr) {}

// As OpenCV's icvCvt_CMYK2BGR_8u_C4C3R: libjpeg gives Adobe's inverted CMYK.
cv::Mat bgr_of_cmyk(const cv::Mat& cmyk) {
  cv::Mat bgr(cmyk.size(), CV_8UC3);
  for (int y = 0; y < cmyk.rows; ++y) {
    const unsigned char* in = cmyk.ptr<unsigned char>(y);
    unsigned char* out = bgr.ptr<unsigned char>(y);
    for (int x = 0; x < cmyk.cols; ++x, in += 4, out += 3) {
      const int k = in[3];
      out[2] = static_cast<unsigned char>(k - ((255 - in[0]) * k >> 8));
      out[1] = static_cast<unsigned char>(k - ((255 - in[1]) * k >> 8));
      out[0] = static_cast<unsigned char>(k - ((255 - in[2]) * k >> 8));
    }
  }
  return bgr;
}

// The libjpeg part, between setjmp and longjmp: no object with a destructor lives across a libjpeg
// call in here (a longjmp would skip it); `pixels`, `orientation` and `error` belong to the caller.
bool run_libjpeg(jpeg_decompress_struct& info, ErrorManager& errors, const std::vector<unsigned char>& bytes, int flags,
                 cv::Mat& pixels, int& orientation, std::string& error) {
  if (setjmp(errors.give_up) != 0) {
    error = "libjpeg: " + message_of(reinterpret_cast<j_common_ptr>(&info));
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, bytes.data(), static_cast<unsigned long>(bytes.size()));
  jpeg_save_markers(&info, JPEG_APP0 + 1, 0xffff);
  jpeg_read_header(&info, TRUE);
  error = over_opencv_limits(info.image_width, info.image_height);
  if (!error.empty()) return false;
  const bool cmyk = info.num_components == 4;
  const bool grey = flags == cv::IMREAD_GRAYSCALE || (flags == cv::IMREAD_UNCHANGED && info.num_components == 1);
  info.out_color_space = cmyk ? JCS_CMYK : grey ? JCS_GRAYSCALE : JCS_EXT_BGR;
  jpeg_start_decompress(&info);
  pixels.create(static_cast<int>(info.output_height), static_cast<int>(info.output_width),
                CV_8UC(info.output_components));
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = pixels.ptr<unsigned char>(static_cast<int>(info.output_scanline));
    jpeg_read_scanlines(&info, &row, 1);
  }
  // The first APP1 only, as OpenCV reads it (an XMP one first hides the EXIF orientation).
  const jpeg_marker_struct* app1 = info.marker_list;
  if (app1 != nullptr && app1->data_length > 6 && std::memcmp(app1->data, "Exif\0\0", 6) == 0)
    orientation = exif_orientation(app1->data + 6, app1->data_length - 6);
  jpeg_finish_decompress(&info);
  return true;
}

}  // namespace

bool is_jpeg(const std::vector<unsigned char>& bytes) {
  return bytes.size() >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff;
}

cv::Mat decode_jpeg(const std::vector<unsigned char>& bytes, int flags, std::string& error, DecodeWarnings& warnings) {
  jpeg_decompress_struct info{};
  ErrorManager errors{};
  info.err = jpeg_std_error(&errors.pub);
  errors.pub.error_exit = on_error;
  errors.pub.emit_message = on_message;
  errors.pub.output_message = never_print;
  errors.warnings = &warnings;
  struct Destroy {
    jpeg_decompress_struct& info;
    ~Destroy() { jpeg_destroy_decompress(&info); }  // a no-op on one never created
  } destroy{info};                                  // also when pixels.create() throws
  cv::Mat pixels;
  int orientation = 1;
  if (!run_libjpeg(info, errors, bytes, flags, pixels, orientation, error)) return {};
  if (pixels.channels() == 4) {
    pixels = bgr_of_cmyk(pixels);
    if (flags == cv::IMREAD_GRAYSCALE) cv::cvtColor(pixels, pixels, cv::COLOR_BGR2GRAY);
  }
  if (flags != cv::IMREAD_UNCHANGED) apply_orientation(pixels, orientation);
  return pixels;
}

}  // namespace vp::codecs
