// Small geometric measures the VTK-level tests share.
#ifndef FractureTestHelpers_h
#define FractureTestHelpers_h

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkDataArray.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkMassProperties.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <vector>

namespace fracture_test
{
// 6 x signed volume of tet (a, b, c, d): positive in VTK's order.
inline double SixVolume(const double a[3], const double b[3], const double c[3], const double d[3])
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double w[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
    u[2] * (v[0] * w[1] - v[1] * w[0]);
}

// The corners of tet c, and its signed volume.
inline double TetCorners(vtkUnstructuredGrid* grid, vtkIdType c, double x[4][3])
{
  vtkIdType npts;
  const vtkIdType* pts;
  grid->GetCellPoints(c, npts, pts);
  for (int k = 0; k < 4; ++k)
  {
    grid->GetPoint(pts[k], x[k]);
  }
  return SixVolume(x[0], x[1], x[2], x[3]) / 6.0;
}

struct TetStatistics
{
  vtkIdType NonTets = 0;
  double MinVolume = 0.0;
  double MaxVolume = 0.0;
  double TotalVolume = 0.0;
};

inline TetStatistics MeasureTets(vtkUnstructuredGrid* grid)
{
  TetStatistics s;
  s.MinVolume = grid->GetNumberOfCells() ? 1e300 : 0.0;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (grid->GetCellType(c) != VTK_TETRA)
    {
      ++s.NonTets;
      continue;
    }
    double x[4][3];
    const double v = TetCorners(grid, c, x);
    s.MinVolume = std::min(s.MinVolume, v);
    s.MaxVolume = std::max(s.MaxVolume, v);
    s.TotalVolume += v;
  }
  return s;
}

// Area of a surface (triangulated first) or of a volume mesh's boundary.
inline double SurfaceArea(vtkDataObject* data)
{
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(data);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(surface->GetOutputPort());
  vtkNew<vtkMassProperties> mass;
  mass->SetInputConnection(triangles->GetOutputPort());
  mass->Update();
  return mass->GetSurfaceArea();
}

inline double EnclosedVolume(vtkPolyData* surface)
{
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputData(surface);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(clean->GetOutputPort());
  vtkNew<vtkMassProperties> mass;
  mass->SetInputConnection(triangles->GetOutputPort());
  mass->Update();
  return mass->GetVolume();
}

// Per cell `FragmentId` of a tet mesh: each fragment's volume and volume centroid.
struct Fragments
{
  std::vector<double> Volume;
  std::vector<std::array<double, 3>> Centroid;
  bool IdsValid = true; // every id in [0, count), count = the largest id + 1
};

inline Fragments MeasureFragments(vtkUnstructuredGrid* grid, vtkIdType count)
{
  Fragments f;
  f.Volume.assign(count, 0.0);
  f.Centroid.assign(count, { 0.0, 0.0, 0.0 });
  vtkDataArray* ids = grid->GetCellData()->GetArray("FragmentId");
  if (!ids)
  {
    f.IdsValid = false;
    return f;
  }
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    const double id = ids->GetTuple1(c);
    if (id < 0 || id >= count || id != std::floor(id))
    {
      f.IdsValid = false;
      continue;
    }
    double x[4][3];
    const double v = TetCorners(grid, c, x);
    const auto k = static_cast<std::size_t>(id);
    f.Volume[k] += v;
    for (int i = 0; i < 3; ++i)
    {
      f.Centroid[k][i] += v * (x[0][i] + x[1][i] + x[2][i] + x[3][i]) / 4.0;
    }
  }
  for (vtkIdType k = 0; k < count; ++k)
  {
    for (int i = 0; i < 3 && f.Volume[k] > 0; ++i)
    {
      f.Centroid[k][i] /= f.Volume[k];
    }
  }
  return f;
}

// The summed area of a surface's triangles (other polygons: fan-triangulated), each counted
// as given: the crack surfaces hold both sides.
inline double TriangleArea(vtkPolyData* surface)
{
  double area = 0.0;
  vtkCellArray* polys = surface->GetPolys();
  vtkIdType npts;
  const vtkIdType* pts;
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    double a[3], b[3], c[3];
    surface->GetPoint(pts[0], a);
    for (vtkIdType k = 1; k + 1 < npts; ++k)
    {
      surface->GetPoint(pts[k], b);
      surface->GetPoint(pts[k + 1], c);
      const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
      area += 0.5 *
        std::sqrt(std::pow(u[1] * v[2] - u[2] * v[1], 2) + std::pow(u[2] * v[0] - u[0] * v[2], 2) +
          std::pow(u[0] * v[1] - u[1] * v[0], 2));
    }
  }
  return area;
}

inline bool Near(const char* what, double got, double expected, double relative)
{
  const bool ok = std::abs(got - expected) <= relative * std::abs(expected);
  if (!ok)
  {
    std::cerr << "ERROR: " << what << " = " << got << ", expected " << expected
              << " (relative tolerance " << relative << ")\n";
  }
  return ok;
}

inline bool Check(bool condition, const char* what)
{
  if (!condition)
  {
    std::cerr << "ERROR: check failed: " << what << "\n";
  }
  return condition;
}
}

#endif
