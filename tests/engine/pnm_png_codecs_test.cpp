// vpipe's own image codecs module (vp_codecs.so) beyond JPEG and PNG decoding: PBM, PGM and PPM
// files decoded to cv::imread's pixels, PNGs encoded to cv::imencode's bytes, and OpenCV's
// imgcodecs (vp_imgcodecs.so, 0.1 s to load) loaded only for a file in another format.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <link.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vp/error.hpp>
#include <vp/image_files.hpp>

#include "support/imread_checks.hpp"
#include "support/scratch_files.hpp"

namespace vp {
namespace {

namespace fs = std::filesystem;
using test::same_pixels;

fs::path codecs_scratch(const std::string& name) { return test::scratch_file("pnm_png_codecs_test", name); }

std::vector<uchar> bytes_of(const std::string& text) { return {text.begin(), text.end()}; }

// A header followed by `count` samples of `bytes_each` bytes, each a different pattern.
std::vector<uchar> binary_pnm(const std::string& header, int count, int bytes_each) {
  std::vector<uchar> file = bytes_of(header);
  for (int i = 0; i < count * bytes_each; ++i) file.push_back(uchar(i * 37 + i / 7));
  return file;
}

// A header followed by `count` ASCII samples from 0 to `top`, separated by `gap`.
std::string ascii_pnm(const std::string& header, int count, int top, const std::string& gap = " ") {
  std::string file = header;
  for (int i = 0; i < count; ++i) file += std::to_string((i * 53 + i / 5) % (top + 1)) + gap;
  return file;
}

constexpr std::pair<ReadMode, int> kModes[] = {{ReadMode::color, cv::IMREAD_COLOR},
                                               {ReadMode::grayscale, cv::IMREAD_GRAYSCALE},
                                               {ReadMode::unchanged, cv::IMREAD_UNCHANGED}};

TEST(DecodePnm, PixelsAreImreadsForEveryKindInEveryMode) {
  const std::vector<std::pair<std::string, std::vector<uchar>>> kinds = {
      {"p1", bytes_of("P1\n# a bitmap\n5 3\n1 0 1 0 1\n0 1 0 1 0\n11 101\n")},
      {"p1_digits", bytes_of("P1 4 2 10520731\n")},  // one digit a pixel, any non-zero digit a 1
      {"p4", binary_pnm("P4\n13 4\n", 4, 2)},        // rows of 13 bits padded to 2 bytes
      {"p2", bytes_of(ascii_pnm("P2\n7 5\n255\n", 35, 255, "\n"))},
      {"p2_maxval_15", bytes_of(ascii_pnm("P2 7 5 15\n", 35, 15))},   // scaled to 255
      {"p2_over_maxval", bytes_of(ascii_pnm("P2 7 5 9\n", 35, 40))},  // clamped to the maximum
      {"p2_comments", bytes_of("P2\n# width\n3 # height next\n2\n255\n0 # mid-data\n128 255\n7 8 9\n")},
      {"p2_16bit", bytes_of(ascii_pnm("P2 7 5 1000\n", 35, 1000))},
      {"p3", bytes_of(ascii_pnm("P3\n6 4\n255\n", 72, 255))},
      {"p3_maxval_7", bytes_of(ascii_pnm("P3 6 4 7\n", 72, 7))},
      {"p5", binary_pnm("P5\n17 9\n255\n", 17 * 9, 1)},
      {"p5_maxval_100", binary_pnm("P5 17 9 100\n", 17 * 9, 1)},  // binary samples are copied as stored
      {"p5_16bit", binary_pnm("P5\n17 9\n65535\n", 17 * 9, 2)},
      {"p5_maxval_300", binary_pnm("P5 17 9 300\n", 17 * 9, 2)},
      {"p5_blanks", binary_pnm("P5\t17\r9\f255\n", 17 * 9, 1)},
      {"p5_trailing_bytes", binary_pnm("P5 4 4 255\n", 40, 1)},
      {"p6", binary_pnm("P6\n# colour\n11 7\n255\n", 11 * 7 * 3, 1)},
      {"p6_16bit", binary_pnm("P6 11 7 4095\n", 11 * 7 * 3, 2)},
  };
  for (const auto& [name, bytes] : kinds) {
    const fs::path file = codecs_scratch(name + ".pnm");
    test::write_file(file, bytes);
    test::expect_imreads_pixels_in_every_mode(file, name);
  }
}

// Where imread decodes nothing, ours decodes nothing either: an error naming the file and why,
// or (where imread says nothing) an empty matrix. Nothing is printed.
TEST(DecodePnm, WhatImreadRefusesIsAnErrorOrNoImage) {
  const std::vector<std::tuple<std::string, std::vector<uchar>, std::string>> refused = {
      {"cut_data", binary_pnm("P5 17 9 255\n", 17 * 8, 1), "PNM: the file ends early"},
      {"cut_16bit", binary_pnm("P6 4 4 65535\n", 4 * 4 * 3, 1), "PNM: the file ends early"},
      {"cut_ascii", bytes_of("P2 3 2 255\n1 2 3 4 5"), "PNM: the file ends early"},  // no blank after the last
      {"cut_header", bytes_of("P5 17"), "PNM: the file ends early"},
      {"letters", bytes_of("P5 17 nine 255\n"), "PNM: byte 6 is 'n', not a number"},
      {"too_large", bytes_of("P5 17 99999999999 255\n"), "too large"},
      {"maxval_over_16_bits", binary_pnm("P5 2 2 70000\n", 4, 2), "PNM: the maximum value 70000 is over 65535"},
      {"over_limits", bytes_of("P5 2000000 1 255\n"), "over the decoder's limit"},
      {"no_width", bytes_of("P5 0 4 255\n"), ""},
      {"no_maxval", bytes_of("P2 2 2 0\n0 0 0 0\n"), ""},
  };
  for (const auto& [name, bytes, why] : refused) {
    const fs::path file = codecs_scratch(name + ".pgm");
    test::write_file(file, bytes);
    ::testing::internal::CaptureStderr();  // what imread prints, then ours must not
    try {
      EXPECT_TRUE(cv::imread(file.string(), cv::IMREAD_UNCHANGED).empty()) << name << ": imread decodes it";
    } catch (const cv::Exception&) {  // its size limits throw
    }
    ::testing::internal::GetCapturedStderr();
    ::testing::internal::CaptureStderr();
    std::string said;
    try {
      DecoderWarnings warnings;
      EXPECT_TRUE(decode_image_file(file.string(), ReadMode::unchanged, warnings).empty()) << name;
    } catch (const Error& e) {
      said = e.what();
    }
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << name;
    if (why.empty()) {
      EXPECT_EQ(said, "") << name << ": no image, and imread says no more";
    } else {
      EXPECT_THAT(said, ::testing::HasSubstr("cannot decode image '" + file.string() + "': ")) << name;
      EXPECT_THAT(said, ::testing::HasSubstr(why)) << name;
    }
  }
}

TEST(EncodePng, BytesAreImencodesForEveryDepthAndChannelCount) {
  cv::Mat ramp(23, 37, CV_32FC4);
  for (int y = 0; y < ramp.rows; ++y)
    for (int x = 0; x < ramp.cols; ++x)
      ramp.at<cv::Vec4f>(y, x) = cv::Vec4f(float(x * 7), float(y * 11), float(x ^ y), 300.f);
  std::vector<std::pair<std::string, cv::Mat>> images;
  for (int channels : {1, 3, 4}) {
    cv::Mat with_channels;
    cv::extractChannel(ramp, with_channels, 0);
    if (channels > 1)
      cv::mixChannels(std::vector{ramp}, std::vector{with_channels = cv::Mat(ramp.size(), CV_32FC(channels))},
                      std::vector<int>{0, 0, 1, 1, 2, 2, 3, 3}.data(), std::size_t(channels));
    for (int depth : {CV_8U, CV_16U, CV_32F}) {
      cv::Mat image;
      with_channels.convertTo(image, depth, depth == CV_16U ? 150.0 : 1.0);
      images.push_back({std::to_string(channels) + " channels, depth " + std::to_string(depth), image});
    }
  }
  images.push_back({"a region of a larger image", images[4].second(cv::Rect(3, 2, 20, 15))});
  for (const auto& [name, image] : images) {
    std::vector<uchar> ours, theirs;
    encode_image(image, ".png", ours);
    ASSERT_TRUE(cv::imencode(".png", image, theirs)) << name;
    EXPECT_EQ(ours, theirs) << name << ": " << ours.size() << " bytes against " << theirs.size();
  }
  std::vector<uchar> bytes;
  EXPECT_THROW(encode_image(cv::Mat(4, 4, CV_8UC2, cv::Scalar::all(9)), ".png", bytes), Error)
      << "two channels are OpenCV's to refuse";
}

// Bytes in memory decode as the same file would, in every format; damage is an error naming what
// the caller called them, and nothing is printed.
TEST(DecodeImageBytes, DecodeAsTheirFileWouldAndNameTheCallersWordsInErrors) {
  cv::Mat image(12, 16, CV_8UC3);
  cv::randu(image, 0, 255);
  for (const char* format : {".png", ".jpg", ".ppm", ".bmp"}) {
    std::vector<uchar> bytes;
    ASSERT_TRUE(cv::imencode(format, image, bytes));
    for (const auto& [mode, flags] : kModes) {
      DecoderWarnings warnings;
      ::testing::internal::CaptureStderr();
      const cv::Mat ours = decode_image_bytes(bytes, "a test image", mode, warnings);
      EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << format;
      EXPECT_TRUE(same_pixels(ours, cv::imdecode(bytes, flags))) << format << " flags " << flags;
    }
  }
  std::vector<uchar> png;
  ASSERT_TRUE(cv::imencode(".png", image, png));
  for (std::size_t i = png.size() - 40; i < png.size(); ++i) png[i] ^= 0x5a;
  DecoderWarnings warnings;
  ::testing::internal::CaptureStderr();
  EXPECT_THAT([&] { decode_image_bytes(png, "look 2 of 'a.views'", ReadMode::unchanged, warnings); },
              ::testing::ThrowsMessage<Error>(::testing::StartsWith("cannot decode look 2 of 'a.views': ")));
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

bool loaded(const char* file_name) {
  struct Search {
    const char* name;
    bool found;
  } search{file_name, false};
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* data) {
        auto* s = static_cast<Search*>(data);
        if (info->dlpi_name != nullptr && fs::path(info->dlpi_name).filename() == s->name) s->found = true;
        return 0;
      },
      &search);
  return search.found;
}

TEST(ImageCodecs, OpencvsImgcodecsIsLoadedOnlyForAFileInAnotherFormat) {
  if (loaded("vp_codecs.so") || loaded("vp_imgcodecs.so")) {
    GTEST_SKIP() << "an earlier test in this process read or wrote an image; ctest runs each test alone";
  }
  const cv::Mat image(12, 16, CV_8UC3, cv::Scalar(10, 200, 30));
  std::vector<uchar> bytes;
  for (const char* format : {".jpg", ".png", ".ppm"}) {
    ASSERT_TRUE(cv::imencode(format, image, bytes));
    const fs::path file = codecs_scratch(std::string("ours") + format);
    test::write_file(file, bytes);
    EXPECT_EQ(decode_image_file(file.string(), ReadMode::color).size(), image.size()) << format;
  }
  encode_image(image, ".png", bytes);
  EXPECT_TRUE(loaded("vp_codecs.so"));
  EXPECT_FALSE(loaded("vp_imgcodecs.so")) << "loaded for a JPEG, a PNG, a PPM or writing a PNG";

  ASSERT_TRUE(cv::imencode(".bmp", image, bytes));
  const fs::path bmp = codecs_scratch("other.bmp");
  test::write_file(bmp, bytes);
  EXPECT_EQ(decode_image_file(bmp.string(), ReadMode::color).size(), image.size());
  EXPECT_TRUE(loaded("vp_imgcodecs.so")) << "the BMP went to OpenCV's imgcodecs";
}

}  // namespace
}  // namespace vp
