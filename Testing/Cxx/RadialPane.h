// A round glass pane cracked along five radial half-planes from the impact, shared by the
// split and level-set image tests: the pane (polar hexahedra into tets, so that nodes lie on
// the planes) with every node of the half-planes tagged, and the split.
#ifndef RadialPane_h
#define RadialPane_h

#include "FractureTestHelpers.h"
#include "vtkFractureSplit.h"

#include "vtkCellData.h"
#include "vtkPolyData.h"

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
#include <iostream>
#include <set>

namespace fracture_test
{
const int PaneRays = 5;
// The pane's hole radius, radius and thickness.
const double PaneInner = 0.02, PaneOuter = 0.25, PaneThickness = 0.02;
// The angle of ray k (on a mesh line: 40 sectors, rays every 8 from sector 2).
inline double PaneRayAngle(int k)
{
  return 2 * vtkMath::Pi() * (k + 0.25) / PaneRays;
}

// Returns the split filter (updated); `slab` receives the unsplit pane.
inline vtkSmartPointer<vtkFractureSplit> SplitRadialPane(vtkUnstructuredGrid* slab)
{
  const int rays = PaneRays;
  // A round glass pane 0.02 thick, radius 0.25, with a small hole where it was struck,
  // meshed in polar layout (hexahedra into tets) so that nodes lie on the crack planes.
  const int nr = 10, nt = 40, nz = 2;
  const double inner = PaneInner, outer = PaneOuter, thickness = PaneThickness;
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
      const double a = PaneRayAngle(k);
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

// What the split pane's pictures show, in numbers. The rays lie on mesh lines, so the five
// fragments are wedges of 8 of the 40 sectors each: a fifth of the pane's `volume` each,
// their centroids on the bisectors of consecutive rays, fragment k between rays k - 1 and k
// (which colour each wedge gets), ids 0..4 (the colour map's range). The cracks: five
// sheets (CrackId), each a (outer - inner) x thickness rectangle, both sides in the surface.
inline bool CheckRadialFragments(vtkUnstructuredGrid* pieces, vtkPolyData* cracks, double volume)
{
  const Fragments parts = MeasureFragments(pieces, PaneRays);
  bool ok = Check(parts.IdsValid, "fragment ids in 0..4");
  for (int k = 0; k < PaneRays; ++k)
  {
    const double* c = parts.Centroid[k].data();
    double angle = std::atan2(c[1], c[0]) - (PaneRayAngle(k) - vtkMath::Pi() / PaneRays);
    angle = std::remainder(angle, 2 * vtkMath::Pi());
    std::cout << "fragment " << k << ": volume " << parts.Volume[k]
              << " (pane / 5 = " << volume / PaneRays << "), centroid "
              << vtkMath::DegreesFromRadians(angle) << " deg off the bisector of rays "
              << (k + PaneRays - 1) % PaneRays << " and " << k << "\n";
    ok &= Near("fragment volume", parts.Volume[k], volume / PaneRays, 1e-9);
    ok &= Check(std::abs(angle) < 1e-6, "the fragment's centroid on its rays' bisector");
  }
  const double area = TriangleArea(cracks);
  const double expected = 2 * PaneRays * (PaneOuter - PaneInner) * PaneThickness;
  std::set<vtkIdType> sheets;
  vtkDataArray* crackId = cracks->GetCellData()->GetArray("CrackId");
  for (vtkIdType f = 0; crackId && f < crackId->GetNumberOfTuples(); ++f)
  {
    sheets.insert(static_cast<vtkIdType>(crackId->GetTuple1(f)));
  }
  std::cout << "cracks: " << cracks->GetNumberOfCells() << " faces in " << sheets.size()
            << " sheets, area " << area << " (both sides; by hand " << expected << ")\n";
  ok &= Near("crack area", area, expected, 1e-9);
  ok &= Check(sheets.size() == static_cast<std::size_t>(PaneRays), "one crack sheet per ray");
  return ok;
}
}

#endif
