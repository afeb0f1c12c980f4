// vp_imgcodecs.so, the image codecs module around OpenCV's imgcodecs (codec_module.hpp): libvpipe
// loads it only for a file that vpipe's own module (own_codecs.cpp) does not take, so that only
// then is imgcodecs and all it links loaded.
#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <string_view>
#include <vector>

#include <webp/decode.h>

#include "cerr_capture.hpp"
#include "codec_module.hpp"

using vp::codecs::kDone;
using vp::codecs::kFailed;

namespace {

bool starts_with(const std::vector<unsigned char>& head, std::string_view magic, std::size_t at = 0) {
  return head.size() >= at + magic.size() &&
         std::equal(magic.begin(), magic.end(), head.begin() + long(at),
                    [](char m, unsigned char h) { return static_cast<unsigned char>(m) == h; });
}

// Whether `head` (a file's first 32 bytes) starts like a format one of OpenCV's own decoders reads,
// by their signatures, leaving out JPEG, PNG and PBM/PGM/PPM, which vp_codecs.so decodes before
// this module is asked. Anything else is no image: cv::imread would offer it to GDAL last, whose
// two hundred drivers then parse whatever it is (a VRT naming other files, a WMS description
// naming URLs) and print their complaints to stderr. OpenCV's WebP decoder claims a file only if
// libwebp reads its first 32 bytes, so a RIFF/WEBP start is not enough: a file that fails that and
// has "DTED" at byte 140 went on to GDAL's decoder, which claims those.
bool is_opencv_format(const std::vector<unsigned char>& head) {
  using namespace std::string_view_literals;
  for (std::string_view magic :
       {"BM"sv, "\x59\xa6\x6a\x95"sv, "II\x2a\x00"sv, "MM\x00\x2a"sv, "II\x2b\x00"sv, "MM\x00\x2b"sv,
        "\x00\x00\x00\x0cjP  \r\n\x87\n"sv, "\xff\x4f\xff\x51"sv, "\x76\x2f\x31\x01"sv, "#?RADIANCE"sv, "#?RGBE"sv}) {
    if (starts_with(head, magic)) return true;
  }
  if (starts_with(head, "RIFF") && starts_with(head, "WEBP", 8)) {
    WebPBitstreamFeatures features;
    return head.size() >= 32 && WebPGetFeatures(head.data(), 32, &features) == VP8_STATUS_OK;
  }
  // PAM (P7), PFM (PF, Pf), each followed by a blank.
  return head.size() >= 3 && head[0] == 'P' && std::strchr("7Ff", head[1]) != nullptr && head[1] != '\0' &&
         std::isspace(head[2]);
}

// Runs `decode` (cv::imread or cv::imdecode) on a file whose first bytes are `head`, if they are
// those of one of OpenCV's own formats, with what OpenCV writes to std::cerr captured
// (cerr_capture.hpp). kFailed with the reason in `error` when OpenCV throws or said why it decoded
// nothing; any other undecodable file is an empty `out`.
template <class Decode>
int decode_captured(const std::vector<unsigned char>& head, Decode&& decode, cv::Mat& out, std::string& error,
                    std::vector<std::string>& notes) {
  try {
    if (!is_opencv_format(head)) {
      out.release();
      return kDone;
    }
    std::string said;
    {
      vp::codecs::CerrCapture capture;
      out = decode();
      said = capture.text();
    }
    if (said.empty()) return kDone;
    // "imread_('<path>'): can't read header: <why>": the file is named by the caller.
    for (const char* prefix : {"imread_('", "imdecode_('"}) {
      const std::size_t end = said.find("'): ");
      if (said.rfind(prefix, 0) == 0 && end != std::string::npos) said.erase(0, end + 4);
    }
    while (!said.empty() && std::isspace(static_cast<unsigned char>(said.back()))) said.pop_back();
    if (out.empty()) {
      error = "OpenCV: " + said;
      return kFailed;
    }
    notes.push_back("OpenCV: " + said);
    return kDone;
  } catch (const cv::Exception& e) {
    error = e.err;
    return kFailed;
  } catch (const std::exception& e) {
    error = e.what();
    return kFailed;
  }
}

}  // namespace

VP_CODECS_EXPORT int vp_codecs_decode(const char* path, int flags, cv::Mat* out, std::string* error,
                                      std::vector<std::string>*, std::vector<std::string>* notes) {
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> head(32);
  in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return decode_captured(
      head, [&] { return cv::imread(path, flags); }, *out, *error, *notes);
}

VP_CODECS_EXPORT int vp_codecs_decode_bytes(const std::vector<unsigned char>* bytes, int flags, cv::Mat* out,
                                            std::string* error, std::vector<std::string>*,
                                            std::vector<std::string>* notes) {
  const std::vector<unsigned char> head(bytes->begin(),
                                        bytes->begin() + long(std::min<std::size_t>(bytes->size(), 32)));
  return decode_captured(
      head, [&] { return cv::imdecode(*bytes, flags); }, *out, *error, *notes);
}

VP_CODECS_EXPORT int vp_codecs_encode(const char* extension, const cv::Mat* image, std::vector<unsigned char>* bytes,
                                      std::string* error) {
  try {
    if (cv::imencode(extension, *image, *bytes)) return kDone;
    *error = "OpenCV cannot encode it";
  } catch (const cv::Exception& e) {
    *error = e.err;
  }
  return kFailed;
}
