// `vpipe new-plugin NAME`: a plugin project that builds out of tree against the installed SDK
// (find_package(vpipe) + vpipe_add_plugin), with one working stage, a pipeline and a README.
#include <cstdio>
#include <filesystem>
#include <regex>
#include <vp/error.hpp>
#include <vp/files.hpp>

#include "commands.hpp"
#include "run/log.hpp"

namespace vp::cli {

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
  static void declare(vp::Contract& c) {
    c.doc("Inverts an 8-bit image: every value v becomes max_value - v.");
    c.input<vp::Image>("image", "The image to invert (8-bit, any channel count)");
    c.output<vp::Image>("image", "The inverted image");
    c.param("max_value", 255, "The value black maps to").range(0, 255);
  }

  void open(const vp::Params& params) override { max_value_ = params.get<int>("max_value"); }

  void process(vp::Context& ctx) override {
    const vp::Image& in = ctx.in<vp::Image>("image");
    if (in.pixels.depth() != CV_8U) throw vp::Error("@NAME@.Invert needs an 8-bit image");
    // Inputs are shared with other stages and read-only: write into new pixels, never into
    // in.pixels (a cv::Mat copy shares its buffer).
    vp::Image out{cv::Mat(), in.path, in.view};
    cv::subtract(cv::Scalar::all(max_value_), in.pixels, out.pixels);
    ctx.out("image", std::move(out));
  }

 private:
  int max_value_ = 255;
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

    cmake -S . -B build -DCMAKE_PREFIX_PATH=<vpipe install prefix>
    cmake --build build
    export VP_PLUGIN_PATH=$PWD/build
    vpipe describe @NAME@.Invert
    vpipe run pipeline.yaml --input <folder of images> --output out

Edit `src/@NAME@.cpp`: each stage declares its ports, parameters and docs in `declare()`, reads its
parameters in `open()` and handles one item in `process()`. See the vpipe plugin guide
(`docs/plugins.md` in the vpipe sources).
)tpl";

std::string fill(std::string text, const std::string& name) {
  for (std::size_t at; (at = text.find("@NAME@")) != std::string::npos;) text.replace(at, 6, name);
  return text;
}

}  // namespace

int new_plugin_command(const std::string& name, const std::string& parent_dir) {
  if (!std::regex_match(name, std::regex("[a-z][a-z0-9_]*"))) {
    engine::log_error("plugin name '" + name + "' must be lower case letters, digits and '_', starting with a letter");
    return kInvalid;
  }
  std::filesystem::path root = std::filesystem::path(parent_dir) / name;
  if (std::filesystem::exists(root)) {
    engine::log_error("'" + root.string() + "' already exists; nothing was written");
    return kInvalid;
  }
  write_file_atomically(root / "CMakeLists.txt", fill(kCMakeLists, name));
  write_file_atomically(root / "src" / (name + ".cpp"), fill(kSource, name));
  write_file_atomically(root / "pipeline.yaml", fill(kPipeline, name));
  write_file_atomically(root / "README.md", fill(kReadme, name));
  std::printf("created %s: build it with\n  cmake -S %s -B %s/build && cmake --build %s/build\n", root.c_str(),
              root.c_str(), root.c_str(), root.c_str());
  return kOk;
}

}  // namespace vp::cli
