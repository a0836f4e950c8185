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

  auto addLevelSet = [&](vtkIdType id, const double* points, const std::vector<std::int64_t>& tris,
                       const double bounds[6], double volume, double mass, const double centroid[3]) {
    const double dx = bounds[1] - bounds[0], dy = bounds[3] - bounds[2], dz = bounds[5] - bounds[4];
    const double h = this->VoxelSize > 0.0 ? this->VoxelSize
                                           : this->RelativeVoxelSize * std::sqrt(dx * dx + dy * dy + dz * dz);
    if (tris.empty() || std::max({ dx, dy, dz }) < h)
    {
      return false;
    }
    openvdb::FloatGrid::Ptr grid = fracture::TrianglesToLevelSet(points, tris, h, this->HalfBandWidth);
    grid->setName("fragment_" + std::to_string(id));
    const double lsVolume = fracture::InteriorVolume(*grid);
    grid->insertMeta("volume", openvdb::DoubleMetadata(volume > 0.0 ? volume : lsVolume));
    grid->insertMeta("level_set_volume", openvdb::DoubleMetadata(lsVolume));
    grid->insertMeta("mass", openvdb::DoubleMetadata(mass));
    grid->insertMeta("centroid",
      openvdb::Vec3DMetadata(openvdb::Vec3d(centroid[0], centroid[1], centroid[2])));
    grids.push_back(grid);
    return true;
  };

  vtkIdType tiny = 0;
  if (vtkUnstructuredGrid* grid = vtkUnstructuredGrid::SafeDownCast(input))
  {
    std::vector<double> points;
    std::vector<fracture_vtk::Fragment> fragments;
    const std::string problem = fracture_vtk::ExtractFragments(grid, this->Density, points, fragments);
    if (!problem.empty())
    {
      vtkErrorMacro(<< problem);
      return;
    }
    for (const auto& f : fragments)
    {
      tiny += addLevelSet(f.Id, points.data(), f.Triangles, f.Bounds, f.Volume, f.Mass, f.Centroid) ? 0 : 1;
    }
  }
  else if (vtkPolyData* surfaces = vtkPolyData::SafeDownCast(input))
  {
    vtkDataArray* fragmentId = surfaces->GetCellData()->GetArray("FragmentId");
    if (!fragmentId)
    {
      vtkErrorMacro("The surfaces have no cell array FragmentId (vtkFragmentLevelSet writes one).");
      return;
    }
    std::vector<double> points(3 * surfaces->GetNumberOfPoints());
    for (vtkIdType p = 0; p < surfaces->GetNumberOfPoints(); ++p)
    {
      surfaces->GetPoint(p, &points[3 * p]);
    }
    std::map<vtkIdType, std::vector<std::int64_t>> trianglesOf;
    std::map<vtkIdType, std::array<double, 6>> boundsOf;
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
      auto& tris = trianglesOf[id];
      auto b = boundsOf.emplace(id, std::array<double, 6>{ 1e300, -1e300, 1e300, -1e300, 1e300, -1e300 }).first;
      for (int k = 0; k < 3; ++k)
      {
        tris.push_back(pts[k]);
        for (int i = 0; i < 3; ++i)
        {
          b->second[2 * i] = std::min(b->second[2 * i], points[3 * pts[k] + i]);
          b->second[2 * i + 1] = std::max(b->second[2 * i + 1], points[3 * pts[k] + i]);
        }
      }
    }
    for (const auto& [id, tris] : trianglesOf)
    {
      const auto& b = boundsOf[id];
      const double centre[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
      tiny += addLevelSet(id, points.data(), tris, b.data(), 0.0, 0.0, centre) ? 0 : 1;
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
    grids.push_back(fog);
  }
  if (tiny > 0)
  {
    vtkWarningMacro(<< tiny << " fragments are smaller than a voxel and were not written; use "
                    << "a smaller voxel.");
  }
  try
  {
    openvdb::io::File file(this->FileName);
    file.write(grids);
    file.close();
  }
  catch (const openvdb::Exception& e)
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
