#include "vtkFragmentLevelSet.h"

#include "FractureDistributed.h"
#include "FractureFragments.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkFragmentLevelSet);

//------------------------------------------------------------------------------
vtkFragmentLevelSet::vtkFragmentLevelSet()
{
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkTable* vtkFragmentLevelSet::GetFragmentTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

//------------------------------------------------------------------------------
int vtkFragmentLevelSet::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

//------------------------------------------------------------------------------
int vtkFragmentLevelSet::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPolyData" : "vtkTable");
  return 1;
}

//------------------------------------------------------------------------------
int vtkFragmentLevelSet::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkPolyData* surfaces = vtkPolyData::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  // Distributed data: a fragment's level set needs all of its tets, so the pieces are gathered
  // on the first process (shared points merged), which makes every level set and the table;
  // the others output nothing. (Collective: every piece takes this path.)
  const vtkSmartPointer<vtkDataSet> gathered = fracture_vtk::GatherOnFirstProcess(input, outputVector);
  if (input && !gathered)
  {
    return 1; // another process makes the level sets
  }
  input = vtkUnstructuredGrid::SafeDownCast(gathered);
  if (this->VoxelSize < 0.0 || (this->VoxelSize == 0.0 && !(this->RelativeVoxelSize > 0.0)))
  {
    vtkErrorMacro("The voxel size must be positive: set VoxelSize > 0, or VoxelSize 0 and "
                  "RelativeVoxelSize > 0 (got "
      << this->VoxelSize << " and " << this->RelativeVoxelSize << ").");
    return 0;
  }
  std::vector<double> points;
  std::vector<fracture_vtk::Fragment> fragments;
  const std::string problem = fracture_vtk::ExtractFragments(input, this->Density, points, fragments);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return 0;
  }
  // Refuse a voxel size that needs too much memory before any grid exists.
  double voxels = 0.0;
  for (const auto& f : fragments)
  {
    const double h = fracture_vtk::FragmentVoxelSize(f, this->VoxelSize, this->RelativeVoxelSize);
    if (!fracture_vtk::TooSmall(f, h))
    {
      voxels += fracture::EstimateNarrowBandVoxels(f.Area, h, this->HalfBandWidth);
    }
  }
  if (voxels > this->MaxVoxels)
  {
    vtkErrorMacro("The voxel size needs about " << voxels << " narrow-band voxels, more than "
                  << "MaxVoxels (" << this->MaxVoxels << "); use a larger voxel size.");
    return 0;
  }

  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkIdTypeArray> surfaceFragment;
  surfaceFragment->SetName("FragmentId");
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("FragmentId");
  vtkNew<vtkDoubleArray> volume, levelSetVolume, mass, centroid, bounds, voxelSize;
  volume->SetName("Volume");
  levelSetVolume->SetName("LevelSetVolume");
  mass->SetName("Mass");
  centroid->SetName("Centroid");
  centroid->SetNumberOfComponents(3);
  bounds->SetName("Bounds");
  bounds->SetNumberOfComponents(6);
  voxelSize->SetName("VoxelSize");
  vtkIdType tiny = 0;
  for (std::size_t i = 0; i < fragments.size(); ++i)
  {
    const fracture_vtk::Fragment& f = fragments[i];
    const double h = fracture_vtk::FragmentVoxelSize(f, this->VoxelSize, this->RelativeVoxelSize);
    double lsVolume = 0.0;
    if (fracture_vtk::TooSmall(f, h))
    {
      ++tiny;
    }
    else
    {
      openvdb::FloatGrid::Ptr grid;
      try
      {
        grid = fracture::TrianglesToLevelSet(points.data(), f.Triangles, h, this->HalfBandWidth);
      }
      catch (const std::exception& e)
      {
        vtkErrorMacro("OpenVDB could not voxelise fragment " << f.Id << ": " << e.what());
        return 0;
      }
      lsVolume = fracture::InteriorVolume(*grid);
      std::vector<double> sp;
      std::vector<std::int64_t> st;
      fracture::LevelSetSurface(*grid, this->Adaptivity, sp, st);
      const vtkIdType offset = outPoints->GetNumberOfPoints();
      for (std::size_t p = 0; p < sp.size(); p += 3)
      {
        outPoints->InsertNextPoint(&sp[p]);
      }
      for (std::size_t t = 0; t < st.size(); t += 3)
      {
        triangles->InsertNextCell({ offset + st[t], offset + st[t + 1], offset + st[t + 2] });
        surfaceFragment->InsertNextValue(f.Id);
      }
    }
    ids->InsertNextValue(f.Id);
    volume->InsertNextValue(f.Volume);
    levelSetVolume->InsertNextValue(lsVolume);
    mass->InsertNextValue(f.Mass);
    centroid->InsertNextTuple(f.Centroid);
    bounds->InsertNextTuple(f.Bounds);
    voxelSize->InsertNextValue(h);
    this->UpdateProgress(static_cast<double>(i + 1) / fragments.size());
    if (this->GetAbortExecute())
    {
      return 0;
    }
  }
  surfaces->SetPoints(outPoints);
  surfaces->SetPolys(triangles);
  surfaces->GetCellData()->AddArray(surfaceFragment);
  table->AddColumn(ids);
  for (vtkDoubleArray* column : { volume.Get(), levelSetVolume.Get(), mass.Get(), centroid.Get(),
         bounds.Get(), voxelSize.Get() })
  {
    table->AddColumn(column);
  }
  if (tiny > 0)
  {
    vtkWarningMacro(<< tiny << " fragments are smaller than a voxel and got no level set "
                    << "(their rows in the table have LevelSetVolume 0); use a smaller voxel.");
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkFragmentLevelSet::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
  os << indent << "RelativeVoxelSize: " << this->RelativeVoxelSize << "\n";
  os << indent << "HalfBandWidth: " << this->HalfBandWidth << "\n";
  os << indent << "Adaptivity: " << this->Adaptivity << "\n";
  os << indent << "Density: " << this->Density << "\n";
  os << indent << "MaxVoxels: " << this->MaxVoxels << "\n";
}
