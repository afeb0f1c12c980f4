#include "pnm_decode.hpp"

#include <cstdint>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace vp::codecs {

namespace {

// The fewest bytes the samples take: a header claiming more than the file holds is refused before
// anything is allocated (an ASCII sample is a digit and the byte after it, a P1 pixel a digit).
std::size_t least_sample_bytes(const PnmHeader& h) {
  const std::size_t values =
      static_cast<std::size_t>(h.width) * static_cast<std::size_t>(h.channels()) * static_cast<std::size_t>(h.height);
  if (h.kind == 4) return (static_cast<std::size_t>(h.width) + 7) / 8 * static_cast<std::size_t>(h.height);
  if (h.binary()) return values * (h.wide() ? 2 : 1);
  return h.kind == 1 ? values : 2 * values;
}

// The samples as stored, in the file's channel order (RGB), one matrix element per sample:
// bitmaps as 255 (0 bits) and 0 (1 bits), ASCII samples scaled to 255 when 8-bit, clamped to the
// maximum; binary ones copied (and byte-swapped when 16-bit).
cv::Mat read_samples(PnmReader& in, const PnmHeader& h) {
  if (in.bytes.size() - in.at < least_sample_bytes(h)) throw std::runtime_error("PNM: the file ends early");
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
    for (int y = 0; y < h.height; ++y, in.at += pitch) {
      unsigned char* out = samples.ptr<unsigned char>(y);
      for (int x = 0; x < h.width; ++x) out[x] = scale[(in.bytes[in.at + x / 8] >> (7 - x % 8)) & 1];
    }
    return samples;
  }
  if (h.binary()) {
    const std::size_t pitch = static_cast<std::size_t>(row_values) * samples.elemSize1();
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
        samples.ptr<unsigned char>(y)[i] = scale[read_pnm_number(in, 1) != 0 ? 1 : 0];
        continue;
      }
      const int v = std::min(read_pnm_number(in), h.maxval);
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

cv::Mat decode_pnm(const std::vector<unsigned char>& bytes, int flags, std::string& error) {
  try {
    PnmReader in{bytes};
    const PnmHeader h = read_pnm_header(in);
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
