#pragma once
// The STEFAN chair's manual drawings (../shared/data/ikea/Chair/stefan): a labelled region cut out
// of its page by its mask, through the CLI (image.CutOut), for the tests that match parts to them.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "support/cli.hpp"
#include "support/real_data.hpp"

namespace vp::test {

inline fs::path stefan_dir() { return data_dir() / "ikea/Chair/stefan"; }

}  // namespace vp::test

// Skips without the STEFAN data (fails under CI, as REQUIRE_DATA does) or without an X server to
// render its parts with (ctest runs these tests under xvfb-run).
#define REQUIRE_STEFAN_AND_DISPLAY()                                                                            \
  do {                                                                                                          \
    REQUIRE_DATA("ikea/Chair/stefan/labels.json");                                                              \
    if (std::getenv("DISPLAY") == nullptr) {                                                                    \
      if (std::getenv("CI") != nullptr) FAIL() << "CI needs an X server (xvfb-run) to render the STEFAN parts"; \
      GTEST_SKIP() << "no X display to render the STEFAN parts with (ctest runs this under xvfb-run)";          \
    }                                                                                                           \
  } while (0)

namespace vp::test {

// Cuts one label's region out of its page into `templates`/<name>.png.
inline void cut_out(const fs::path& stefan, const nlohmann::json& label, const fs::path& work,
                    const fs::path& templates, const std::string& name) {
  fs::create_directories(work / "in");
  cv::imwrite((work / "in/item.png").string(), cv::Mat(4, 4, CV_8UC1, cv::Scalar(0)));  // one item
  std::ofstream(work / "cut.yaml") << R"(vpipe: 1
name: cut
source: {type: io.ImageFolder, params: {dir: "${input}"}}
stages:
  - {id: page, type: io.ImageFile, params: {path: ")"
                                   << (stefan / label["page"].get<std::string>()).string() << R"(", mode: grayscale}}
  - {id: regions, type: io.ImageFile, params: {path: ")"
                                   << (stefan / label["mask"].get<std::string>()).string() << R"(", mode: color}}
  - {id: drawing, type: image.CutOut, in: {image: page.image, mask: regions.image}, params: {colour: ")"
                                   << label["hex"].get<std::string>() << R"(", margin: 8}}
sinks:
  - {type: io.ImageWriter, in: {image: drawing.image}, params: {dir: "${output}"}}
)";
  const Result r =
      vpipe({"run", (work / "cut.yaml").string(), "-i", (work / "in").string(), "-o", (work / "out").string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
  fs::copy_file(work / "out/item.png", templates / (name + ".png"), fs::copy_options::overwrite_existing);
}

}  // namespace vp::test
