// vp_make_assembly OUTDIR [--scenes N] [--views N] [--seed S]
//
// Writes the synthetic assembly the assembly-state demo runs on: a shelf unit of eleven parts
// (OUTDIR/parts/*.obj, placed by OUTDIR/assembly.yaml, contacts found from the surfaces), and N
// scenes, each a valid state drawn uniformly (the assembly graph's sampler) and rendered by VTK
// from V calibrated cameras around it at two elevations (OUTDIR/views/sNN_vVV.png, shaded on
// black; OUTDIR/cameras.yaml), with each scene's parts in OUTDIR/truth.yaml. Needs an X server
// (xvfb-run -a). Deterministic for a seed.
#include <vtkAppendPolyData.h>
#include <vtkCubeSource.h>
#include <vtkNew.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <string>
#include <vector>

#include "assembly_model.hpp"
#include "camera.hpp"
#include "mesh.hpp"
#include "offscreen_renderer.hpp"
#include "valid_states.hpp"

namespace {

namespace fs = std::filesystem;
using namespace vp;

struct Block {
  const char* name;
  Eigen::Vector3d size, centre;  // metres
};

// A shelf unit on a base: panels, a shelf, a top, boxes on the base, the shelf and the top, and a
// handle on one box. Each part sits on or against another, so the contacts form a graph with cycles.
const std::vector<Block>& shelf_unit() {
  static const std::vector<Block> parts{
      {"base", {0.60, 0.32, 0.03}, {0, 0, 0.015}},
      {"side_left", {0.03, 0.32, 0.50}, {-0.285, 0, 0.28}},
      {"side_right", {0.03, 0.32, 0.50}, {0.285, 0, 0.28}},
      {"back", {0.54, 0.02, 0.50}, {0, 0.15, 0.28}},
      {"shelf", {0.54, 0.29, 0.02}, {0, -0.005, 0.28}},
      {"top", {0.60, 0.32, 0.03}, {0, 0, 0.545}},
      {"box_low_left", {0.18, 0.20, 0.12}, {-0.15, -0.03, 0.09}},
      {"box_low_right", {0.14, 0.20, 0.18}, {0.16, -0.03, 0.12}},
      {"box_shelf", {0.22, 0.20, 0.10}, {-0.05, -0.03, 0.34}},
      {"box_top", {0.12, 0.12, 0.08}, {0.15, 0, 0.60}},
      {"handle", {0.06, 0.02, 0.02}, {0.16, -0.14, 0.15}},
  };
  return parts;
}

void write_assembly(const fs::path& out) {
  fs::create_directories(out / "parts");
  std::ofstream yaml(out / "assembly.yaml");
  yaml << "# The shelf unit of vp_make_assembly: parts in metres, each mesh centred on its own origin and\n"
          "# placed by t; contacts are found where two surfaces come within contact_epsilon.\n"
          "contact_epsilon: 0.003\nparts:\n";
  for (const Block& b : shelf_unit()) {
    vtkNew<vtkCubeSource> cube;
    cube->SetXLength(b.size.x());
    cube->SetYLength(b.size.y());
    cube->SetZLength(b.size.z());
    cube->Update();
    render::write_obj(render::prepare_mesh(cube->GetOutput(), b.name),
                      (out / "parts" / (std::string(b.name) + ".obj")).string());
    yaml << "  - {name: " << b.name << ", mesh: parts/" << b.name << ".obj, t: [" << b.centre.x() << ", "
         << b.centre.y() << ", " << b.centre.z() << "]}\n";
  }
}

void write_matrix(std::ofstream& out, const Eigen::Matrix3d& m) {
  out << "[";
  for (int i = 0; i < 9; ++i) out << (i ? ", " : "") << m(i / 3, i % 3);
  out << "]";
}

int run(const fs::path& out, int scenes, int views, unsigned seed) {
  write_assembly(out);
  const assembly::AssemblyModel model = assembly::read_assembly(out / "assembly.yaml");
  const voxel::Box box = model.box();
  const Eigen::Vector3d centre((box.lo[0] + box.hi[0]) / 2, (box.lo[1] + box.hi[1]) / 2, (box.lo[2] + box.hi[2]) / 2);
  fs::create_directories(out / "views");
  std::ofstream cameras(out / "cameras.yaml"), truth(out / "truth.yaml");
  cameras.precision(10);
  cameras << "cameras:\n";
  truth << "# The parts each scene shows (a valid state drawn uniformly).\n";
  assembly::StateSampler sampler(model.graph, seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> turn(0, 360);
  render::OffscreenRenderer renderer;
  render::Lighting lighting;
  for (int s = 0; s < scenes; ++s) {
    const assembly::PartSet state = sampler.next();
    vtkNew<vtkAppendPolyData> scene;
    char item[16];
    std::snprintf(item, sizeof item, "s%02d", s);
    truth << item << ": [";
    bool first = true;
    state.for_each([&](int p) {
      scene->AddInputData(model.parts[static_cast<std::size_t>(p)].mesh.triangles);
      truth << (first ? "" : ", ") << model.parts[static_cast<std::size_t>(p)].name;
      first = false;
    });
    truth << "]\n";
    scene->Update();
    const render::Mesh mesh = render::prepare_mesh(scene->GetOutput(), item);
    const double offset = turn(rng);
    for (int v = 0; v < views; ++v) {
      const render::Viewpoint at{offset + 360.0 * v / views, v % 2 ? 50.0 : 20.0, 0};
      const render::Camera camera = render::look_at(centre, at, 2.0, 700, 480, 400);
      char name[32];
      std::snprintf(name, sizeof name, "%s_v%02d", item, v);
      const render::RenderedView seen = renderer.render(mesh, camera, &lighting);
      cv::imwrite((out / "views" / (std::string(name) + ".png")).string(), seen.shaded);
      cameras << "  - {view: " << name << ", K: ";
      write_matrix(cameras, camera.K);
      cameras << ", R: ";
      write_matrix(cameras, camera.R);
      cameras << ", t: [" << camera.t.x() << ", " << camera.t.y() << ", " << camera.t.z() << "]}\n";
    }
    std::printf("%s: %d of %zu parts, %d views\n", item, state.size(), model.parts.size(), views);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int scenes = 12, views = 12;
  unsigned seed = 1;
  fs::path out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--scenes" || a == "--views" || a == "--seed") && i + 1 < argc) {
      const int value = std::atoi(argv[++i]);
      if (a == "--scenes") {
        scenes = value;
      } else if (a == "--views") {
        views = value;
      } else {
        seed = static_cast<unsigned>(value);
      }
    } else if (!a.empty() && a[0] != '-' && out.empty()) {
      out = a;
    } else {
      out.clear();
      break;
    }
  }
  if (out.empty() || scenes < 1 || views < 2) {
    std::fprintf(stderr,
                 "usage: vp_make_assembly OUTDIR [--scenes N] [--views N] [--seed S]\n"
                 "  writes OUTDIR/assembly.yaml, parts/*.obj, views/*.png, cameras.yaml and truth.yaml\n");
    return 2;
  }
  try {
    return run(out, scenes, views, seed);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vp_make_assembly: %s\n", e.what());
    return 1;
  }
}
