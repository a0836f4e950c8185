#include "vtkOpenVDBWriter.h"

#include "FractureFragments.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <openvdb/io/File.h>

#include <map>

vtkStandardNewMacro(vtkOpenVDBWriter);

//------------------------------------------------------------------------------
vtkOpenVDBWriter::~vtkOpenVDBWriter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkOpenVDBWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

namespace
{
// The triangles of each FragmentId of vtkFragmentLevelSet's surfaces, their bounds and the
// bounds' centre; the surfaces' points into `points` (3 each).
std::map<vtkIdType, fracture_vtk::Fragment> SurfaceFragments(
  vtkPolyData* surfaces, vtkDataArray* fragmentId, std::vector<double>& points)
{
  points.resize(3 * surfaces->GetNumberOfPoints());
  for (vtkIdType p = 0; p < surfaces->GetNumberOfPoints(); ++p)
  {
    surfaces->GetPoint(p, &points[3 * p]);
  }
  std::map<vtkIdType, fracture_vtk::Fragment> fragmentOf;
  vtkIdType npts;
  const vtkIdType* pts;
  vtkCellArray* polys = surfaces->GetPolys();
  vtkIdType c = surfaces->GetNumberOfVerts() + surfaces->GetNumberOfLines();
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts); ++c)
  {
    if (npts != 3)
    {
      continue;
    }
    const vtkIdType id = static_cast<vtkIdType>(fragmentId->GetComponent(c, 0));
    fracture_vtk::Fragment& f = fragmentOf[id];
    f.Id = id;
    for (int k = 0; k < 3; ++k)
    {
      f.Triangles.push_back(pts[k]);
      for (int i = 0; i < 3; ++i)
      {
        f.Bounds[2 * i] = std::min(f.Bounds[2 * i], points[3 * pts[k] + i]);
        f.Bounds[2 * i + 1] = std::max(f.Bounds[2 * i + 1], points[3 * pts[k] + i]);
      }
    }
  }
  for (auto& entry : fragmentOf)
  {
    fracture_vtk::Fragment& f = entry.second;
    for (int i = 0; i < 3; ++i)
    {
      f.Centroid[i] = 0.5 * (f.Bounds[2 * i] + f.Bounds[2 * i + 1]);
    }
  }
  return fragmentOf;
}

// An image's point scalars as a fog volume on its lattice (zero voxels left inactive).
openvdb::FloatGrid::Ptr FogVolume(vtkImageData* image, vtkDataArray* scalars)
{
  int dims[3];
  image->GetDimensions(dims);
  double spacing[3], origin[3];
  image->GetSpacing(spacing);
  image->GetOrigin(origin);
  openvdb::FloatGrid::Ptr fog = openvdb::FloatGrid::create(0.0f);
  openvdb::math::Mat4d m = openvdb::math::Mat4d::identity();
  m.preScale(openvdb::Vec3d(spacing[0], spacing[1], spacing[2]));
  m.postTranslate(openvdb::Vec3d(origin[0], origin[1], origin[2]));
  fog->setTransform(openvdb::math::Transform::createLinearTransform(m));
  auto accessor = fog->getAccessor();
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const float v = static_cast<float>(
          scalars->GetComponent(i + dims[0] * (j + static_cast<vtkIdType>(dims[1]) * k), 0));
        if (v != 0.0f)
        {
          accessor.setValue(openvdb::Coord(i, j, k), v);
        }
      }
    }
  }
  fog->setGridClass(openvdb::GRID_FOG_VOLUME);
  fog->setName(scalars->GetName() ? scalars->GetName() : "density");
  return fog;
}
}

//------------------------------------------------------------------------------
void vtkOpenVDBWriter::WriteData()
{
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName: set the .vdb file to write.");
    return;
  }
  if (this->VoxelSize < 0.0 || (this->VoxelSize == 0.0 && !(this->RelativeVoxelSize > 0.0)))
  {
    vtkErrorMacro("The voxel size must be positive (VoxelSize > 0, or RelativeVoxelSize > 0).");
    return;
  }
  openvdb::initialize();
  openvdb::GridPtrVec grids;
  vtkDataObject* input = this->GetInput();

  // One level-set grid per fragment; false when it is too small for a voxel.
  auto addLevelSet = [&](const fracture_vtk::Fragment& f, const double* points)
  {
    const double h = fracture_vtk::FragmentVoxelSize(f, this->VoxelSize, this->RelativeVoxelSize);
    if (fracture_vtk::TooSmall(f, h))
    {
      return false;
    }
    openvdb::FloatGrid::Ptr grid =
      fracture::TrianglesToLevelSet(points, f.Triangles, h, this->HalfBandWidth);
    grid->setName("fragment_" + std::to_string(f.Id));
    const double lsVolume = fracture::InteriorVolume(*grid);
    grid->insertMeta("volume", openvdb::DoubleMetadata(f.Volume > 0.0 ? f.Volume : lsVolume));
    grid->insertMeta("level_set_volume", openvdb::DoubleMetadata(lsVolume));
    grid->insertMeta("mass", openvdb::DoubleMetadata(f.Mass));
    grid->insertMeta("centroid",
      openvdb::Vec3DMetadata(openvdb::Vec3d(f.Centroid[0], f.Centroid[1], f.Centroid[2])));
    grids.push_back(grid);
    return true;
  };

  vtkIdType tiny = 0;
  try
  {
    if (vtkUnstructuredGrid* grid = vtkUnstructuredGrid::SafeDownCast(input))
    {
      std::vector<double> points;
      std::vector<fracture_vtk::Fragment> fragments;
      const std::string problem =
        fracture_vtk::ExtractFragments(grid, this->Density, points, fragments);
      if (!problem.empty())
      {
        vtkErrorMacro(<< problem);
        return;
      }
      for (std::size_t k = 0; k < fragments.size(); ++k)
      {
        tiny += addLevelSet(fragments[k], points.data()) ? 0 : 1;
        this->UpdateProgress(0.9 * (k + 1) / fragments.size());
      }
    }
    else if (vtkPolyData* surfaces = vtkPolyData::SafeDownCast(input))
    {
      vtkDataArray* fragmentId = surfaces->GetCellData()->GetArray("FragmentId");
      if (!fragmentId)
      {
        vtkErrorMacro(
          "The surfaces have no cell array FragmentId (vtkFragmentLevelSet writes one).");
        return;
      }
      std::vector<double> points;
      for (const auto& entry : SurfaceFragments(surfaces, fragmentId, points))
      {
        tiny += addLevelSet(entry.second, points.data()) ? 0 : 1;
      }
    }
    else if (vtkImageData* image = vtkImageData::SafeDownCast(input))
    {
      vtkDataArray* scalars = image->GetPointData()->GetScalars();
      if (!scalars)
      {
        vtkErrorMacro("The image has no point scalars to write as a fog volume.");
        return;
      }
      grids.push_back(FogVolume(image, scalars));
    }
    if (tiny > 0)
    {
      vtkWarningMacro(<< tiny << " fragments are smaller than a voxel and were not written; use "
                      << "a smaller voxel.");
    }
    openvdb::io::File file(this->FileName);
    file.write(grids);
    file.close();
    this->UpdateProgress(1.0);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Could not write " << this->FileName << ": " << e.what());
  }
}

//------------------------------------------------------------------------------
void vtkOpenVDBWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
  os << indent << "RelativeVoxelSize: " << this->RelativeVoxelSize << "\n";
  os << indent << "HalfBandWidth: " << this->HalfBandWidth << "\n";
  os << indent << "Density: " << this->Density << "\n";
}
