#include "png_decode.hpp"

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <opencv2/imgcodecs.hpp>

#include <png.h>

#include "png_chunks.hpp"

namespace vp::codecs {

namespace {

constexpr png_alloc_size_t kMaxChunkBytes = 8'000'000;

// A chunk type as text: its four bytes, each shown as '?' unless printable.
std::string printable(std::string type) {
  for (char& c : type) c = c >= 0x20 && c < 0x7f ? c : '?';
  return type;
}

// What libpng's callbacks reach: the file's bytes, where to jump when libpng gives up, and what
// it said. The error is kept in a fixed buffer: nothing may throw inside libpng's frames.
struct Session {
  const std::vector<unsigned char>* bytes;
  std::size_t at;
  std::jmp_buf give_up;
  char error[256];
  DecodeWarnings* warnings;
};

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* session = static_cast<Session*>(png_get_error_ptr(png));
  std::snprintf(session->error, sizeof session->error, "%s", message);
  std::longjmp(session->give_up, 1);
}

void on_warning(png_structp png, png_const_charp message) {
  keep_warning(static_cast<Session*>(png_get_error_ptr(png))->warnings->notes, message);
}

void read_bytes(png_structp png, png_bytep out, std::size_t count) {
  auto* session = static_cast<Session*>(png_get_io_ptr(png));
  if (count > session->bytes->size() - session->at) png_error(png, "the file ends early");
  std::memcpy(out, session->bytes->data() + session->at, count);
  session->at += count;
}

// The matrix type cv::imread makes of this PNG under `flags`: OpenCV's PngDecoder::readHeader,
// then imread_'s rule (anything but IMREAD_UNCHANGED is 8-bit, with 3 channels or 1).
int imread_type(png_structp png, png_infop info, int flags) {
  if (flags == cv::IMREAD_COLOR) return CV_8UC3;
  if (flags == cv::IMREAD_GRAYSCALE) return CV_8UC1;
  const int color_type = png_get_color_type(png, info);
  int channels = 1;
  if (color_type == PNG_COLOR_TYPE_RGB || color_type == PNG_COLOR_TYPE_PALETTE) {
    png_bytep trans = nullptr;
    int num_trans = 0;
    png_color_16p trans_values = nullptr;
    png_get_tRNS(png, info, &trans, &num_trans, &trans_values);
    channels = num_trans > 0 ? 4 : 3;
  } else if (color_type == PNG_COLOR_TYPE_GRAY_ALPHA || color_type == PNG_COLOR_TYPE_RGB_ALPHA) {
    channels = 4;
  }
  return CV_MAKETYPE(png_get_bit_depth(png, info) == 16 ? CV_16U : CV_8U, channels);
}

// The transformations OpenCV's PngDecoder::readData asks libpng for, in its order. Returns the
// number of interlace passes.
int ask_for_imread_pixels(png_structp png, png_infop info, int type) {
  const int color_type = png_get_color_type(png, info);
  const int bit_depth = png_get_bit_depth(png, info);
  if (CV_MAT_DEPTH(type) == CV_8U && bit_depth == 16) {
    png_set_strip_16(png);
  } else if (__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__) {
    png_set_swap(png);
  }
  const bool color = CV_MAT_CN(type) > 1;
  if (CV_MAT_CN(type) < 4) {
    png_set_strip_alpha(png);
  } else {
    png_set_tRNS_to_alpha(png);
  }
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if ((color_type & PNG_COLOR_MASK_COLOR) == 0 && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if ((color_type & PNG_COLOR_MASK_COLOR) != 0 && color) {
    png_set_bgr(png);
  } else if (color) {
    png_set_gray_to_rgb(png);
  } else {
    png_set_rgb_to_gray(png, 1, 0.299, 0.587);
  }
  return png_set_interlace_handling(png);
}

// The EXIF orientation of an eXIf chunk before or after the image data, or 1.
int orientation_of(png_structp png, png_infop info, png_infop end) {
#ifdef PNG_eXIf_SUPPORTED
  png_uint_32 size = 0;
  png_bytep exif = nullptr;
  if (png_get_valid(png, info, PNG_INFO_eXIf) != 0) {
    png_get_eXIf_1(png, info, &size, &exif);
  } else if (png_get_valid(png, end, PNG_INFO_eXIf) != 0) {
    png_get_eXIf_1(png, end, &size, &exif);
  }
  return exif_orientation(exif, size);
#else
  return 1;
#endif
}

// The libpng part, between setjmp and longjmp: no object with a destructor lives across a libpng
// call in here (a longjmp would skip it); `pixels`, `orientation` and `error` belong to the caller.
bool run_libpng(png_structp png, png_infop info, png_infop end, Session& session, int flags, cv::Mat& pixels,
                int& orientation, std::string& error) {
  if (setjmp(session.give_up) != 0) {
    error = std::string("libpng: ") + session.error;
    for (const std::string& said : session.warnings->notes) error += "; " + said;
    return false;
  }
  png_read_info(png, info);
  error = over_opencv_limits(png_get_image_width(png, info), png_get_image_height(png, info));
  if (!error.empty()) return false;
  const int type = imread_type(png, info, flags);
  const int passes = ask_for_imread_pixels(png, info, type);
  png_read_update_info(png, info);
  pixels.create(static_cast<int>(png_get_image_height(png, info)), static_cast<int>(png_get_image_width(png, info)),
                type);
  if (png_get_rowbytes(png, info) != pixels.cols * pixels.elemSize()) {
    error = "libpng would give rows of " + std::to_string(png_get_rowbytes(png, info)) + " bytes, not " +
            std::to_string(pixels.cols * pixels.elemSize());
    return false;
  }
  for (int pass = 0; pass < passes; ++pass) {
    for (int y = 0; y < pixels.rows; ++y) png_read_row(png, pixels.ptr<png_byte>(y), nullptr);
  }
  png_read_end(png, end);
  orientation = orientation_of(png, info, end);
  return true;
}

}  // namespace

bool is_png(const std::vector<unsigned char>& bytes) {
  return bytes.size() >= 8 && png_sig_cmp(bytes.data(), 0, 8) == 0;
}

cv::Mat decode_png(const std::vector<unsigned char>& bytes, int flags, std::string& error, DecodeWarnings& warnings) {
  const PngChunkWalk chunks = walk_png_chunks(bytes);
  if (!chunks.cut_type.empty()) {
    error = "PNG: the file ends inside its '" + printable(chunks.cut_type) + "' chunk, which claims " +
            std::to_string(chunks.cut_length) + " bytes of the " + std::to_string(chunks.bytes_left) + " left";
    return {};
  }
  Session session{&bytes, 0, {}, {}, &warnings};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &session, on_error, on_warning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  png_infop end = png != nullptr ? png_create_info_struct(png) : nullptr;
  struct Destroy {
    png_structp& png;
    png_infop& info;
    png_infop& end;
    ~Destroy() { png_destroy_read_struct(&png, &info, &end); }  // also when pixels.create() throws
  } destroy{png, info, end};
  if (png == nullptr || info == nullptr || end == nullptr) {
    error = "libpng: out of memory";
    return {};
  }
  png_set_read_fn(png, &session, read_bytes);
  // What a compressed chunk (zTXt, iCCP) may inflate to: libpng's documented default, far above
  // any profile, text or EXIF block (a chunk's own length is bounded by the file, checked above).
  png_set_chunk_malloc_max(png, kMaxChunkBytes);
  cv::Mat pixels;
  int orientation = 1;
  if (!run_libpng(png, info, end, session, flags, pixels, orientation, error)) return {};
  if (flags != cv::IMREAD_UNCHANGED) apply_orientation(pixels, orientation);
  return pixels;
}

}  // namespace vp::codecs
