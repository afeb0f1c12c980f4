// vp_make_kit OUTDIR
//
// Writes the example kit of furniture-like parts as meshes (OUTDIR/parts/*.obj) — planks with
// holes, an L-bracket, a leg, a frame, a panel, a dowel, a corner block, a T-rail; some nearly
// alike, as real kits have — and objects that are in no kit (OUTDIR/distractors/*.obj), against
// which the detector must answer "unknown". Deterministic: the same files every run. The
// drawings and photos are rendered from these by pipelines/render_kit.yaml.
#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkConeSource.h>
#include <vtkContourTriangulator.h>
#include <vtkCylinderSource.h>
#include <vtkLinearExtrusionFilter.h>
#include <vtkNew.h>
#include <vtkParametricFunctionSource.h>
#include <vtkParametricTorus.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>
#include <vp/error.hpp>

#include "mesh.hpp"

namespace {

namespace fs = std::filesystem;
using Loop = std::vector<std::pair<double, double>>;  // a closed polygon in the xy-plane

Loop rectangle(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

Loop circle(double cx, double cy, double r, int sides = 32) {
  Loop out;
  for (int i = 0; i < sides; ++i) {
    const double a = 2 * M_PI * i / sides;
    out.emplace_back(cx + r * std::cos(a), cy + r * std::sin(a));
  }
  return out;
}

// A profile — an outline and the holes inside it — extruded along z by `thickness`, closed.
vtkSmartPointer<vtkPolyData> extrude(const std::vector<Loop>& loops, double thickness) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (const Loop& loop : loops) {
    const vtkIdType first = points->GetNumberOfPoints();
    for (const auto& [x, y] : loop) points->InsertNextPoint(x, y, 0);
    const auto n = static_cast<vtkIdType>(loop.size());
    for (vtkIdType i = 0; i < n; ++i) {
      const vtkIdType segment[2] = {first + i, first + (i + 1) % n};
      lines->InsertNextCell(2, segment);
    }
  }
  vtkNew<vtkPolyData> outline;
  outline->SetPoints(points);
  outline->SetLines(lines);
  vtkNew<vtkContourTriangulator> face;  // nested loops are holes
  face->SetInputData(outline);
  vtkNew<vtkLinearExtrusionFilter> solid;
  solid->SetInputConnection(face->GetOutputPort());
  solid->SetExtrusionTypeToVectorExtrusion();
  solid->SetVector(0, 0, thickness);
  solid->CappingOn();
  vtkNew<vtkPolyDataNormals> oriented;  // consistent, outward winding
  oriented->SetInputConnection(solid->GetOutputPort());
  oriented->ConsistencyOn();
  oriented->AutoOrientNormalsOn();
  oriented->SplittingOff();
  oriented->Update();
  return oriented->GetOutput();
}

vtkSmartPointer<vtkPolyData> transformed(vtkAlgorithmOutput* input, vtkTransform* t) {
  vtkNew<vtkTransformPolyDataFilter> filter;
  filter->SetInputConnection(input);
  filter->SetTransform(t);
  filter->Update();
  return filter->GetOutput();
}

vtkSmartPointer<vtkPolyData> cylinder_along_z(double radius, double height, double z0) {
  vtkNew<vtkCylinderSource> c;  // along y, centred
  c->SetRadius(radius);
  c->SetHeight(height);
  c->SetResolution(32);
  c->CappingOn();
  vtkNew<vtkTransform> t;
  t->Translate(0, 0, z0 + height / 2);
  t->RotateX(90);
  return transformed(c->GetOutputPort(), t);
}

vtkSmartPointer<vtkPolyData> joined(std::vector<vtkSmartPointer<vtkPolyData>> parts) {
  vtkNew<vtkAppendPolyData> all;
  for (auto& p : parts) all->AddInputData(p);
  all->Update();
  return all->GetOutput();
}

// A plank length × width × thickness (cm) with `holes` holes along its middle line.
vtkSmartPointer<vtkPolyData> plank(double length, double width, double thickness, int holes) {
  std::vector<Loop> loops{rectangle(0, 0, length, width)};
  for (int i = 0; i < holes; ++i) loops.push_back(circle(length * (i + 0.5) / holes, width / 2, 1.0));
  return extrude(loops, thickness);
}

struct Part {
  std::string name;
  vtkSmartPointer<vtkPolyData> surface;
};

std::vector<Part> kit() {
  std::vector<Part> parts;
  parts.push_back({"plank_2_holes", plank(40, 8, 1.8, 2)});
  parts.push_back({"plank_4_holes", plank(40, 8, 1.8, 4)});  // nearly the first
  parts.push_back({"short_plank", plank(24, 8, 1.8, 2)});    // the first, shorter
  parts.push_back({"l_bracket", extrude({{{0, 0}, {6, 0}, {6, 0.8}, {0.8, 0.8}, {0.8, 6}, {0, 6}}}, 3)});
  parts.push_back({"leg", extrude({rectangle(0, 0, 4, 4)}, 40)});
  parts.push_back({"frame", extrude({rectangle(0, 0, 30, 20), rectangle(3, 3, 27, 17)}, 2)});
  parts.push_back(
      {"panel",
       extrude({rectangle(0, 0, 30, 30), rectangle(10, 4, 20, 7), circle(6, 24, 1.5), circle(24, 24, 1.5)}, 1)});
  parts.push_back({"dowel", cylinder_along_z(0.8, 6, 0)});
  parts.push_back({"corner_block", extrude({{{0, 0}, {8, 0}, {0, 8}}, circle(2.2, 2.2, 0.7)}, 3)});
  parts.push_back(
      {"t_rail", extrude({{{0, 0}, {8, 0}, {8, 1.5}, {4.75, 1.5}, {4.75, 6}, {3.25, 6}, {3.25, 1.5}, {0, 1.5}}}, 30)});
  return parts;
}

std::vector<Part> distractors() {
  std::vector<Part> out;
  // A bottle: a body, a shoulder and a neck.
  vtkNew<vtkConeSource> shoulder;
  shoulder->SetRadius(3);
  shoulder->SetHeight(3);
  shoulder->SetResolution(32);
  shoulder->SetDirection(0, 0, 1);
  shoulder->SetCenter(0, 0, 13.5);
  shoulder->Update();
  out.push_back({"bottle", joined({cylinder_along_z(3, 12, 0), shoulder->GetOutput(), cylinder_along_z(1, 4, 14)})});
  vtkNew<vtkParametricTorus> torus_shape;
  torus_shape->SetRingRadius(5);
  torus_shape->SetCrossSectionRadius(1.5);
  vtkNew<vtkParametricFunctionSource> torus;
  torus->SetParametricFunction(torus_shape);
  torus->SetUResolution(48);
  torus->SetVResolution(24);
  torus->Update();
  out.push_back({"ring", torus->GetOutput()});
  vtkNew<vtkSphereSource> ball;
  ball->SetRadius(5);
  ball->SetThetaResolution(32);
  ball->SetPhiResolution(16);
  ball->Update();
  out.push_back({"ball", ball->GetOutput()});
  Loop star;
  for (int i = 0; i < 10; ++i) {
    const double a = M_PI * i / 5, r = i % 2 ? 3.0 : 8.0;
    star.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  out.push_back({"star", extrude({star}, 2)});
  return out;
}

void write_all(const std::vector<Part>& parts, const fs::path& dir) {
  fs::create_directories(dir);
  for (const Part& p : parts) {
    const fs::path file = dir / (p.name + ".obj");
    vp::render::write_obj(vp::render::prepare_mesh(p.surface, p.name), file.string());
  }
  std::printf("wrote %zu meshes to %s\n", parts.size(), dir.string().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || argv[1][0] == '-') {
    std::fprintf(stderr, "usage: vp_make_kit OUTDIR\n  writes OUTDIR/parts/*.obj and OUTDIR/distractors/*.obj\n");
    return 2;
  }
  try {
    write_all(kit(), fs::path(argv[1]) / "parts");
    write_all(distractors(), fs::path(argv[1]) / "distractors");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vp_make_kit: %s\n", e.what());
    return 1;
  }
  return 0;
}
