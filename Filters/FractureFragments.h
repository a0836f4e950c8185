// What the fragment filters share: each fragment of a split tet grid (cell FragmentId) with
// its boundary triangles and measures, in the deformed configuration when the grid carries
// a point Displacement (x = X + u, X = ReferencePosition or the points).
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
struct Fragment
{
  vtkIdType Id = 0;                    // the FragmentId value
  std::vector<std::int64_t> Triangles; // boundary, ids into Points
  double Volume = 0.0;                 // deformed
  double Mass = 0.0;                   // density x material volume
  double Centroid[3] = { 0, 0, 0 };    // deformed, mass weighted
  double Bounds[6] = { 1e300, -1e300, 1e300, -1e300, 1e300, -1e300 };
  double Area = 0.0;
};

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
  std::map<vtkIdType, std::int64_t> index;
  std::vector<std::int64_t> fragmentOfTet(nt);
  for (vtkIdType c = 0; c < nt; ++c)
  {
    const vtkIdType id = static_cast<vtkIdType>(fragmentId->GetComponent(c, 0));
    auto it = index.emplace(id, static_cast<std::int64_t>(index.size())).first;
    fragmentOfTet[c] = it->second;
  }
  fragments.assign(index.size(), Fragment());
  for (const auto& [id, i] : index)
  {
    fragments[i].Id = id;
  }
  const std::vector<std::int64_t> tets = TetConnectivity(grid);
  auto sixVolume = [](const std::vector<double>& x, const std::int64_t* v)
  {
    double e[3][3];
    for (int k = 0; k < 3; ++k)
    {
      for (int i = 0; i < 3; ++i)
      {
        e[k][i] = x[3 * v[k + 1] + i] - x[3 * v[0] + i];
      }
    }
    return e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
      e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
      e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
  };
  for (vtkIdType c = 0; c < nt; ++c)
  {
    Fragment& f = fragments[fragmentOfTet[c]];
    const std::int64_t* v = &tets[4 * c];
    const double volume = sixVolume(points, v) / 6.0;
    const double mass =
      (cellDensity ? cellDensity->GetComponent(c, 0) : density) * sixVolume(material, v) / 6.0;
    f.Volume += volume;
    f.Mass += mass;
    for (int k = 0; k < 4; ++k)
    {
      const double* x = &points[3 * v[k]];
      for (int i = 0; i < 3; ++i)
      {
        f.Centroid[i] += 0.25 * mass * x[i];
        f.Bounds[2 * i] = std::min(f.Bounds[2 * i], x[i]);
        f.Bounds[2 * i + 1] = std::max(f.Bounds[2 * i + 1], x[i]);
      }
    }
  }
  std::vector<std::vector<std::int64_t>> boundaries = fracture::FragmentBoundaries(
    tets.data(), nt, fragmentOfTet.data(), static_cast<std::int64_t>(fragments.size()));
  for (std::size_t i = 0; i < fragments.size(); ++i)
  {
    Fragment& f = fragments[i];
    for (double& c : f.Centroid)
    {
      c /= f.Mass > 0.0 ? f.Mass : 1.0;
    }
    f.Triangles = std::move(boundaries[i]);
    for (std::size_t t = 0; t < f.Triangles.size(); t += 3)
    {
      const double* a = &points[3 * f.Triangles[t]];
      const double* b = &points[3 * f.Triangles[t + 1]];
      const double* c = &points[3 * f.Triangles[t + 2]];
      const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
      f.Area += 0.5 *
        std::sqrt(std::pow(u[1] * w[2] - u[2] * w[1], 2) + std::pow(u[2] * w[0] - u[0] * w[2], 2) +
          std::pow(u[0] * w[1] - u[1] * w[0], 2));
    }
  }
  return std::string();
}

// The voxel size of a fragment: absolute when given, else relative to its bounding diagonal.
inline double FragmentVoxelSize(const Fragment& f, double absolute, double relative)
{
  if (absolute > 0.0)
  {
    return absolute;
  }
  const double dx = f.Bounds[1] - f.Bounds[0], dy = f.Bounds[3] - f.Bounds[2],
               dz = f.Bounds[5] - f.Bounds[4];
  return relative * std::sqrt(dx * dx + dy * dy + dz * dz);
}

// Whether a fragment is too small for a level set at voxel size h (or has no surface).
inline bool TooSmall(const Fragment& f, double h)
{
  const double extent =
    std::max({ f.Bounds[1] - f.Bounds[0], f.Bounds[3] - f.Bounds[2], f.Bounds[5] - f.Bounds[4] });
  return f.Triangles.empty() || !(h > 0.0) || extent < h;
}
}

#endif
