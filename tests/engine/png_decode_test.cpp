// decode_image_file on PNGs: they go through vpipe's own libpng handlers. Their pixels must be
// cv::imread's for every colour type, bit depth, transparency, interlacing and EXIF orientation in
// every mode, and libpng's errors and warnings must come back to the caller instead of reaching
// stderr (under OpenCV's decoder libpng prints "libpng error: Read Error" and returns nothing).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <vp/error.hpp>
#include <vp/image_files.hpp>

#include "support/imread_checks.hpp"
#include "support/scratch_files.hpp"

namespace vp {
namespace {

namespace fs = std::filesystem;
using test::same_pixels;
using ::testing::HasSubstr;

fs::path png_scratch(const std::string& name) { return test::scratch_file("png_decode_test", name); }

// What libpng is told to write: the rows are in the file's own layout (samples big-endian).
struct PngSpec {
  int width = 24, height = 16;
  int color_type = PNG_COLOR_TYPE_RGB;
  int bit_depth = 8;
  bool interlaced = false;
  bool palette_transparency = false;  // a tRNS of 3 entries (palette images)
  bool colour_key = false;            // a tRNS colour (grey and RGB images)
  std::vector<uchar> exif;            // an eXIf chunk, before the image data
};

PngSpec spec_of(int width, int height, int color_type, int bit_depth) {
  PngSpec spec;
  spec.width = width, spec.height = height, spec.color_type = color_type, spec.bit_depth = bit_depth;
  return spec;
}

int channels_of(int color_type) {
  switch (color_type) {
    case PNG_COLOR_TYPE_GRAY:
    case PNG_COLOR_TYPE_PALETTE: return 1;
    case PNG_COLOR_TYPE_GRAY_ALPHA: return 2;
    case PNG_COLOR_TYPE_RGB: return 3;
    default: return 4;
  }
}

void append_bytes(png_structp png, png_bytep data, size_t size) {
  auto* out = static_cast<std::vector<uchar>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + size);
}

// A PNG of `spec` whose samples vary over the picture (each a different mix of x and y).
std::vector<uchar> png_of(const PngSpec& spec) {
  std::vector<uchar> bytes;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png)) != 0) {
    png_destroy_write_struct(&png, &info);
    ADD_FAILURE() << "libpng could not write the test image";
    return {};
  }
  png_set_write_fn(png, &bytes, append_bytes, nullptr);
  png_set_IHDR(png, info, png_uint_32(spec.width), png_uint_32(spec.height), spec.bit_depth, spec.color_type,
               spec.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  const int levels = 1 << spec.bit_depth;
  std::vector<png_color> palette;
  if (spec.color_type == PNG_COLOR_TYPE_PALETTE) {
    for (int i = 0; i < std::min(levels, 256); ++i)
      palette.push_back({png_byte(i * 37), png_byte(255 - i * 11), png_byte(i * i)});
    png_set_PLTE(png, info, palette.data(), int(palette.size()));
  }
  png_byte alphas[] = {0, 90, 180};
  png_color_16 key{0, 5, 5, 5, 5};  // the colour (5, 5, 5), or grey 5
  if (spec.palette_transparency) png_set_tRNS(png, info, alphas, 3, nullptr);
  if (spec.colour_key) png_set_tRNS(png, info, nullptr, 0, &key);
  if (!spec.exif.empty())
    png_set_eXIf_1(png, info, png_uint_32(spec.exif.size()), const_cast<uchar*>(spec.exif.data()));
  png_write_info(png, info);
  const int samples = channels_of(spec.color_type);
  const size_t row_bytes = (size_t(spec.width) * samples * spec.bit_depth + 7) / 8;
  std::vector<uchar> image(row_bytes * size_t(spec.height));
  for (int y = 0; y < spec.height; ++y) {
    for (int x = 0; x < spec.width; ++x) {
      for (int s = 0; s < samples; ++s) {
        const unsigned value = unsigned(x * 7 + y * 13 + s * 101 + x * y * (s + 1)) % unsigned(levels);
        const size_t bit = (size_t(x) * samples + s) * spec.bit_depth;
        uchar* row = &image[row_bytes * size_t(y)];
        if (spec.bit_depth == 16) {
          row[bit / 8] = uchar(value >> 8), row[bit / 8 + 1] = uchar(value);
        } else {
          row[bit / 8] = uchar(row[bit / 8] | value << (8 - spec.bit_depth - bit % 8));
        }
      }
    }
  }
  std::vector<png_bytep> rows;
  for (int y = 0; y < spec.height; ++y) rows.push_back(&image[row_bytes * size_t(y)]);
  png_write_image(png, rows.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return bytes;
}

// A TIFF block holding only an orientation, as an eXIf chunk holds it.
std::vector<uchar> exif_saying(int orientation) {
  return {'M', 'M', 0, 0x2a, 0, 0, 0, 8, 0, 1, 0x01, 0x12, 0, 3, 0, 0, 0, 1, 0, uchar(orientation), 0, 0, 0, 0, 0, 0};
}

// `png` with a chunk of `type` and `data` inserted after its IHDR, its checksum right or wrong.
std::vector<uchar> with_chunk(std::vector<uchar> png, const std::string& type, const std::string& data,
                              bool right_crc = true) {
  std::vector<uchar> chunk = {0, 0, 0, uchar(data.size())};
  chunk.insert(chunk.end(), type.begin(), type.end());
  chunk.insert(chunk.end(), data.begin(), data.end());
  uLong crc = crc32(0, chunk.data() + 4, uInt(chunk.size() - 4)) ^ (right_crc ? 0 : 1);
  for (int shift : {24, 16, 8, 0}) chunk.push_back(uchar(crc >> shift));
  png.insert(png.begin() + 33, chunk.begin(), chunk.end());  // 8 of signature, 25 of IHDR
  return png;
}

TEST(DecodePng, PixelsAreImreadsForEveryKindOfPngInEveryMode) {
  std::vector<std::pair<std::string, PngSpec>> kinds;
  for (int depth : {1, 2, 4, 8, 16})
    kinds.push_back({"grey" + std::to_string(depth), spec_of(24, 16, PNG_COLOR_TYPE_GRAY, depth)});
  for (int depth : {1, 4, 8})
    kinds.push_back({"palette" + std::to_string(depth), spec_of(24, 16, PNG_COLOR_TYPE_PALETTE, depth)});
  for (int depth : {8, 16}) {
    const std::string d = std::to_string(depth);
    kinds.push_back({"rgb" + d, spec_of(24, 16, PNG_COLOR_TYPE_RGB, depth)});
    kinds.push_back({"rgba" + d, spec_of(24, 16, PNG_COLOR_TYPE_RGB_ALPHA, depth)});
    kinds.push_back({"grey_alpha" + d, spec_of(24, 16, PNG_COLOR_TYPE_GRAY_ALPHA, depth)});
  }
  auto add = [&kinds](const std::string& name, PngSpec spec, auto&& change) {
    change(spec);
    kinds.push_back({name, spec});
  };
  add("palette_trns", spec_of(24, 16, PNG_COLOR_TYPE_PALETTE, 8), [](PngSpec& s) { s.palette_transparency = true; });
  add("rgb_key", spec_of(24, 16, PNG_COLOR_TYPE_RGB, 8), [](PngSpec& s) { s.colour_key = true; });
  add("grey_key", spec_of(24, 16, PNG_COLOR_TYPE_GRAY, 8), [](PngSpec& s) { s.colour_key = true; });
  add("interlaced", spec_of(37, 23, PNG_COLOR_TYPE_RGB_ALPHA, 8), [](PngSpec& s) { s.interlaced = true; });
  add("exif6", spec_of(24, 16, PNG_COLOR_TYPE_RGB, 8), [](PngSpec& s) { s.exif = exif_saying(6); });
  for (const auto& [name, kind] : kinds) {
    const fs::path file = png_scratch(name + ".png");
    test::write_file(file, png_of(kind));
    test::expect_imreads_pixels_in_every_mode(file, name);
  }
  // The orientation turned the colour image upright, as imread does; unchanged leaves it as stored.
  DecoderWarnings warnings;
  EXPECT_EQ(decode_image_file(png_scratch("exif6.png").string(), ReadMode::color, warnings).size(), cv::Size(16, 24));
  EXPECT_EQ(decode_image_file(png_scratch("exif6.png").string(), ReadMode::unchanged, warnings).size(),
            cv::Size(24, 16));
}

// What libpng would print under cv::imread comes back: an error when it gives up, a note when it
// only warns. Nothing reaches stderr.
TEST(DecodePng, LibpngsErrorsAndWarningsComeBackAndNothingIsPrinted) {
  const std::vector<uchar> good = png_of(spec_of(64, 48, PNG_COLOR_TYPE_RGB, 8));
  auto refused = [](const fs::path& file) {
    DecoderWarnings warnings;
    ::testing::internal::CaptureStderr();
    std::string what;
    try {
      decode_image_file(file.string(), ReadMode::color, warnings);
      what = "(decoded)";
    } catch (const Error& e) {
      what = e.what();
    }
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << file;
    return what;
  };

  const fs::path cut = png_scratch("cut.png");
  test::write_file(cut, std::vector<uchar>(good.begin(), good.begin() + long(good.size() / 2)));
  EXPECT_THAT(refused(cut), ::testing::StartsWith("cannot decode image '" + cut.string() +
                                                  "': PNG: the file ends inside its 'IDAT' chunk, which claims "));
  // Found by the image fuzzer: a 64-byte PNG whose tEXt chunk claims 1.7 GB, which libpng allocated
  // before reading. Refused from the chunk's length, before libpng sees it.
  std::vector<uchar> claims(good.begin(), good.begin() + 33);  // the signature and IHDR
  const std::string text_chunk("\x66\0\0\0tEXtabc", 11);       // length 0x66000000, type, 3 bytes of it
  claims.insert(claims.end(), text_chunk.begin(), text_chunk.end());
  const fs::path claimed = png_scratch("claims.png");
  test::write_file(claimed, claims);
  EXPECT_EQ(refused(claimed),
            "cannot decode image '" + claimed.string() +
                "': PNG: the file ends inside its 'tEXt' chunk, which claims 1711276032 bytes of the 3 "
                "left");

  std::vector<uchar> flipped = good;
  const auto idat = std::search(flipped.begin(), flipped.end(), std::begin("IDAT"), std::end("IDAT") - 1);
  ASSERT_NE(idat, flipped.end());
  const size_t length = size_t(idat[-4]) << 24 | size_t(idat[-3]) << 16 | size_t(idat[-2]) << 8 | idat[-1];
  idat[4 + long(length)] ^= 0x55;  // the image data's checksum
  const fs::path crc = png_scratch("crc.png");
  test::write_file(crc, flipped);
  EXPECT_THAT(refused(crc), HasSubstr("crc.png': libpng: IDAT: CRC error"));

  // 65000 x 65000 (16 GB decoded) claimed by a file of a few hundred bytes: refused from the header.
  std::vector<uchar> bomb = good;
  for (int at : {16, 20}) bomb[at] = 0, bomb[at + 1] = 0, bomb[at + 2] = 0xfd, bomb[at + 3] = 0xe8;
  const uLong ihdr_crc = crc32(0, bomb.data() + 12, 17);
  for (int k = 0; k < 4; ++k) bomb[29 + k] = uchar(ihdr_crc >> (24 - 8 * k));
  const fs::path huge = png_scratch("bomb.png");
  test::write_file(huge, bomb);
  EXPECT_THAT(refused(huge), HasSubstr("bomb.png': its header says 65000x65000 pixels, over the decoder's limit"));

  // A damaged text chunk: libpng drops it and warns; the pixels are whole.
  const fs::path text = png_scratch("bad_text.png");
  test::write_file(text, with_chunk(good, "tEXt", std::string("Comment\0hello", 13), false));
  DecoderWarnings warnings;
  ::testing::internal::CaptureStderr();
  const cv::Mat pixels = decode_image_file(text.string(), ReadMode::color, warnings);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_TRUE(same_pixels(pixels, cv::imdecode(good, cv::IMREAD_COLOR)));
  EXPECT_TRUE(warnings.damage.empty());
  EXPECT_THAT(warnings.notes, ::testing::ElementsAre("image '" + text.string() + "': tEXt: CRC error"));
}

}  // namespace
}  // namespace vp
