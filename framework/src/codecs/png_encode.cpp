#include "png_encode.hpp"

#include <csetjmp>
#include <cstdio>
#include <new>

#include <png.h>
#include <zlib.h>

namespace vp::codecs {

namespace {

// What libpng's callbacks reach; as in png_decode.cpp, nothing may throw inside libpng's frames.
struct EncodeSession {
  std::vector<unsigned char>* bytes;
  std::jmp_buf give_up;
  char error[256];
};

[[noreturn]] void on_encode_error(png_structp png, png_const_charp message) {
  auto* session = static_cast<EncodeSession*>(png_get_error_ptr(png));
  std::snprintf(session->error, sizeof session->error, "%s", message);
  std::longjmp(session->give_up, 1);
}

void on_encode_warning(png_structp, png_const_charp) {}  // libpng warns of nothing an encoder of plain rows can do

void write_bytes(png_structp png, png_bytep data, std::size_t count) {
  auto* session = static_cast<EncodeSession*>(png_get_io_ptr(png));
  bool written = true;
  try {
    session->bytes->insert(session->bytes->end(), data, data + count);
  } catch (const std::bad_alloc&) {
    written = false;
  }
  if (!written) png_error(png, "out of memory");
}

void flush_nothing(png_structp) {}

// Between setjmp and longjmp: no object with a destructor lives across a libpng call in here.
bool encode_rows(png_structp png, png_infop info, EncodeSession& session, const cv::Mat& image) {
  if (setjmp(session.give_up) != 0) return false;
  png_set_write_fn(png, &session, write_bytes, flush_nothing);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(png, Z_BEST_SPEED);
  png_set_compression_strategy(png, Z_RLE);
  const int channels = image.channels();
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols), static_cast<png_uint_32>(image.rows),
               image.depth() == CV_8U ? 8 : 16,
               channels == 1   ? PNG_COLOR_TYPE_GRAY
               : channels == 3 ? PNG_COLOR_TYPE_RGB
                               : PNG_COLOR_TYPE_RGBA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_set_bgr(png);
  if (__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__) png_set_swap(png);
  for (int y = 0; y < image.rows; ++y) png_write_row(png, image.ptr<png_byte>(y));
  png_write_end(png, info);
  return true;
}

}  // namespace

bool png_encodes(const cv::Mat& image) {
  return image.channels() == 1 || image.channels() == 3 || image.channels() == 4;
}

bool encode_png(const cv::Mat& image, std::vector<unsigned char>& bytes, std::string& error) {
  cv::Mat rows = image;
  if (image.depth() != CV_8U && image.depth() != CV_16U) image.convertTo(rows, CV_8U);
  bytes.clear();
  EncodeSession session{&bytes, {}, {}};
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &session, on_encode_error, on_encode_warning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  struct Destroy {
    png_structp& png;
    png_infop& info;
    ~Destroy() { png_destroy_write_struct(&png, &info); }
  } destroy{png, info};
  if (png == nullptr || info == nullptr) {
    error = "libpng: out of memory";
    return false;
  }
  if (encode_rows(png, info, session, rows)) return true;
  error = std::string("libpng: ") + session.error;
  bytes.clear();
  return false;
}

}  // namespace vp::codecs
