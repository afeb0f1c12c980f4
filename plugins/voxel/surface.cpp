#include "surface.hpp"

#include "atomic_file.hpp"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedShortArray.h>
#include <vtkXMLImageDataWriter.h>

#include <algorithm>
#include <vp/error.hpp>

namespace vp::voxel {

namespace {

void check(const VoxelGrid& g, int channel) {
  if (g.count() == 0) throw Error("the voxel grid is empty");
  if (channel < 0 || channel >= g.channels) throw Error("the voxel grid has no channel " + std::to_string(channel));
}

}  // namespace

vtkSmartPointer<vtkPolyData> grid_surface(const VoxelGrid& g, double level, int channel) {
  check(g, channel);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(g.size[0] + 2, g.size[1] + 2, g.size[2] + 2);
  image->SetSpacing(g.voxel, g.voxel, g.voxel);
  image->SetOrigin(g.origin[0] - g.voxel, g.origin[1] - g.voxel, g.origin[2] - g.voxel);
  auto values = vtkSmartPointer<vtkFloatArray>::New();
  values->SetNumberOfTuples(static_cast<vtkIdType>(g.size[0] + 2) * (g.size[1] + 2) * (g.size[2] + 2));
  values->Fill(0);
  for (int z = 0; z < g.size[2]; ++z)
    for (int y = 0; y < g.size[1]; ++y)
      for (int x = 0; x < g.size[0]; ++x) {
        const vtkIdType at = (static_cast<vtkIdType>(z + 1) * (g.size[1] + 2) + (y + 1)) * (g.size[0] + 2) + (x + 1);
        values->SetValue(at, g.value(g.index(x, y, z), channel));
      }
  image->GetPointData()->SetScalars(values);
  auto surface = vtkSmartPointer<vtkFlyingEdges3D>::New();
  surface->SetInputData(image);
  surface->SetValue(0, level);
  surface->ComputeNormalsOff();
  surface->ComputeScalarsOff();
  surface->Update();
  if (surface->GetOutput()->GetNumberOfPolys() == 0) throw Error("no voxel of the grid crosses the surface's level");
  return surface->GetOutput();
}

vtkSmartPointer<vtkPolyData> grid_points(const VoxelGrid& g, double level, int channel) {
  check(g, channel);
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto vertices = vtkSmartPointer<vtkCellArray>::New();
  for (int z = 0; z < g.size[2]; ++z)
    for (int y = 0; y < g.size[1]; ++y)
      for (int x = 0; x < g.size[0]; ++x) {
        if (!(g.value(g.index(x, y, z), channel) > level)) continue;
        const cv::Vec3d c = g.centre(x, y, z);
        const vtkIdType id = points->InsertNextPoint(c[0], c[1], c[2]);
        vertices->InsertNextCell(1, &id);
      }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->SetVerts(vertices);
  return cloud;
}

void write_ply(vtkPolyData* data, const std::filesystem::path& path) {
  write_atomically(path, ".ply", [&](const std::filesystem::path& partial) {
    auto writer = vtkSmartPointer<vtkPLYWriter>::New();
    writer->SetInputData(data);
    writer->SetFileTypeToBinary();
    writer->SetFileName(partial.c_str());
    return writer->Write() == 1 && writer->GetErrorCode() == 0;
  });
}

void write_vti(const VoxelGrid& grid, const std::filesystem::path& path) {
  if (grid.count() == 0) throw Error("cannot write '" + path.string() + "': the grid is empty");
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(grid.size[0], grid.size[1], grid.size[2]);
  image->SetOrigin(grid.origin[0], grid.origin[1], grid.origin[2]);
  image->SetSpacing(grid.voxel, grid.voxel, grid.voxel);
  auto feature = vtkSmartPointer<vtkFloatArray>::New();
  feature->SetName("feature");
  feature->SetNumberOfComponents(grid.channels);
  feature->SetNumberOfTuples(static_cast<vtkIdType>(grid.count()));
  std::copy(grid.values.begin(), grid.values.end(), feature->GetPointer(0));
  auto seen = vtkSmartPointer<vtkUnsignedShortArray>::New();
  seen->SetName("seen");
  seen->SetNumberOfTuples(static_cast<vtkIdType>(grid.count()));
  std::copy(grid.seen.begin(), grid.seen.end(), seen->GetPointer(0));
  image->GetPointData()->AddArray(feature);
  image->GetPointData()->AddArray(seen);
  image->GetPointData()->SetActiveScalars("feature");
  write_atomically(path, ".vti", [&](const std::filesystem::path& partial) {
    auto writer = vtkSmartPointer<vtkXMLImageDataWriter>::New();
    writer->SetInputData(image);
    writer->SetFileName(partial.c_str());
    writer->SetDataModeToAppended();
    writer->SetCompressorTypeToZLib();
    return writer->Write() == 1 && writer->GetErrorCode() == 0;
  });
}

}  // namespace vp::voxel
