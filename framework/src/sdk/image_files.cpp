#include <dlfcn.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>  // the IMREAD_* values only; nothing of imgcodecs is linked
#include <vp/error.hpp>
#include <vp/image_files.hpp>
#include <vp/log.hpp>

#include "../codecs/codec_module.hpp"

namespace vp {

namespace {

using codecs::DecodeFn;
using codecs::EncodeFn;

struct CodecModule {
  DecodeFn decode = nullptr;
  EncodeFn encode = nullptr;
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
  module.decode = reinterpret_cast<DecodeFn>(::dlsym(handle, "vp_codecs_decode"));
  module.encode = reinterpret_cast<EncodeFn>(::dlsym(handle, "vp_codecs_encode"));
  if (module.decode == nullptr || module.encode == nullptr) {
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

}  // namespace

cv::Mat decode_image_file(const std::string& path, ReadMode mode, DecoderWarnings& warnings) {
  cv::Mat pixels;
  std::string error;
  std::vector<std::string> damage, notes;
  int status = own_codecs().decode(path.c_str(), imread_flags(mode), &pixels, &error, &damage, &notes);
  if (status == codecs::kNotMine) {
    status = opencv_codecs().decode(path.c_str(), imread_flags(mode), &pixels, &error, &damage, &notes);
  }
  if (status != codecs::kDone) throw Error("cannot decode image '" + path + "': " + error);
  for (const std::string& w : damage) warnings.damage.push_back("image '" + path + "': " + w);
  for (const std::string& w : notes) warnings.notes.push_back("image '" + path + "': " + w);
  return pixels;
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
