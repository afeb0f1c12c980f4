#pragma once
// The plugin entry point. A plugin is a shared library exporting exactly one C function, made by
// VP_PLUGIN, that returns a plain descriptor. The host checks the descriptor's ABI version and
// build tag before it calls anything else in the library.
//
//   #include <vp/plugin.hpp>
//   VP_PLUGIN("myplugin", "1.0.0", "What my stages do", registrar) {
//     registrar.stage<MyStage>("my.Stage");
//   }
#include <cstdint>
#include <memory>
#include <opencv2/core/version.hpp>
#include <string>
#include <type_traits>
#include <vp/contract.hpp>
#include <vp/export.hpp>
#include <vp/payload.hpp>
#include <vp/stage.hpp>

namespace vp {

// Major: incompatible changes to the SDK's classes. Minor: additions a newer host can still load.
// 2.0: payloads carry their type's description; parameters are bound to settings structs.
// 2.1: RunOptions carries the run's identity (vp/run_record.hpp).
// 2.2: Context::deadline(), the item's time limit (vp/deadline.hpp).
// 2.3: decode_image_file() returns the decoder's warnings (vp/image_files.hpp).
// 2.4: decode_image_bytes(), an image file's bytes in memory (vp/image_files.hpp).
inline constexpr std::uint32_t kAbiMajor = 2;
inline constexpr std::uint32_t kAbiMinor = 4;

using StageFactory = std::unique_ptr<Stage> (*)();
using SourceFactory = std::unique_ptr<Source> (*)();
using SinkFactory = std::unique_ptr<Sink> (*)();
using DeclareFn = void (*)(Contract&);

// Handed to a plugin's registration function.
class VP_API Registrar {
 public:
  virtual ~Registrar();

  template <class S>
  void stage(std::string type) {
    static_assert(std::is_base_of_v<Stage, S> && !std::is_base_of_v<Source, S>,
                  "registrar.stage<S>: S must derive from vp::Stage (register sources with registrar.source<S>)");
    add_stage(
        std::move(type), &S::declare, +[]() -> std::unique_ptr<Stage> { return std::make_unique<S>(); });
  }
  template <class S>
  void source(std::string type) {
    static_assert(std::is_base_of_v<Source, S>, "registrar.source<S>: S must derive from vp::Source");
    add_source(
        std::move(type), &S::declare, +[]() -> std::unique_ptr<Source> { return std::make_unique<S>(); });
  }
  template <class S>
  void sink(std::string type) {
    static_assert(std::is_base_of_v<Sink, S>, "registrar.sink<S>: S must derive from vp::Sink");
    add_sink(
        std::move(type), &S::declare, +[]() -> std::unique_ptr<Sink> { return std::make_unique<S>(); });
  }
  // Registers payload type T (and with it vp.Views<T>).
  template <PayloadType T>
  void type() {
    add_type(type_info_of<T>());
  }

 protected:
  virtual void add_stage(std::string type, DeclareFn declare, StageFactory make) = 0;
  virtual void add_source(std::string type, DeclareFn declare, SourceFactory make) = 0;
  virtual void add_sink(std::string type, DeclareFn declare, SinkFactory make) = 0;
  virtual void add_type(const TypeInfo& info) = 0;
  // New virtuals go last, so that the vtable of plugins built against an older minor is a prefix.
};

}  // namespace vp

#define VP_STRINGIFY_(x) #x
#define VP_STRINGIFY(x) VP_STRINGIFY_(x)
#if defined(_LIBCPP_VERSION)
#define VP_STDLIB_TAG "libc++"
#else
#define VP_STDLIB_TAG "libstdc++-cxx11abi" VP_STRINGIFY(_GLIBCXX_USE_CXX11_ABI)
#endif
// What must match between host and plugin besides the ABI version: the C++ standard library and
// its ABI (std::string and std::shared_ptr cross the boundary) and OpenCV's major version (cv::Mat
// does).
#define VP_BUILD_TAG VP_STDLIB_TAG "/opencv" VP_STRINGIFY(CV_VERSION_MAJOR)

extern "C" {
struct VpPluginDescriptor {
  std::uint32_t abi_major;
  std::uint32_t abi_minor;
  const char* build_tag;
  const char* name;
  const char* version;
  const char* description;
  void (*register_plugin)(vp::Registrar&);
  void* reserved[8];  // room for additions without an ABI break
};
}

// The one symbol the loader looks up.
#define VP_PLUGIN_ENTRY "vp_plugin"

#define VP_PLUGIN(NAME, VERSION, DESCRIPTION, REGISTRAR)                                                     \
  static void vp_register_plugin_(::vp::Registrar&);                                                         \
  extern "C" __attribute__((visibility("default"))) const VpPluginDescriptor* vp_plugin() {                  \
    static const VpPluginDescriptor descriptor{::vp::kAbiMajor, ::vp::kAbiMinor, VP_BUILD_TAG,         NAME, \
                                               VERSION,         DESCRIPTION,     &vp_register_plugin_, {}};  \
    return &descriptor;                                                                                      \
  }                                                                                                          \
  static void vp_register_plugin_(::vp::Registrar& REGISTRAR)
