// The assembly file, the contacts found from the parts' surfaces, the parts' voxels, and the state
// chosen from voxel evidence, against boxes whose answers are known.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <vtkCubeSource.h>
#include <vtkNew.h>

#include <filesystem>
#include <fstream>

#include "assembly_model.hpp"
#include "part_voxels.hpp"
#include "state_estimate.hpp"

namespace vp::assembly {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class AssemblyFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vp_assembly_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    cube("unit.obj", 1, 1, 1);
    cube("slab.obj", 2, 1, 0.5);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void cube(const std::string& name, double x, double y, double z) {
    vtkNew<vtkCubeSource> c;
    c->SetXLength(x);
    c->SetYLength(y);
    c->SetZLength(z);
    c->Update();
    render::write_obj(render::prepare_mesh(c->GetOutput(), name), (dir_ / name).string());
  }
  fs::path write(const std::string& text) {
    std::ofstream(dir_ / "assembly.yaml") << text;
    return dir_ / "assembly.yaml";
  }
  std::string error_of(const std::string& text) {
    try {
      read_assembly(write(text));
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

// A slab with a cube on it, a cube beside the first (touching), and one a little apart.
constexpr const char* kStack = R"(contact_epsilon: 0.01
parts:
  - {name: slab, mesh: slab.obj}
  - {name: on_top, mesh: unit.obj, t: [0, 0, 0.75]}
  - {name: beside, mesh: unit.obj, t: [1, 0, 0.75]}
  - {name: apart, mesh: unit.obj, t: [2.05, 0, 0.75]}
)";

TEST_F(AssemblyFile, ContactsAreFoundWhereSurfacesTouch) {
  const AssemblyModel m = read_assembly(write(kStack));
  ASSERT_EQ(m.parts.size(), 4U);
  using Edge = std::pair<int, int>;
  EXPECT_THAT(m.graph.edges(), ::testing::ElementsAre(Edge{0, 1}, Edge{0, 2}, Edge{1, 2}));
  EXPECT_DOUBLE_EQ(m.contact_epsilon, 0.01);
  const voxel::Box box = m.box();
  EXPECT_NEAR(box.lo[0], -1, 1e-6);  // VTK keeps points as floats
  EXPECT_NEAR(box.hi[0], 2.55, 1e-6);
  EXPECT_NEAR(box.hi[2], 1.25, 1e-6);
  // A contact_epsilon wider than the gap joins the last cube.
  const AssemblyModel wide = read_assembly(write(std::string(kStack).replace(17, 4, "0.1")));
  EXPECT_EQ(wide.graph.edges().size(), 4U);
}

TEST_F(AssemblyFile, ContactsGivenAndAPoseApplied) {
  const AssemblyModel m = read_assembly(write(R"(parts:
  - {name: a, mesh: unit.obj}
  - {name: b, mesh: unit.obj, R: [0, -1, 0, 1, 0, 0, 0, 0, 1], t: [5, 0, 0]}
contacts: [[a, b]]
pose: {t: [0, 0, 10]}
)"));
  EXPECT_EQ(m.graph.edges().size(), 1U);
  EXPECT_EQ(m.contact_epsilon, 0);
  EXPECT_NEAR(m.box().lo[2], 9.5, 1e-6);
  EXPECT_NEAR(m.box().hi[0], 5.5, 1e-6);
}

TEST_F(AssemblyFile, BadFilesAreNamedWithTheirLine) {
  EXPECT_THAT(error_of("parts: []\n"), HasSubstr("must hold `parts:`"));
  EXPECT_THAT(error_of("parts:\n  - {name: a, mesh: nothere.obj}\ncontacts: []\n"),
              HasSubstr("assembly.yaml:2: part 'a':"));
  EXPECT_THAT(error_of("parts:\n  - {name: a, mesh: unit.obj}\n  - {name: a, mesh: unit.obj}\ncontacts: []\n"),
              HasSubstr("named twice"));
  EXPECT_THAT(error_of("parts:\n  - {name: a, mesh: unit.obj}\n"), HasSubstr("needs `contacts:`"));
  EXPECT_THAT(error_of("parts:\n  - {name: a, mesh: unit.obj}\ncontacts: [[a, z]]\n"),
              HasSubstr("assembly.yaml:3: a contact names part 'z'"));
  EXPECT_THAT(error_of("parts:\n  - {name: a, mesh: unit.obj, R: [1, 0, 0, 0, 1, 0, 0, 0, -1]}\ncontacts: []\n"),
              HasSubstr("assembly.yaml:2: part 'a': R is not a rotation"));
  EXPECT_THAT(error_of("parts:\n  - {mesh: unit.obj}\ncontacts: []\n"), HasSubstr("a part needs its `name`"));
  EXPECT_THAT(error_of("parts:\n  - {name: a, mesh: unit.obj}\ncontact_epsilon: -1\n"),
              HasSubstr("contact_epsilon must be a positive distance"));
  EXPECT_THAT(error_of("parts: [ {name: a\n"), HasSubstr("assembly.yaml:"));
  // Hostile shapes: every one a vp::Error naming the file, none a yaml-cpp exception.
  for (const char* text : {"pose: 5\nparts:\n  - {name: a, mesh: unit.obj}\ncontacts: []\n",
                           "parts: [5]\ncontacts: []\n", "parts:\n  - {name: a, mesh: unit.obj}\ncontacts: 5\n",
                           "parts:\n  - {name: a, mesh: unit.obj}\ncontact_epsilon: [1]\n",
                           "parts:\n  - {name: [a], mesh: unit.obj}\ncontacts: []\n",
                           "parts:\n  - {name: a, mesh: unit.obj, R: abc}\ncontacts: []\n",
                           "parts:\n  - {name: a, mesh: unit.obj, t: [1, x, 2]}\ncontacts: []\n",
                           "parts:\n  - {name: a, mesh: unit.obj}\ncontacts: [[a]]\n", "5\n", "", "[]\n"}) {
    EXPECT_THAT(error_of(text), HasSubstr("assembly file")) << text;
  }
}

TEST_F(AssemblyFile, PartVoxelsFillTheSolidAndKeepAThinPart) {
  const AssemblyModel m = read_assembly(write(kStack));
  const voxel::GridSpec grid = voxel::grid_over({{-1, -1, -1}, {4, 1, 2}}, 100);  // 0.05 voxels
  // The 1 x 1 x 1 cube: 20³ voxel centres inside, and the surface's layer about them.
  const auto solid = part_voxels(m.parts[1].mesh, grid);
  EXPECT_GE(solid.size(), 20U * 20 * 20);
  EXPECT_LE(solid.size(), 22U * 22 * 22);
  EXPECT_TRUE(std::is_sorted(solid.begin(), solid.end()));
  // A sheet thinner than a voxel has no voxel centre inside, yet its surface's voxels.
  cube("sheet.obj", 1, 1, 0.001);
  const auto sheet = part_voxels(render::read_mesh((dir_ / "sheet.obj").string()), grid);
  EXPECT_GE(sheet.size(), 20U * 20);
}

TEST(StateEstimate, EvidenceScoresEachPartOnItsOwnVoxels) {
  VoxelGrid g;
  g.size = {4, 1, 1};
  g.values = {1, 1, 0.5, 0};
  g.seen = {4, 4, 4, 0};
  // Part 0 owns voxel 0 and shares 1 with part 1; part 1 also owns 2; part 2 has only the unseen 3.
  const std::vector<std::vector<std::uint32_t>> voxels{{0, 1}, {1, 2}, {3}};
  const auto mean = part_evidence(g, voxels, {Evidence::mean, 0});
  EXPECT_DOUBLE_EQ(mean[0].score, 1);
  EXPECT_DOUBLE_EQ(mean[1].score, 0.5);
  EXPECT_EQ(mean[2].seen, 0);
  EXPECT_DOUBLE_EQ(mean[2].score, 0);
  // Voxel 2 is outside 2 of its 4 silhouettes: in the hull only when 2 misses are forgiven.
  EXPECT_DOUBLE_EQ(part_evidence(g, voxels, {Evidence::hull, 1})[1].score, 0);
  EXPECT_DOUBLE_EQ(part_evidence(g, voxels, {Evidence::hull, 2})[1].score, 1);
}

TEST(StateEstimate, TheBestStateIsConnectedAndGreedyFindsItOnAPath) {
  AssemblyGraph path({"a", "b", "c", "d", "e"});
  for (int i = 0; i + 1 < 5; ++i) path.connect(i, i + 1);
  // a and e score high, b is a weak link, c and d low: keeping a..e costs b, c, d's shortfall.
  const std::vector<double> scores{1.0, 0.85, 0.5, 0.5, 1.0};
  const StateChoice exact = best_valid_state(path, scores, 0.8);
  EXPECT_TRUE(exact.exact);
  EXPECT_EQ(exact.compared, 15);
  EXPECT_EQ(describe(path, exact.state), "{a, b}");
  EXPECT_NEAR(exact.objective, 0.2 + 0.05, 1e-12);
  const StateChoice greedy = best_valid_state(path, scores, 0.8, 1);
  EXPECT_FALSE(greedy.exact);
  EXPECT_EQ(describe(path, greedy.state), "{a, b}");
  // Were the middle parts nearly present, joining both ends would pay.
  EXPECT_EQ(describe(path, best_valid_state(path, {1.0, 0.85, 0.75, 0.75, 1.0}, 0.8).state), "{a, b, c, d, e}");
  EXPECT_THROW(best_valid_state(path, {1.0}, 0.8), Error);
}

TEST(StateEstimate, AccuracyIsTheFractionOfPartsRight) {
  PartSet estimate, truth;
  estimate.insert(0);
  estimate.insert(1);
  truth.insert(0);
  truth.insert(2);
  EXPECT_DOUBLE_EQ(assembly_accuracy(estimate, truth, 4), 0.5);  // 0 right, 1 and 2 wrong, 3 right
  EXPECT_THROW(assembly_accuracy(estimate, truth, 0), Error);
}

}  // namespace
}  // namespace vp::assembly
