#include "pnm_decode.hpp"

#include <climits>
#include <cstdint>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace vp::codecs {

namespace {

bool is_blank(int c) { return c == ' ' || (c >= '\t' && c <= '\r'); }  // isspace in the C locale
bool is_digit(int c) { return c >= '0' && c <= '9'; }

// The file's bytes, read as OpenCV's RLByteStream reads them: reading past the end is an error.
struct Reader {
  const std::vector<unsigned char>& bytes;
  std::size_t at = 0;

  int next() {
    if (at >= bytes.size()) throw std::runtime_error("PNM: the file ends early");
    return bytes[at++];
  }
};

// OpenCV's ReadNumber: skips blanks and '#' comments, reads up to `max_digits` digits (0: all)
// and, unless it stopped there, swallows the one byte after them, whatever it is.
int read_number(Reader& in, int max_digits = 0) {
  int code = in.next();
  while (!is_digit(code)) {
    if (code == '#') {
      do code = in.next();
      while (code != '\n' && code != '\r');
      code = in.next();
    } else if (is_blank(code)) {
      while (is_blank(code)) code = in.next();
    } else {
      const std::string shown =
          code >= 0x20 && code < 0x7f ? std::string("'") + char(code) + "'" : "byte value " + std::to_string(code);
      throw std::runtime_error("PNM: byte " + std::to_string(in.at - 1) + " is " + shown + ", not a number");
    }
  }
  std::int64_t value = 0;
  int digits = 0;
  do {
    value = value * 10 + (code - '0');
    if (value > INT_MAX)
      throw std::runtime_error("PNM: a number at byte " + std::to_string(in.at - 1) + " is too large");
    if (max_digits != 0 && ++digits >= max_digits) break;
    code = in.next();
  } while (is_digit(code));
  return static_cast<int>(value);
}

struct Header {
  int kind = 0;  // the digit after 'P'
  int width = 0, height = 0, maxval = 0;
  [[nodiscard]] bool bitmap() const { return kind == 1 || kind == 4; }
  [[nodiscard]] bool binary() const { return kind >= 4; }
  [[nodiscard]] int channels() const { return kind == 3 || kind == 6 ? 3 : 1; }
  [[nodiscard]] bool wide() const { return maxval > 255; }  // 16-bit samples
};

Header read_header(Reader& in) {
  Header h;
  in.next();  // 'P', as is_pnm checked
  h.kind = in.next() - '0';
  h.width = read_number(in);
  h.height = read_number(in);
  h.maxval = h.bitmap() ? 1 : read_number(in);
  if (h.maxval > 65535)
    throw std::runtime_error("PNM: the maximum value " + std::to_string(h.maxval) + " is over 65535");
  return h;
}

// The samples as stored, in the file's channel order (RGB), one matrix element per sample:
// bitmaps as 255 (0 bits) and 0 (1 bits), ASCII samples scaled to 255 when 8-bit, clamped to the
// maximum; binary ones copied (and byte-swapped when 16-bit).
cv::Mat read_samples(Reader& in, const Header& h) {
  const int depth = h.wide() ? CV_16U : CV_8U;
  cv::Mat samples(h.height, h.width, CV_MAKETYPE(depth, h.channels()));
  const int row_values = h.width * h.channels();
  unsigned char scale[256] = {};  // OpenCV's gray_palette: what an 8-bit ASCII sample becomes
  if (!h.wide()) {
    for (int v = 0; v <= h.maxval; ++v)
      scale[v] = static_cast<unsigned char>((v * 255 / h.maxval) ^ (h.bitmap() ? 255 : 0));
  }
  if (h.kind == 4) {
    const std::size_t pitch = (static_cast<std::size_t>(h.width) + 7) / 8;
    if (in.bytes.size() - in.at < pitch * static_cast<std::size_t>(h.height))
      throw std::runtime_error("PNM: the file ends early");
    for (int y = 0; y < h.height; ++y, in.at += pitch) {
      unsigned char* out = samples.ptr<unsigned char>(y);
      for (int x = 0; x < h.width; ++x) out[x] = scale[(in.bytes[in.at + x / 8] >> (7 - x % 8)) & 1];
    }
    return samples;
  }
  if (h.binary()) {
    const std::size_t pitch = static_cast<std::size_t>(row_values) * samples.elemSize1();
    if (in.bytes.size() - in.at < pitch * static_cast<std::size_t>(h.height))
      throw std::runtime_error("PNM: the file ends early");
    for (int y = 0; y < h.height; ++y, in.at += pitch) {
      const unsigned char* row = in.bytes.data() + in.at;
      if (!h.wide()) {
        std::copy(row, row + pitch, samples.ptr<unsigned char>(y));
        continue;
      }
      auto* out = samples.ptr<std::uint16_t>(y);
      for (int i = 0; i < row_values; ++i) out[i] = static_cast<std::uint16_t>(row[2 * i] << 8 | row[2 * i + 1]);
    }
    return samples;
  }
  for (int y = 0; y < h.height; ++y) {
    for (int i = 0; i < row_values; ++i) {
      if (h.bitmap()) {
        samples.ptr<unsigned char>(y)[i] = scale[read_number(in, 1) != 0 ? 1 : 0];
        continue;
      }
      const int v = std::min(read_number(in), h.maxval);
      if (h.wide()) {
        samples.ptr<std::uint16_t>(y)[i] = static_cast<std::uint16_t>(v);
      } else {
        samples.ptr<unsigned char>(y)[i] = scale[v];
      }
    }
  }
  return samples;
}

// OpenCV's icvCvt_BGR2Gray_8u_C3C1R on RGB samples: 0.299 R + 0.587 G + 0.114 B in 14-bit fixed point.
cv::Mat gray_of_rgb(const cv::Mat& rgb) {
  constexpr int kShift = 14, kR = 4899, kG = 9617, kB = (1 << kShift) - kR - kG;
  cv::Mat gray(rgb.size(), CV_8UC1);
  for (int y = 0; y < rgb.rows; ++y) {
    const unsigned char* in = rgb.ptr<unsigned char>(y);
    unsigned char* out = gray.ptr<unsigned char>(y);
    for (int x = 0; x < rgb.cols; ++x, in += 3) {
      out[x] = static_cast<unsigned char>((in[0] * kR + in[1] * kG + in[2] * kB + (1 << (kShift - 1))) >> kShift);
    }
  }
  return gray;
}

// What imread_ makes of the samples under `flags`: 8-bit unless IMREAD_UNCHANGED (16-bit samples
// shifted right by 8), then BGR for IMREAD_COLOR and IMREAD_UNCHANGED, one channel for IMREAD_GRAYSCALE.
cv::Mat imread_pixels(cv::Mat samples, int flags) {
  if (flags != cv::IMREAD_UNCHANGED && samples.depth() == CV_16U) {
    cv::Mat narrow(samples.size(), CV_MAKETYPE(CV_8U, samples.channels()));
    for (int y = 0; y < samples.rows; ++y) {
      const auto* in = samples.ptr<std::uint16_t>(y);
      unsigned char* out = narrow.ptr<unsigned char>(y);
      for (int i = 0; i < samples.cols * samples.channels(); ++i) out[i] = static_cast<unsigned char>(in[i] >> 8);
    }
    samples = narrow;
  }
  const bool color = flags != cv::IMREAD_GRAYSCALE && (flags == cv::IMREAD_COLOR || samples.channels() == 3);
  cv::Mat pixels;
  if (samples.channels() == 1) {
    if (!color) return samples;
    cv::cvtColor(samples, pixels, cv::COLOR_GRAY2BGR);
  } else if (color) {
    cv::cvtColor(samples, pixels, cv::COLOR_RGB2BGR);
  } else {
    pixels = gray_of_rgb(samples);
  }
  return pixels;
}

}  // namespace

bool is_pnm(const std::vector<unsigned char>& bytes) {
  return bytes.size() >= 3 && bytes[0] == 'P' && bytes[1] >= '1' && bytes[1] <= '6' && is_blank(bytes[2]);
}

cv::Mat decode_pnm(const std::vector<unsigned char>& bytes, int flags, std::string& error) {
  try {
    Reader in{bytes};
    const Header h = read_header(in);
    if (h.width <= 0 || h.height <= 0 || h.maxval <= 0) return {};
    error = over_opencv_limits(static_cast<unsigned long>(h.width), static_cast<unsigned long>(h.height));
    if (!error.empty()) return {};
    return imread_pixels(read_samples(in, h), flags);
  } catch (const std::runtime_error& e) {
    error = e.what();
    return {};
  }
}

}  // namespace vp::codecs
