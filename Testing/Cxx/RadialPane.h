// A round glass pane cracked along five radial half-planes from the impact, shared by the
// split and level-set image tests: the pane (polar hexahedra into tets, so that nodes lie on
// the planes) with every node of the half-planes tagged, and the split.
#ifndef RadialPane_h
#define RadialPane_h

#include "vtkFractureSplit.h"

#include "vtkCellType.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>

namespace fracture_test
{
const int PaneRays = 5;

// Returns the split filter (updated); `slab` receives the unsplit pane.
inline vtkSmartPointer<vtkFractureSplit> SplitRadialPane(vtkUnstructuredGrid* slab)
{
  const int rays = PaneRays;
  // A round glass pane 0.02 thick, radius 0.25, with a small hole where it was struck,
  // meshed in polar layout (hexahedra into tets) so that nodes lie on the crack planes.
  const int nr = 10, nt = 40, nz = 2;
  const double inner = 0.02, outer = 0.25, thickness = 0.02;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int k = 0; k <= nz; ++k)
  {
    for (int i = 0; i <= nr; ++i)
    {
      for (int j = 0; j < nt; ++j)
      {
        const double r = inner + (outer - inner) * i / nr, a = 2 * vtkMath::Pi() * j / nt;
        points->InsertNextPoint(r * std::cos(a), r * std::sin(a), thickness * k / nz);
      }
    }
  }
  auto id = [&](int i, int j, int k) { return vtkIdType(j % nt + nt * (i + (nr + 1) * k)); };
  vtkNew<vtkUnstructuredGrid> hexes;
  hexes->SetPoints(points);
  for (int k = 0; k < nz; ++k)
  {
    for (int i = 0; i < nr; ++i)
    {
      for (int j = 0; j < nt; ++j)
      {
        const vtkIdType v[8] = { id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
          id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1) };
        hexes->InsertNextCell(VTK_HEXAHEDRON, 8, v);
      }
    }
  }
  vtkNew<vtkDataSetTriangleFilter> tetrahedralize;
  tetrahedralize->SetInputData(hexes);
  tetrahedralize->Update();
  slab->ShallowCopy(tetrahedralize->GetOutput());

  // Every node on five half-planes from the axis fails, with the half-plane's normal.
  vtkNew<vtkUnsignedCharArray> candidate;
  candidate->SetName("FractureCandidate");
  vtkNew<vtkDoubleArray> normal;
  normal->SetName("FractureNormal");
  normal->SetNumberOfComponents(3);
  vtkNew<vtkDoubleArray> margin;
  margin->SetName("FractureMargin");
  for (vtkIdType p = 0; p < slab->GetNumberOfPoints(); ++p)
  {
    const double* x = slab->GetPoint(p);
    const double r = std::hypot(x[0], x[1]);
    double n[3] = { 0, 0, 0 };
    bool onRay = false;
    for (int k = 0; k < rays; ++k)
    {
      const double a = 2 * vtkMath::Pi() * (k + 0.25) / rays;
      const double along = x[0] * std::cos(a) + x[1] * std::sin(a);
      const double across = -x[0] * std::sin(a) + x[1] * std::cos(a);
      if (along > 0 && std::abs(across) < 1e-9)
      {
        onRay = true;
        n[0] = -std::sin(a);
        n[1] = std::cos(a);
      }
    }
    candidate->InsertNextValue(onRay ? 1 : 0);
    normal->InsertNextTuple(n);
    margin->InsertNextValue(1.0 - r); // the cracks run outward from the impact
  }
  slab->GetPointData()->AddArray(candidate);
  slab->GetPointData()->AddArray(normal);
  slab->GetPointData()->AddArray(margin);
  auto split = vtkSmartPointer<vtkFractureSplit>::New();
  split->SetInputData(slab);
  split->Update();
  return split;
}
}

#endif
