#pragma once
// What the image decode tests check of vpipe's decoders against OpenCV's: the same pixels, and
// nothing printed.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <utility>
#include <vp/image_files.hpp>

namespace vp::test {

// Whether two images are the same: size, type and every value.
inline bool same_pixels(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && (a.empty() || cv::norm(a, b, cv::NORM_INF) == 0);
}

// decode_image_file(file) in every mode gives cv::imread's pixels, with no warning and nothing on
// stderr; `name` labels the failures.
inline void expect_imreads_pixels_in_every_mode(const std::filesystem::path& file, const std::string& name) {
  for (const auto& [mode, flags] : {std::pair{ReadMode::color, cv::IMREAD_COLOR},
                                    {ReadMode::grayscale, cv::IMREAD_GRAYSCALE},
                                    {ReadMode::unchanged, cv::IMREAD_UNCHANGED}}) {
    DecoderWarnings warnings;
    ::testing::internal::CaptureStderr();
    const cv::Mat ours = decode_image_file(file.string(), mode, warnings);
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << name;
    const cv::Mat theirs = cv::imread(file.string(), flags);
    ASSERT_FALSE(theirs.empty()) << name;
    EXPECT_TRUE(same_pixels(ours, theirs)) << name << " flags " << flags << ": " << ours.size << " type " << ours.type()
                                           << " against " << theirs.size << " type " << theirs.type();
    EXPECT_TRUE(warnings.damage.empty() && warnings.notes.empty()) << name;
  }
}

}  // namespace vp::test
