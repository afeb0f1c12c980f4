// `vpipe new-plugin NAME`: a plugin project that builds out of tree against the installed SDK
// (find_package(vpipe) + vpipe_add_plugin), with one working stage, a pipeline and a README.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vp/error.hpp>
#include <vp/files.hpp>

#include <vp/log.hpp>

#include "commands.hpp"
#include "util/names.hpp"

namespace vp::cli {

namespace fs = std::filesystem;

namespace {

constexpr const char* kCMakeLists = R"tpl(cmake_minimum_required(VERSION 3.25)
project(@NAME@ LANGUAGES CXX)

# Configure with -DCMAKE_PREFIX_PATH=<vpipe install prefix> if vpipe is not installed system-wide.
find_package(vpipe REQUIRED)

vpipe_add_plugin(@NAME@ SOURCES src/@NAME@.cpp)
)tpl";

constexpr const char* kSource = R"tpl(// Example config:
//   - id: invert
//     type: @NAME@.Invert
//     in: {image: source.image}
//     params: {max_value: 255}
#include <opencv2/core.hpp>
#include <vp/vp.hpp>

namespace {

class Invert final : public vp::Stage {
 public:
  struct Settings {
    int max_value = 255;
  };

  static void declare(vp::Contract& c) {
    c.doc("Inverts an 8-bit image: every value v becomes max_value - v.");
    c.input<vp::Image>("image", "The image to invert (8-bit, any channel count)");
    c.output<vp::Image>("image", "The inverted image");
    c.param("max_value", &Settings::max_value, 255, "The value black maps to").range(0, 255);
  }

  // The parameters, checked against their declarations, in their members.
  void open(const vp::Params& params) override { settings_ = params.settings<Settings>(); }

  void process(vp::Context& ctx) override {
    const vp::Image& in = ctx.in<vp::Image>("image");
    if (in.pixels.depth() != CV_8U) throw vp::Error("@NAME@.Invert needs an 8-bit image");
    // Inputs are shared with other stages and read-only: write into new pixels, never into
    // in.pixels (a cv::Mat copy shares its buffer).
    vp::Image out;
    cv::subtract(cv::Scalar::all(settings_.max_value), in.pixels, out.pixels);
    ctx.out("image", std::move(out));
  }

 private:
  Settings settings_;
};

}  // namespace

VP_PLUGIN("@NAME@", "0.1.0", "Stages of the @NAME@ plugin", registrar) {
  registrar.stage<Invert>("@NAME@.Invert");
}
)tpl";

constexpr const char* kPipeline = R"tpl(vpipe: 1
name: @NAME@_example
source: {type: io.ImageFolder, params: {dir: "${input}"}}
stages:
  - id: invert
    type: @NAME@.Invert
    in: {image: source.image}
sinks:
  - {type: io.JsonLines, in: {image: invert.image}, params: {path: "${output}/results.jsonl"}}
  - {type: io.ImageWriter, in: {image: invert.image}, params: {dir: "${output}/inverted"}}
)tpl";

constexpr const char* kReadme = R"tpl(# @NAME@ — a vpipe plugin

    cmake -S . -B build -DCMAKE_PREFIX_PATH=@PREFIX@
    cmake --build build
    export VP_PLUGIN_PATH=$PWD/build
    vpipe describe @NAME@.Invert
    vpipe run pipeline.yaml --input <folder of images> --output out

Edit `src/@NAME@.cpp`: each stage declares its ports, parameters (bound to the members of its
settings struct) and docs in `declare()`, takes its settings in `open()` and handles one item in
`process()`. See the vpipe plugin guide
(`docs/plugins.md` in the vpipe sources).
)tpl";

std::string fill(std::string text, const std::string& name, const std::string& prefix) {
  for (std::size_t at; (at = text.find("@NAME@")) != std::string::npos;) text.replace(at, 6, name);
  for (std::size_t at; (at = text.find("@PREFIX@")) != std::string::npos;) text.replace(at, 8, prefix);
  return text;
}

// The prefix that find_package(vpipe) finds this vpipe under: its installation, or its build
// tree (which carries a package configuration of its own); empty if neither is found.
std::string own_prefix() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  fs::path prefix = (exe.parent_path() / VP_BINDIR_TO_PREFIX).lexically_normal();
  if (!prefix.has_filename()) prefix = prefix.parent_path();  // "/opt/vpipe/" -> "/opt/vpipe"
  return fs::exists(prefix / VP_CMAKE_CONFIG_DIR / "vpipeConfig.cmake", ec) ? prefix.string() : std::string();
}

}  // namespace

int new_plugin_command(const std::string& name, const std::string& parent_dir) {
  if (name.size() > engine::kMaxNameLength) {
    host_log::error("plugin name '" + engine::shown_name(name) + "' is too long: at most " +
                    std::to_string(engine::kMaxNameLength) + " characters");
    return kInvalid;
  }
  if (!engine::is_plugin_name(name)) {
    host_log::error("plugin name '" + name + "' must be lower case letters, digits and '_', starting with a letter");
    return kInvalid;
  }
  std::filesystem::path root = std::filesystem::path(parent_dir) / name;
  if (std::filesystem::exists(root)) {
    host_log::error("'" + root.string() + "' already exists; nothing was written");
    return kInvalid;
  }
  const std::string prefix = own_prefix();
  const std::string shown_prefix = prefix.empty() ? "<vpipe install prefix>" : prefix;
  for (const auto& [file, text] :
       {std::pair{fs::path("CMakeLists.txt"), kCMakeLists}, std::pair{fs::path("src") / (name + ".cpp"), kSource},
        std::pair{fs::path("pipeline.yaml"), kPipeline}, std::pair{fs::path("README.md"), kReadme}}) {
    write_file_atomically(root / file, fill(text, name, shown_prefix));
  }
  std::printf("created %s: build it with\n  cmake -S %s -B %s/build -DCMAKE_PREFIX_PATH=%s && cmake --build %s/build\n",
              root.c_str(), root.c_str(), root.c_str(), shown_prefix.c_str(), root.c_str());
  return kOk;
}

}  // namespace vp::cli
