#include <dlfcn.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>  // the IMREAD_* values only; nothing of imgcodecs is linked
#include <vp/error.hpp>
#include <vp/image_files.hpp>
#include <vp/log.hpp>

#include "../codecs/codec_module.hpp"

namespace vp {

namespace {

struct CodecModule {
  codecs::DecodeFn decode = nullptr;
  codecs::DecodeBytesFn decode_bytes = nullptr;
  codecs::EncodeFn encode = nullptr;
  std::string problem;  // why it could not be loaded
};

// The modules sit in the vpipe folder beside libvpipe, in the build tree as when installed.
std::filesystem::path module_path(const char* file_name) {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&encode_image), &info) == 0 || info.dli_fname == nullptr) return {};
  return std::filesystem::path(info.dli_fname).parent_path() / "vpipe" / file_name;
}

CodecModule load_module(const char* file_name, const char* what) {
  CodecModule module;
  const std::filesystem::path file = module_path(file_name);
  host_log::debug(std::string("loading ") + what);
  void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);  // never closed: used until exit
  if (handle == nullptr) {
    const char* err = ::dlerror();
    module.problem = "cannot load the image codecs module '" + file.string() + "': " + (err ? err : "unknown error");
    return module;
  }
  module.decode = reinterpret_cast<codecs::DecodeFn>(::dlsym(handle, "vp_codecs_decode"));
  module.decode_bytes = reinterpret_cast<codecs::DecodeBytesFn>(::dlsym(handle, "vp_codecs_decode_bytes"));
  module.encode = reinterpret_cast<codecs::EncodeFn>(::dlsym(handle, "vp_codecs_encode"));
  if (module.decode == nullptr || module.decode_bytes == nullptr || module.encode == nullptr) {
    module.problem = "the image codecs module '" + file.string() + "' lacks its functions";
    return module;
  }
  host_log::debug(std::string(what) + " loaded");
  return module;
}

// Each loaded once, thread-safe, and only when first needed (codecs/codec_module.hpp).
const CodecModule& own_codecs() {
  static const CodecModule loaded = load_module("vp_codecs.so", "vpipe's image codecs (libjpeg, libpng, PNM)");
  if (!loaded.problem.empty()) throw Error(loaded.problem);
  return loaded;
}

const CodecModule& opencv_codecs() {
  static const CodecModule loaded = load_module("vp_imgcodecs.so", "OpenCV's imgcodecs, for a file in another format");
  if (!loaded.problem.empty()) throw Error(loaded.problem);
  return loaded;
}

int imread_flags(ReadMode mode) {
  switch (mode) {
    case ReadMode::grayscale: return cv::IMREAD_GRAYSCALE;
    case ReadMode::unchanged: return cv::IMREAD_UNCHANGED;
    case ReadMode::color: break;
  }
  return cv::IMREAD_COLOR;
}

// What `decode` (one module's decode or decode_bytes) made of an image, vpipe's module first:
// its pixels, or a vp::Error naming `what`; its warnings into `warnings`, naming `what`.
template <class Decode>
cv::Mat decoded(const std::string& what, DecoderWarnings& warnings, Decode&& decode) {
  cv::Mat pixels;
  std::string error;
  std::vector<std::string> damage, notes;
  int status = decode(own_codecs(), pixels, error, damage, notes);
  if (status == codecs::kNotMine) status = decode(opencv_codecs(), pixels, error, damage, notes);
  if (status != codecs::kDone) throw Error("cannot decode " + what + ": " + error);
  for (const std::string& w : damage) warnings.damage.push_back(what + ": " + w);
  for (const std::string& w : notes) warnings.notes.push_back(what + ": " + w);
  return pixels;
}

}  // namespace

cv::Mat decode_image_file(const std::string& path, ReadMode mode, DecoderWarnings& warnings) {
  return decoded("image '" + path + "'", warnings, [&](const CodecModule& m, auto&... out) {
    return m.decode(path.c_str(), imread_flags(mode), &out...);
  });
}

cv::Mat decode_image_bytes(const std::vector<unsigned char>& bytes, const std::string& what, ReadMode mode,
                           DecoderWarnings& warnings) {
  return decoded(what, warnings, [&](const CodecModule& m, auto&... out) {
    return m.decode_bytes(&bytes, imread_flags(mode), &out...);
  });
}

cv::Mat decode_image_file(const std::string& path, ReadMode mode) {
  DecoderWarnings warnings;
  cv::Mat pixels = decode_image_file(path, mode, warnings);
  for (const auto* list : {&warnings.damage, &warnings.notes}) {
    for (const std::string& w : *list) log_warning(w);
  }
  return pixels;
}

void encode_image(const cv::Mat& image, const std::string& extension, std::vector<unsigned char>& bytes) {
  std::string error;
  int status = own_codecs().encode(extension.c_str(), &image, &bytes, &error);
  if (status == codecs::kNotMine) status = opencv_codecs().encode(extension.c_str(), &image, &bytes, &error);
  if (status != codecs::kDone) throw Error(error);
}

}  // namespace vp
