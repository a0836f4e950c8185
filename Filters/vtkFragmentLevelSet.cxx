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

namespace
{
// About how many narrow-band voxels the fragments' level sets need.
double NarrowBandVoxels(const std::vector<fracture_vtk::Fragment>& fragments, double voxelSize,
  double relativeVoxelSize, double halfBandWidth)
{
  double voxels = 0.0;
  for (const auto& f : fragments)
  {
    const double h = fracture_vtk::FragmentVoxelSize(f, voxelSize, relativeVoxelSize);
    if (!fracture_vtk::TooSmall(f, h))
    {
      voxels += fracture::EstimateNarrowBandVoxels(f.Area, h, halfBandWidth);
    }
  }
  return voxels;
}

// Output 1: one row per fragment.
struct FragmentTable
{
  vtkNew<vtkIdTypeArray> Ids;
  vtkNew<vtkDoubleArray> Volume, LevelSetVolume, Mass, Centroid, Bounds, VoxelSize;

  FragmentTable()
  {
    this->Ids->SetName("FragmentId");
    this->Volume->SetName("Volume");
    this->LevelSetVolume->SetName("LevelSetVolume");
    this->Mass->SetName("Mass");
    this->Centroid->SetName("Centroid");
    this->Centroid->SetNumberOfComponents(3);
    this->Bounds->SetName("Bounds");
    this->Bounds->SetNumberOfComponents(6);
    this->VoxelSize->SetName("VoxelSize");
  }
  void Add(const fracture_vtk::Fragment& f, double levelSetVolume, double voxelSize)
  {
    this->Ids->InsertNextValue(f.Id);
    this->Volume->InsertNextValue(f.Volume);
    this->LevelSetVolume->InsertNextValue(levelSetVolume);
    this->Mass->InsertNextValue(f.Mass);
    this->Centroid->InsertNextTuple(f.Centroid);
    this->Bounds->InsertNextTuple(f.Bounds);
    this->VoxelSize->InsertNextValue(voxelSize);
  }
  void AddTo(vtkTable* table)
  {
    table->AddColumn(this->Ids);
    for (vtkDoubleArray* column : { this->Volume.Get(), this->LevelSetVolume.Get(),
           this->Mass.Get(), this->Centroid.Get(), this->Bounds.Get(), this->VoxelSize.Get() })
    {
      table->AddColumn(column);
    }
  }
};

// Output 0: the level set's zero surface appended, its triangles tagged with the fragment.
void AppendSurface(const openvdb::FloatGrid& grid, double adaptivity, vtkIdType fragment,
  vtkPoints* points, vtkCellArray* triangles, vtkIdTypeArray* fragmentOfTriangle)
{
  std::vector<double> sp;
  std::vector<std::int64_t> st;
  fracture::LevelSetSurface(grid, adaptivity, sp, st);
  const vtkIdType offset = points->GetNumberOfPoints();
  for (std::size_t p = 0; p < sp.size(); p += 3)
  {
    points->InsertNextPoint(&sp[p]);
  }
  for (std::size_t t = 0; t < st.size(); t += 3)
  {
    triangles->InsertNextCell({ offset + st[t], offset + st[t + 1], offset + st[t + 2] });
    fragmentOfTriangle->InsertNextValue(fragment);
  }
}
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
  const vtkSmartPointer<vtkDataSet> gathered =
    fracture_vtk::GatherOnFirstProcess(input, outputVector);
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
  const std::string problem =
    fracture_vtk::ExtractFragments(input, this->Density, points, fragments);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return 0;
  }
  // Refuse a voxel size that needs too much memory before any grid exists.
  const double voxels =
    NarrowBandVoxels(fragments, this->VoxelSize, this->RelativeVoxelSize, this->HalfBandWidth);
  if (voxels > this->MaxVoxels)
  {
    vtkErrorMacro("The voxel size needs about " << voxels << " narrow-band voxels, more than "
                                                << "MaxVoxels (" << this->MaxVoxels
                                                << "); use a larger voxel size.");
    return 0;
  }

  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkIdTypeArray> surfaceFragment;
  surfaceFragment->SetName("FragmentId");
  FragmentTable rows;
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
      AppendSurface(*grid, this->Adaptivity, f.Id, outPoints, triangles, surfaceFragment);
    }
    rows.Add(f, lsVolume, h);
    this->UpdateProgress(static_cast<double>(i + 1) / fragments.size());
    if (this->GetAbortExecute())
    {
      return 0;
    }
  }
  surfaces->SetPoints(outPoints);
  surfaces->SetPolys(triangles);
  surfaces->GetCellData()->AddArray(surfaceFragment);
  rows.AddTo(table);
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
