// decode_image_file: JPEGs go through vpipe's own libjpeg error manager. Their pixels must be
// cv::imread's in every mode and EXIF orientation, and libjpeg's warnings must come back to the
// caller, naming the file, instead of reaching stderr.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vp/error.hpp>
#include <vp/image_files.hpp>

#include "support/imread_checks.hpp"
#include "support/scratch_files.hpp"

namespace vp {
namespace {

namespace fs = std::filesystem;
using test::same_pixels;
using ::testing::HasSubstr;

fs::path scratch_file(const std::string& name) { return test::scratch_file("image_decode_test", name); }

// A photo-like picture: gradients and edges, not noise (which JPEG turns to mush).
cv::Mat picture(cv::Size size) {
  cv::Mat image(size, CV_8UC3);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x)
      image.at<cv::Vec3b>(y, x) = cv::Vec3b(uchar(2 * x), uchar(3 * y), uchar(x ^ y));
  cv::circle(image, {size.width / 3, size.height / 2}, size.height / 4, {20, 220, 90}, -1);
  return image;
}

std::vector<uchar> jpeg_of(const cv::Mat& image, std::vector<int> params = {}) {
  std::vector<uchar> bytes;
  cv::imencode(".jpg", image, bytes, params);
  return bytes;
}

// `jpeg` with an EXIF APP1 segment after its SOI holding `orientation`.
std::vector<uchar> with_orientation(std::vector<uchar> jpeg, int orientation) {
  const std::vector<uchar> exif = {'E', 'x', 'i',  'f',  0, 0, 'I', 'I', 0x2a, 0, 8,
                                   0,   0,   0,  // TIFF, IFD0 at 8
                                   1,   0,   0x12, 0x01, 3, 0, 1,   0,   0,    0, uchar(orientation),
                                   0,   0,   0,    0,    0, 0, 0};
  std::vector<uchar> segment = {0xff, 0xe1, 0, uchar(exif.size() + 2)};
  segment.insert(segment.end(), exif.begin(), exif.end());
  jpeg.insert(jpeg.begin() + 2, segment.begin(), segment.end());
  return jpeg;
}

TEST(DecodeImageFile, JpegsDecodeToImreadsPixelsInEveryModeAndOrientation) {
  const cv::Mat colour = picture({160, 96});
  cv::Mat grey;
  cv::cvtColor(colour, grey, cv::COLOR_BGR2GRAY);
  const std::vector<std::pair<std::string, std::vector<uchar>>> files = {
      {"baseline.jpg", jpeg_of(colour)},
      {"progressive.jpg", jpeg_of(colour, {cv::IMWRITE_JPEG_PROGRESSIVE, 1})},
      {"restarts.jpg", jpeg_of(colour, {cv::IMWRITE_JPEG_RST_INTERVAL, 2, cv::IMWRITE_JPEG_QUALITY, 100})},
      {"optimised.jpg", jpeg_of(colour, {cv::IMWRITE_JPEG_OPTIMIZE, 1, cv::IMWRITE_JPEG_QUALITY, 30})},
      {"grey.jpg", jpeg_of(grey)},
      {"rotated.jpg", with_orientation(jpeg_of(colour), 6)}};
  for (const auto& [name, bytes] : files) {
    const fs::path file = scratch_file(name);
    test::write_file(file, bytes);
    for (const auto& [mode, flags] : {std::pair{ReadMode::color, cv::IMREAD_COLOR},
                                      {ReadMode::grayscale, cv::IMREAD_GRAYSCALE},
                                      {ReadMode::unchanged, cv::IMREAD_UNCHANGED}}) {
      DecoderWarnings warnings;
      const cv::Mat ours = decode_image_file(file.string(), mode, warnings);
      EXPECT_TRUE(same_pixels(ours, cv::imread(file.string(), flags))) << name << " flags " << flags;
      EXPECT_TRUE(warnings.damage.empty() && warnings.notes.empty()) << name;
    }
  }
  for (int orientation = 1; orientation <= 8; ++orientation) {
    const fs::path file = scratch_file("orientation" + std::to_string(orientation) + ".jpg");
    test::write_file(file, with_orientation(jpeg_of(colour), orientation));
    DecoderWarnings warnings;
    const cv::Mat ours = decode_image_file(file.string(), ReadMode::color, warnings);
    EXPECT_TRUE(same_pixels(ours, cv::imread(file.string(), cv::IMREAD_COLOR))) << "orientation " << orientation;
    EXPECT_EQ(ours.rows, orientation >= 5 ? 160 : 96) << "orientation " << orientation;
  }
  // OpenCV reads the first APP1 only: an XMP one before the EXIF hides its orientation.
  std::vector<uchar> xmp_first = with_orientation(jpeg_of(colour), 6);
  const std::string xmp = "http://ns.adobe.com/xap/1.0/";
  const std::vector<uchar> segment = {0xff, 0xe1, 0, uchar(xmp.size() + 3)};
  xmp_first.insert(xmp_first.begin() + 2, xmp.begin(), xmp.end());
  xmp_first.insert(xmp_first.begin() + 2 + static_cast<long>(xmp.size()), 0);
  xmp_first.insert(xmp_first.begin() + 2, segment.begin(), segment.end());
  const fs::path file = scratch_file("xmp_first.jpg");
  test::write_file(file, xmp_first);
  DecoderWarnings warnings;
  EXPECT_TRUE(same_pixels(decode_image_file(file.string(), ReadMode::color, warnings), cv::imread(file.string())));
}

// Every format OpenCV itself encodes decodes as cv::imread decodes it; a file in none of OpenCV's
// formats is no image, never offered to GDAL (which cv::imread tries last: two hundred drivers,
// some reading other files or URLs a file names, all printing to stderr).
TEST(DecodeImageFile, OpenCVsOwnFormatsDecodeAndNoOtherIsTried) {
  const cv::Mat colour = picture({64, 48});
  for (const char* ext :
       {".png", ".bmp", ".tif", ".webp", ".ppm", ".pgm", ".pbm", ".pam", ".pfm", ".sr", ".hdr", ".exr", ".jp2"}) {
    std::vector<uchar> bytes;
    cv::Mat image = colour;
    if (std::string(ext) == ".pfm" || std::string(ext) == ".hdr" || std::string(ext) == ".exr") {
      colour.convertTo(image, CV_32F, 1 / 255.0);
    } else if (std::string(ext) == ".pgm" || std::string(ext) == ".pbm") {
      cv::cvtColor(colour, image, cv::COLOR_BGR2GRAY);
    }
    try {
      if (!cv::imencode(ext, image, bytes)) continue;
    } catch (const cv::Exception&) {
      continue;  // a codec this OpenCV was built without
    }
    const fs::path file = scratch_file(std::string("f") + ext);
    test::write_file(file, bytes);
    DecoderWarnings warnings;
    const cv::Mat ours = decode_image_file(file.string(), ReadMode::unchanged, warnings);
    EXPECT_FALSE(ours.empty()) << ext;
    EXPECT_TRUE(same_pixels(ours, cv::imread(file.string(), cv::IMREAD_UNCHANGED))) << ext;
  }
  // A header OpenCV's BMP decoder throws on: cv::imread printed "imread_(...): can't read header"
  // to stderr and returned nothing; the reason is now the error's.
  std::vector<uchar> bmp;
  cv::imencode(".bmp", colour, bmp);
  bmp.resize(30);
  const fs::path cut = scratch_file("cut.bmp");
  test::write_file(cut, bmp);
  DecoderWarnings none;
  ::testing::internal::CaptureStderr();
  try {
    decode_image_file(cut.string(), ReadMode::color, none);
    ADD_FAILURE() << "decoded a BMP cut in its header";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot decode image '" + cut.string() + "': OpenCV: can't read header"));
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");

  const fs::path vrt = scratch_file("vrt.png");
  std::ofstream(vrt) << "<VRTDataset rasterXSize=\"8\" rasterYSize=\"8\"><VRTRasterBand dataType=\"Byte\" band=\"1\">"
                        "<SimpleSource><SourceFilename>/etc/passwd</SourceFilename></SimpleSource>"
                        "</VRTRasterBand></VRTDataset>\n";
  DecoderWarnings warnings;
  ::testing::internal::CaptureStderr();
  EXPECT_TRUE(decode_image_file(vrt.string(), ReadMode::color, warnings).empty()) << "not an image";
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");

  // Found by the image fuzzer: a RIFF/WEBP start libwebp cannot read, with "DTED" at byte 140,
  // went past OpenCV's WebP decoder to GDAL's, which printed "ERROR 4: ... not recognized".
  std::vector<uchar> dted = {'R', 'I', 'F', 'F', 0x20, 0, 0, 0, 'W', 'E', 'B', 'P', 'x', 'x'};
  dted.resize(140);
  dted.insert(dted.end(), {'D', 'T', 'E', 'D'});
  dted.resize(200);
  const fs::path gdal_bait = scratch_file("dted.webp");
  test::write_file(gdal_bait, dted);
  ::testing::internal::CaptureStderr();
  EXPECT_TRUE(decode_image_file(gdal_bait.string(), ReadMode::color, warnings).empty()) << "not an image";
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(DecodeImageFile, LibjpegsWarningsComeBackNamingTheFileAndNothingIsPrinted) {
  std::vector<uchar> bytes = jpeg_of(picture({64, 48}));
  ASSERT_EQ(bytes[20], 0xff) << "an APP0 of 16 bytes, then the next marker";
  bytes.insert(bytes.begin() + 20, 40, 0);  // 40 bytes where a marker should be
  const fs::path file = scratch_file("extraneous.jpg");
  test::write_file(file, bytes);
  DecoderWarnings warnings;
  ::testing::internal::CaptureStderr();
  const cv::Mat pixels = decode_image_file(file.string(), ReadMode::color, warnings);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(pixels.size(), cv::Size(64, 48)) << "decoded all the same";
  ASSERT_EQ(warnings.damage.size(), 1u);
  EXPECT_EQ(warnings.damage.front(),
            "image '" + file.string() + "': Corrupt JPEG data: 40 extraneous bytes before marker 0xdb");
  EXPECT_TRUE(warnings.notes.empty());

  // A warning that is no damage: the pixels are as stored.
  std::vector<uchar> revision = jpeg_of(picture({64, 48}));
  ASSERT_EQ(std::string(revision.begin() + 6, revision.begin() + 10), "JFIF");
  revision[11] = 2;  // JFIF 2.01
  const fs::path future = scratch_file("jfif2.jpg");
  test::write_file(future, revision);
  DecoderWarnings notes;
  decode_image_file(future.string(), ReadMode::color, notes);
  EXPECT_TRUE(notes.damage.empty());
  ASSERT_EQ(notes.notes.size(), 1u);
  EXPECT_THAT(notes.notes.front(), HasSubstr("jfif2.jpg': Warning: unknown JFIF revision number 2.01"));

  // A few hundred bytes whose frame claims 65000 x 65000 (12.7 GB decoded): refused from the header.
  std::vector<uchar> bomb = jpeg_of(picture({64, 48}));
  const uchar sof0[] = {0xff, 0xc0};
  const auto sof = std::search(bomb.begin(), bomb.end(), std::begin(sof0), std::end(sof0));
  ASSERT_NE(sof, bomb.end());
  for (int k : {5, 7}) sof[k] = 0xfd, sof[k + 1] = 0xe8;  // height, width: 65000
  const fs::path huge = scratch_file("bomb.jpg");
  test::write_file(huge, bomb);
  try {
    decode_image_file(huge.string(), ReadMode::color, warnings);
    ADD_FAILURE() << "decoded a 65000x65000 JPEG";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("bomb.jpg': its header says 65000x65000 pixels, over the decoder's limit"))
        << e.what();
  }

  const fs::path broken = scratch_file("broken.jpg");
  test::write_file(broken, {0xff, 0xd8, 0xff, 0x01, 0x02, 0x03});
  try {
    decode_image_file(broken.string(), ReadMode::color, warnings);
    ADD_FAILURE() << "decoded a broken JPEG";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot decode image '" + broken.string() + "': libjpeg: "));
  }
}

}  // namespace
}  // namespace vp
