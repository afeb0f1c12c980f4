// Viewpoint pose on a real assembly manual (paper 000, Table III): each labelled single part of
// the STEFAN chair's manual (../shared/data/ikea/Chair/stefan) is cut out of its page by its mask,
// and estimate_pose.yaml finds the viewpoint from which the part's mesh looks like the drawing.
// Prints per part θ, φ, ψ, the IoU of the best view's silhouette with the drawing's region and the
// chamfer cost, as Table III reports them; asserts the mean IoU measured when this was written.
// Then the relative pose of the two aprons drawn on one page, through pose.Relative. Runs under
// xvfb-run (ctest wraps it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "support/cli.hpp"
#include "support/real_data.hpp"
#include "support/stefan.hpp"

namespace vp::test {
namespace {

const std::string kSource = VP_SOURCE_DIR;
// Under the sanitizers the rendering runs check no leaks: Mesa's GL driver leaves allocations at exit.
const std::string kNoLeakCheck = "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\"";

struct Estimate {
  std::string name, part;
  fs::path drawing;
  nlohmann::json pose;
};

TEST(StefanPose, EachPartsViewpointMatchesItsDrawing) {
  REQUIRE_STEFAN_AND_DISPLAY();
  const fs::path stefan = stefan_dir();
  const nlohmann::json labels = nlohmann::json::parse(slurp(stefan / "labels.json"));
  Scratch dir;
  std::vector<Estimate> estimates;
  int n = 0;
  for (const nlohmann::json& label : labels) {
    if (label["group"].get<bool>()) continue;  // several parts drawn together: no one mesh's view
    Estimate e{std::to_string(label["step"].get<int>()) + "_" + label["hex"].get<std::string>(),
               label["parts"][0].get<std::string>(),
               {},
               {}};
    const fs::path drawing = dir / ("drawing" + std::to_string(n++));
    fs::create_directories(drawing);
    cut_out(stefan, label, dir / ("cut" + std::to_string(n)), drawing, e.name);
    e.drawing = drawing / (e.name + ".png");
    const Result r =
        vpipe({"run", kSource + "/pipelines/estimate_pose.yaml", "-i", drawing.string(), "-o",
               (dir / ("pose_" + e.name)).string(), "--set", "mesh=" + (stefan / "parts" / (e.part + ".obj")).string(),
               "--set", "up=y", "--set", "box=contour", "-q"},
              kNoLeakCheck + " XDG_CACHE_HOME=" + quote((dir / "cache").string()));
    ASSERT_EQ(r.exit_code, 0) << e.name << ": " << r.err;
    const std::vector<nlohmann::json> records = read_jsonl(dir / ("pose_" + e.name) / "results.jsonl");
    ASSERT_EQ(records.size(), 1u) << e.name;
    e.pose = records[0]["outputs"]["pose"];
    estimates.push_back(e);
  }
  ASSERT_EQ(estimates.size(), 6u);
  std::printf("STEFAN (Table III): %-10s %-4s %7s %7s %7s %6s %6s\n", "drawing", "part", "theta", "phi", "psi", "IoU",
              "cost");
  double iou_sum = 0;
  for (const Estimate& e : estimates) {
    const double iou = e.pose.value("iou", 0.0);
    iou_sum += iou;
    std::printf("                    %-10s %-4s %7.1f %7.1f %7.1f %6.2f %6.3f\n", e.name.c_str(), e.part.c_str(),
                e.pose["theta"].get<double>(), e.pose["phi"].get<double>(), e.pose["psi"].get<double>(), iou,
                e.pose["cost"].get<double>());
  }
  const double mean_iou = iou_sum / static_cast<double>(estimates.size());
  std::printf("mean IoU %.2f\n", mean_iou);
  EXPECT_GE(mean_iou, VP_STEFAN_POSE_IOU) << "under the mean IoU measured when this was written";

  // The two aprons drawn on step 0's page, through pose.Relative, in one run: its R must be
  // R1ᵀ·R2 of the two poses the run found.
  const Estimate* first = nullptr;
  const Estimate* second = nullptr;
  for (const Estimate& e : estimates) {
    if (e.part == "02") first = &e;
    if (e.part == "03") second = &e;
  }
  ASSERT_TRUE(first != nullptr && second != nullptr);
  const fs::path work = dir / "relative";
  fs::create_directories(work / "in");
  cv::imwrite((work / "in/page.png").string(), cv::Mat(4, 4, CV_8UC1, cv::Scalar(0)));  // one item
  std::ofstream yaml(work / "relative.yaml");
  yaml << "vpipe: 1\nname: relative\nsource: {type: io.ImageFolder, params: {dir: \"${input}\"}}\nstages:\n";
  for (const auto& [id, e] : {std::pair{"a", first}, std::pair{"b", second}}) {
    const std::string i = id;
    yaml << "  - {id: " << i << "_image, type: io.ImageFile, params: {path: \"" << e->drawing.string() << "\"}}\n"
         << "  - {id: " << i << "_sphere, type: render.ViewSphere, params: {mesh: \""
         << (stefan / "parts" / (e->part + ".obj")).string() << "\", up: y}}\n"
         << "  - {id: " << i << "_scaled, type: image.Resize, in: {image: " << i
         << "_image.image}, params: {longest_side: 200, interpolation: linear}}\n"
         << "  - {id: " << i << "_edges, type: edges.Canny, in: {image: " << i
         << "_scaled.image}, params: {sigma: 1.0, low: 20, high: 60, colour: true}}\n"
         << "  - {id: " << i << "_contour, type: contour.RayCast, in: {edges: " << i << "_edges.edges}}\n"
         << "  - {id: " << i << "_pose, type: pose.Search, in: {edges: " << i << "_edges.edges, contour: " << i
         << "_contour.contour, image: " << i << "_scaled.image, templates: " << i
         << "_sphere.templates}, params: {box: contour}}\n";
  }
  yaml << "  - {id: relative, type: pose.Relative, in: {first: a_pose.pose, second: b_pose.pose}}\n"
       << "sinks:\n  - {type: io.JsonLines, in: {relative: relative.relative, first: a_pose.pose, second: "
          "b_pose.pose}, params: {path: \"${output}/relative.jsonl\"}}\n";
  yaml.close();
  const Result r = vpipe(
      {"run", (work / "relative.yaml").string(), "-i", (work / "in").string(), "-o", (work / "out").string(), "-q"},
      kNoLeakCheck + " XDG_CACHE_HOME=" + quote((dir / "cache").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<nlohmann::json> records = read_jsonl(work / "out/relative.jsonl");
  ASSERT_EQ(records.size(), 1u);
  const nlohmann::json& out = records[0]["outputs"];
  const nlohmann::json& rel = out["relative"];
  double largest_difference = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double expected = 0;  // (R1ᵀ R2)_ij = Σ_k R1_ki R2_kj
      for (int k = 0; k < 3; ++k) {
        expected += out["first"]["R"][3 * k + i].get<double>() * out["second"]["R"][3 * k + j].get<double>();
      }
      largest_difference = std::max(largest_difference, std::abs(rel["R"][3 * i + j].get<double>() - expected));
    }
  }
  EXPECT_LT(largest_difference, 1e-9);
  std::printf(
      "relative pose of the aprons (02 -> 03): %.1f° about (%.2f, %.2f, %.2f); angle differences (%.1f, "
      "%.1f, %.1f)%s\n",
      rel["angle"].get<double>(), rel["axis"][0].get<double>(), rel["axis"][1].get<double>(),
      rel["axis"][2].get<double>(), rel["differences"][0].get<double>(), rel["differences"][1].get<double>(),
      rel["differences"][2].get<double>(),
      rel["differences_exact"].get<bool>() ? " (exact)" : " (not a rotation: use R)");
}

}  // namespace
}  // namespace vp::test
