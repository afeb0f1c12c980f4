// dnn.Feature as the pluggable 2D feature of paper 001, from the command line: the test's network
// (tiny_network.hpp) on a synthetic rig's silhouettes of a sphere, its two channels pooled over a
// grid by voxel.BackProject and written as .vti. Inside the sphere every view's identity channel is
// 1, far outside it 0; the difference channel is 0.5 where the silhouettes are flat.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLImageDataReader.h>

#include <opencv2/imgcodecs.hpp>

#include "support/cli.hpp"
#include "tiny_network.hpp"
#include "voxel/synthetic_rig.hpp"

namespace vp::test {
namespace {

TEST(DnnFeatureCli, ANetworksChannelsArePooledOverTheGrid) {
  const std::string python = python_with_onnx();
  if (python.empty()) {
    if (std::getenv("CI") != nullptr) FAIL() << "CI needs python3-onnx to write the test's network";
    GTEST_SKIP() << "no python3 with onnx (apt-get install python3-onnx)";
  }
  Scratch dir;
  ASSERT_TRUE(write_tiny_network(python, dir / "tiny.onnx", 1, dir.path()));
  const cv::Size size(160, 120);
  fs::create_directories(dir / "views");
  std::vector<Camera> rig = ring(8, 3, 0.8, size, 150, 2);
  for (Camera& c : rig) {
    c.view = "ball_" + c.view;
    cv::imwrite((dir / "views" / (c.view + ".png")).string(), sphere_silhouette(c, size, {0, 0, 0}, 0.5));
  }
  std::ofstream cameras(dir / "cameras.yaml");
  write_cameras_yaml(cameras, rig);
  cameras.close();
  std::ofstream(dir / "pipeline.yaml") << R"(vpipe: 1
name: network_features
source: {type: io.ImageFolder, params: {dir: "${input}", group: "(ball)_.*", mode: grayscale}}
stages:
  - {id: cameras, type: io.Cameras, params: {file: ")" +
                                              (dir / "cameras.yaml").string() + R"("}}
  - id: each_view
    map: source.views
    stages:
      - {id: feature, type: dnn.Feature, in: {image: each_view.each}, params: {model: ")" +
                                              (dir / "tiny.onnx").string() + R"("}}
  - id: grid
    type: voxel.BackProject
    in: {features: feature.feature, cameras: cameras.cameras}
    params: {box: "-1 -1 -1 1 1 1", resolution: 20, pooling: min, sampling: nearest}
sinks:
  - {type: io.JsonLines, in: {grid: grid.grid}, params: {path: "${output}/results.jsonl"}}
  - {type: voxel.VtiWriter, in: {grid: grid.grid}, params: {dir: "${output}"}}
)";
  const Result r = vpipe({"run", (dir / "pipeline.yaml").string(), "-i", (dir / "views").string(), "-o",
                          (dir / "out").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto records = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(records.size(), 1U);
  EXPECT_EQ(records[0]["outputs"]["grid"]["channels"], 2);

  auto reader = vtkSmartPointer<vtkXMLImageDataReader>::New();
  reader->SetFileName((dir / "out/ball_grid.vti").c_str());
  reader->Update();
  vtkDataArray* feature = reader->GetOutput()->GetPointData()->GetArray("feature");
  ASSERT_NE(feature, nullptr);
  ASSERT_EQ(feature->GetNumberOfComponents(), 2);
  auto at = [&](int x, int y, int z, int channel) {
    return feature->GetComponent(static_cast<vtkIdType>((z * 20 + y) * 20 + x), channel);
  };
  EXPECT_NEAR(at(10, 10, 10, 0), 1.0, 1e-5);  // the centre: inside every silhouette
  EXPECT_NEAR(at(10, 10, 10, 1), 0.5, 1e-5);  // which is flat there
  EXPECT_NEAR(at(1, 1, 1, 0), 0.0, 1e-5);     // a corner: outside some
}

}  // namespace
}  // namespace vp::test
