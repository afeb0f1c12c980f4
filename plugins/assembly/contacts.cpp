#include "contacts.hpp"

#include <vtkCell.h>
#include <vtkGenericCell.h>
#include <vtkPoints.h>
#include <vtkStaticCellLocator.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vp/error.hpp>

namespace vp::assembly {

namespace {

constexpr int kMaxStepsPerEdge = 64;

struct Bounds {
  double b[6];
  [[nodiscard]] bool within(const Bounds& o, double eps) const {
    for (int i = 0; i < 3; ++i) {
      if (b[2 * i] > o.b[2 * i + 1] + eps || o.b[2 * i] > b[2 * i + 1] + eps) return false;
    }
    return true;
  }
};

// Calls f(point) for each vertex of each triangle and for samples spaced about `spacing` over it.
template <class F>
bool any_surface_point(vtkPolyData& mesh, double spacing, F&& f) {
  vtkPoints* points = mesh.GetPoints();
  for (vtkIdType c = 0; c < mesh.GetNumberOfCells(); ++c) {
    vtkCell* cell = mesh.GetCell(c);
    if (cell->GetNumberOfPoints() != 3) continue;
    Eigen::Vector3d v[3];
    for (int k = 0; k < 3; ++k) points->GetPoint(cell->GetPointId(k), v[k].data());
    const double longest = std::max({(v[1] - v[0]).norm(), (v[2] - v[1]).norm(), (v[0] - v[2]).norm()});
    const int steps = static_cast<int>(std::clamp(std::ceil(longest / spacing), 1.0, double{kMaxStepsPerEdge}));
    for (int i = 0; i <= steps; ++i) {
      for (int j = 0; i + j <= steps; ++j) {
        const double a = static_cast<double>(i) / steps, b = static_cast<double>(j) / steps;
        const Eigen::Vector3d p = v[0] + a * (v[1] - v[0]) + b * (v[2] - v[0]);
        if (f(p)) return true;
      }
    }
  }
  return false;
}

}  // namespace

std::vector<std::pair<int, int>> find_contacts(const std::vector<const render::Mesh*>& parts, double epsilon) {
  if (!(epsilon > 0) || !std::isfinite(epsilon)) throw Error("contact_epsilon must be a positive distance");
  const std::size_t n = parts.size();
  std::vector<Bounds> bounds(n);
  std::vector<vtkSmartPointer<vtkStaticCellLocator>> locators(n);
  for (std::size_t i = 0; i < n; ++i) {
    parts[i]->triangles->GetBounds(bounds[i].b);
    locators[i] = vtkSmartPointer<vtkStaticCellLocator>::New();
    locators[i]->SetDataSet(parts[i]->triangles);
    locators[i]->BuildLocator();
  }
  std::vector<std::pair<int, int>> out;
  auto cell = vtkSmartPointer<vtkGenericCell>::New();
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      if (!bounds[a].within(bounds[b], epsilon)) continue;
      // Sample the part with fewer triangles; measure to the other's exact surface.
      const bool a_smaller = parts[a]->triangles->GetNumberOfCells() <= parts[b]->triangles->GetNumberOfCells();
      const std::size_t sampled = a_smaller ? a : b, other = a_smaller ? b : a;
      const bool touch = any_surface_point(*parts[sampled]->triangles, epsilon / 2, [&](const Eigen::Vector3d& p) {
        double x[3] = {p.x(), p.y(), p.z()}, closest[3], d2 = 0;
        vtkIdType id = -1;
        int sub = 0;
        // Only points near the other's box can be near its surface.
        for (int k = 0; k < 3; ++k) {
          if (x[k] < bounds[other].b[2 * k] - epsilon || x[k] > bounds[other].b[2 * k + 1] + epsilon) return false;
        }
        return locators[other]->FindClosestPointWithinRadius(x, epsilon, closest, cell, id, sub, d2) != 0;
      });
      if (touch) out.emplace_back(static_cast<int>(a), static_cast<int>(b));
    }
  }
  return out;
}

}  // namespace vp::assembly
