// What the fragment filters share: a split tet grid's arrays (cell FragmentId, Density,
// point ReferencePosition, Displacement) into the kernel's fragments, each with its boundary
// triangles and measures (fracture::MeasureFragments), in the deformed configuration when
// the grid carries a point Displacement (x = X + u, X = ReferencePosition or the points).
#ifndef FractureFragments_h
#define FractureFragments_h

#include "FractureMeshAccess.h"
#include "FragmentLevelSet.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace fracture_vtk
{
using fracture::Fragment;
using fracture::FragmentVoxelSize;
using fracture::TooSmall;

// Fills points (deformed xyz) and the fragments; returns an error message or "".
inline std::string ExtractFragments(vtkUnstructuredGrid* grid, double density,
  std::vector<double>& points, std::vector<Fragment>& fragments)
{
  if (!grid || grid->GetNumberOfCells() == 0)
  {
    return "The input has no cells: give the split tet grid (vtkFractureSplit's output).";
  }
  const std::string nonTets = NonTetMessage(grid);
  if (!nonTets.empty())
  {
    return nonTets;
  }
  vtkDataArray* fragmentId = grid->GetCellData()->GetArray("FragmentId");
  if (!fragmentId)
  {
    return "The input has no cell array FragmentId: run vtkFractureSplit (or the "
           "simulation) first, or add one.";
  }
  const vtkIdType np = grid->GetNumberOfPoints(), nt = grid->GetNumberOfCells();
  vtkPointData* pd = grid->GetPointData();
  vtkDataArray* reference = pd->GetArray("ReferencePosition");
  vtkDataArray* displacement = pd->GetArray("Displacement");
  if (reference && reference->GetNumberOfComponents() != 3)
  {
    reference = nullptr;
  }
  if (displacement && displacement->GetNumberOfComponents() != 3)
  {
    displacement = nullptr;
  }
  std::vector<double> material(3 * np);
  points.assign(3 * np, 0.0);
  for (vtkIdType p = 0; p < np; ++p)
  {
    double x[3];
    grid->GetPoint(p, x);
    double* X = &material[3 * p];
    if (reference)
    {
      reference->GetTuple(p, X);
    }
    else
    {
      std::copy(x, x + 3, X);
    }
    if (displacement)
    {
      const double* u = displacement->GetTuple3(p);
      for (int i = 0; i < 3; ++i)
      {
        points[3 * p + i] = X[i] + u[i];
      }
    }
    else
    {
      std::copy(x, x + 3, &points[3 * p]);
    }
    for (int i = 0; i < 3; ++i)
    {
      if (!std::isfinite(points[3 * p + i]))
      {
        return "Point " + std::to_string(p) +
          " has a NaN or infinite position (points, ReferencePosition or Displacement); fix "
          "the input before voxelising it.";
      }
    }
  }
  vtkDataArray* cellDensity = grid->GetCellData()->GetArray("Density");
  std::vector<double> tetDensity;
  if (cellDensity)
  {
    tetDensity.resize(nt);
    for (vtkIdType c = 0; c < nt; ++c)
    {
      tetDensity[c] = cellDensity->GetComponent(c, 0);
    }
  }
  // FragmentId values in increasing order as 0 .. n-1.
  std::map<vtkIdType, std::int64_t> index;
  std::vector<std::int64_t> fragmentOfTet(nt);
  for (vtkIdType c = 0; c < nt; ++c)
  {
    const vtkIdType id = static_cast<vtkIdType>(fragmentId->GetComponent(c, 0));
    auto it = index.emplace(id, static_cast<std::int64_t>(index.size())).first;
    fragmentOfTet[c] = it->second;
  }
  const std::vector<std::int64_t> tets = TetConnectivity(grid);
  fragments = fracture::MeasureFragments(points.data(), material.data(), tets.data(), nt,
    fragmentOfTet.data(), static_cast<std::int64_t>(index.size()),
    cellDensity ? tetDensity.data() : nullptr, density);
  for (const auto& [id, i] : index)
  {
    fragments[i].Id = id;
  }
  return std::string();
}
}

#endif
