#include "part_voxels.hpp"

#include <vtkCell.h>
#include <vtkImageData.h>
#include <vtkImageStencilData.h>
#include <vtkPoints.h>
#include <vtkPolyDataToImageStencil.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vp/error.hpp>

namespace vp::assembly {

std::vector<std::uint32_t> part_voxels(const render::Mesh& part, const voxel::GridSpec& grid) {
  const std::size_t nx = static_cast<std::size_t>(grid.size[0]), ny = static_cast<std::size_t>(grid.size[1]),
                    nz = static_cast<std::size_t>(grid.size[2]);
  if (nx * ny * nz == 0 || nx * ny * nz > 0xFFFFFFFFu) throw Error("a part's voxels need a grid of 1 to 2^32 voxels");
  std::vector<std::uint8_t> inside(nx * ny * nz, 0);

  // The voxel centres inside the closed surface: the stencil's runs along x, row by row.
  auto stencil = vtkSmartPointer<vtkPolyDataToImageStencil>::New();
  stencil->SetInputData(part.triangles);
  stencil->SetOutputOrigin(grid.origin[0], grid.origin[1], grid.origin[2]);
  stencil->SetOutputSpacing(grid.voxel, grid.voxel, grid.voxel);
  stencil->SetOutputWholeExtent(0, grid.size[0] - 1, 0, grid.size[1] - 1, 0, grid.size[2] - 1);
  stencil->Update();
  vtkImageStencilData* runs = stencil->GetOutput();
  for (int z = 0; z < grid.size[2]; ++z) {
    for (int y = 0; y < grid.size[1]; ++y) {
      int iter = 0;
      for (int x0 = 0, x1 = grid.size[0] - 1, from = 0, to = grid.size[0] - 1;
           runs->GetNextExtent(x0, x1, from, to, y, z, iter) != 0;) {
        std::fill_n(inside.begin() + static_cast<std::ptrdiff_t>((static_cast<std::size_t>(z) * ny + y) * nx + x0),
                    x1 - x0 + 1, 1);
      }
    }
  }

  // The voxels the surface passes through, from samples spaced half a voxel over each triangle.
  vtkPoints* points = part.triangles->GetPoints();
  const Eigen::Vector3d origin(grid.origin[0], grid.origin[1], grid.origin[2]);
  for (vtkIdType c = 0; c < part.triangles->GetNumberOfCells(); ++c) {
    vtkCell* cell = part.triangles->GetCell(c);
    if (cell->GetNumberOfPoints() != 3) continue;
    Eigen::Vector3d v[3];
    for (int k = 0; k < 3; ++k) points->GetPoint(cell->GetPointId(k), v[k].data());
    const double longest = std::max({(v[1] - v[0]).norm(), (v[2] - v[1]).norm(), (v[0] - v[2]).norm()});
    const int steps = static_cast<int>(std::clamp(std::ceil(2 * longest / grid.voxel), 1.0, 4096.0));
    for (int i = 0; i <= steps; ++i) {
      for (int j = 0; i + j <= steps; ++j) {
        const Eigen::Vector3d p = (v[0] + (v[1] - v[0]) * i / steps + (v[2] - v[0]) * j / steps - origin) / grid.voxel;
        const long x = std::lround(p.x()), y = std::lround(p.y()), z = std::lround(p.z());
        if (x < 0 || y < 0 || z < 0 || x >= grid.size[0] || y >= grid.size[1] || z >= grid.size[2]) continue;
        inside[(static_cast<std::size_t>(z) * ny + static_cast<std::size_t>(y)) * nx + static_cast<std::size_t>(x)] = 1;
      }
    }
  }

  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < inside.size(); ++i) {
    if (inside[i]) out.push_back(static_cast<std::uint32_t>(i));
  }
  return out;
}

}  // namespace vp::assembly
