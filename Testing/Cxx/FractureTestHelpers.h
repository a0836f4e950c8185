// Small geometric measures the VTK-level tests share.
#ifndef FractureTestHelpers_h
#define FractureTestHelpers_h

#include "vtkCellArray.h"
#include "vtkCleanPolyData.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkMassProperties.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <iostream>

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
    vtkIdType npts;
    const vtkIdType* pts;
    grid->GetCellPoints(c, npts, pts);
    double x[4][3];
    for (int k = 0; k < 4; ++k)
    {
      grid->GetPoint(pts[k], x[k]);
    }
    const double v = SixVolume(x[0], x[1], x[2], x[3]) / 6.0;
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
