// vtkTetGenTetrahedralize's Repair on the defects of real-world surfaces, each made here on a
// unit cube of 12 triangles whose volume (1) and repair counts are known: a gap between faces,
// a hole, duplicated triangles, a flipped patch, a collapsed triangle. Each is refused without
// Repair (or, for the last two, meshed as it is) and meshed with it, every tet positive,
// the volume 1 to 1e-9, and RepairReport saying what changed. Two crossing cubes are an error
// that names the intersection without Repair, and their union (volume 1.875) with it.
#include "FractureTestHelpers.h"
#include "vtkTetGenTetrahedralize.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"
#include "vtkTriangleFilter.h"
#include "vtkUnstructuredGrid.h"

#include <array>
#include <cmath>
#include <iostream>
#include <vector>

using namespace fracture_test;

namespace
{
using Triangles = std::vector<std::array<vtkIdType, 3>>;

// The unit cube [0, 1]^3: 8 points, 12 outward triangles.
void Cube(std::vector<std::array<double, 3>>& points, Triangles& triangles, double shift = 0.0)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(shift, 1 + shift, shift, 1 + shift, shift, 1 + shift);
  vtkNew<vtkTriangleFilter> split;
  split->SetInputConnection(cube->GetOutputPort());
  split->Update();
  vtkPolyData* p = split->GetOutput();
  // vtkCubeSource writes each face's corners apart: merge them exactly here.
  std::vector<vtkIdType> merged(p->GetNumberOfPoints());
  for (vtkIdType i = 0; i < p->GetNumberOfPoints(); ++i)
  {
    std::array<double, 3> x;
    p->GetPoint(i, x.data());
    vtkIdType found = -1;
    for (std::size_t j = 0; j < points.size() && found < 0; ++j)
    {
      found = points[j] == x ? static_cast<vtkIdType>(j) : -1;
    }
    if (found < 0)
    {
      found = static_cast<vtkIdType>(points.size());
      points.push_back(x);
    }
    merged[i] = found;
  }
  vtkIdType n;
  const vtkIdType* ids;
  vtkCellArray* polys = p->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    triangles.push_back({ merged[ids[0]], merged[ids[1]], merged[ids[2]] });
  }
}

vtkSmartPointer<vtkPolyData> Surface(
  const std::vector<std::array<double, 3>>& points, const Triangles& triangles)
{
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (const auto& x : points)
  {
    pts->InsertNextPoint(x.data());
  }
  vtkNew<vtkCellArray> cells;
  for (const auto& t : triangles)
  {
    cells->InsertNextCell(3, t.data());
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(pts);
  surface->SetPolys(cells);
  return surface;
}

// Meshes `surface`; returns whether the request succeeded, and the report when it did.
bool Mesh(vtkPolyData* surface, bool repair, std::array<vtkIdType, 6>& report, std::string& errors,
  double& volume)
{
  vtkNew<vtkTetGenTetrahedralize> tetgen;
  vtkNew<vtkTest::ErrorObserver> observer;
  tetgen->AddObserver(vtkCommand::ErrorEvent, observer);
  tetgen->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  tetgen->AddObserver(vtkCommand::WarningEvent, observer);
  tetgen->SetInputData(surface);
  tetgen->SetRepair(repair);
  const bool ok = tetgen->GetExecutive()->Update() == 1;
  errors = observer->GetErrorMessage();
  report.fill(-1);
  volume = 0.0;
  if (ok)
  {
    const TetStatistics s = MeasureTets(tetgen->GetOutput());
    volume = s.MinVolume > 0.0 ? s.TotalVolume : -1.0;
    if (auto* r = vtkIdTypeArray::SafeDownCast(
          tetgen->GetOutput()->GetFieldData()->GetArray("RepairReport")))
    {
      for (int k = 0; k < 6; ++k)
      {
        report[k] = r->GetTypedComponent(0, k);
      }
    }
  }
  return ok;
}

bool Case(const char* name, vtkPolyData* surface, bool refusedWithout,
  const std::array<vtkIdType, 6>& expected)
{
  std::array<vtkIdType, 6> report;
  std::string errors;
  double volume;
  bool ok = true;
  const bool without = Mesh(surface, false, report, errors, volume);
  if (without == refusedWithout)
  {
    std::cerr << name << ": without Repair " << (without ? "meshed" : "refused") << "\n";
    ok = false;
  }
  if (!Mesh(surface, true, report, errors, volume))
  {
    std::cerr << name << ": with Repair refused: " << errors << "\n";
    return false;
  }
  std::cout << name << ": volume " << volume << ", report merged " << report[0] << " degenerate "
            << report[1] << " duplicates " << report[2] << " hole triangles " << report[3]
            << " flipped " << report[4] << " united " << report[5] << "\n";
  ok &= Check(std::abs(volume - 1.0) < 1e-9, "the repaired cube's tets fill volume 1");
  ok &= Check(report == expected, "the report counts what was changed");
  return ok;
}
}

int TestTetGenRepair(int, char*[])
{
  bool ok = true;
  // A gap: the top face's 4 corners copied and moved by 1e-8 (CAD exports leave such gaps).
  {
    std::vector<std::array<double, 3>> points;
    Triangles triangles;
    Cube(points, triangles);
    std::vector<vtkIdType> copy(points.size(), -1);
    for (auto& t : triangles)
    {
      const bool top = points[t[0]][2] == 1 && points[t[1]][2] == 1 && points[t[2]][2] == 1;
      for (vtkIdType& v : t)
      {
        if (top)
        {
          if (copy[v] < 0)
          {
            copy[v] = static_cast<vtkIdType>(points.size());
            auto x = points[v];
            x[0] += 1e-8;
            points.push_back(x);
          }
          v = copy[v];
        }
      }
    }
    ok &= Case("gap", Surface(points, triangles), true, { 4, 0, 0, 0, 0, 0 });
  }
  // A hole: one triangle missing (vtkFillHolesFilter's patch comes inward: flipped too).
  {
    std::vector<std::array<double, 3>> points;
    Triangles triangles;
    Cube(points, triangles);
    triangles.pop_back();
    ok &= Case("hole", Surface(points, triangles), true, { 0, 0, 0, 1, 1, 0 });
  }
  // Duplicates: two triangles written twice (the second copy reversed).
  {
    std::vector<std::array<double, 3>> points;
    Triangles triangles;
    Cube(points, triangles);
    triangles.push_back(triangles[0]);
    triangles.push_back({ triangles[1][2], triangles[1][1], triangles[1][0] });
    ok &= Case("duplicates", Surface(points, triangles), true, { 0, 0, 2, 0, 0, 0 });
  }
  // A flipped patch: one face's two triangles inward. TetGen meshes it as it is; Repair turns
  // them outward.
  {
    std::vector<std::array<double, 3>> points;
    Triangles triangles;
    Cube(points, triangles);
    for (int k : { 0, 1 })
    {
      std::swap(triangles[k][1], triangles[k][2]);
    }
    ok &= Case("flipped patch", Surface(points, triangles), false, { 0, 0, 0, 0, 2, 0 });
  }
  // A collapsed triangle: a face's triangle split at a copy of its corner 1e-9 away. TetGen
  // meshes it as it is (into needles at that corner); Repair merges the copy, which
  // collapses two triangles.
  {
    std::vector<std::array<double, 3>> points;
    Triangles triangles;
    Cube(points, triangles);
    auto t = triangles[0];
    auto near = points[t[2]];
    near[1] += 1e-9;
    points.push_back(near);
    const vtkIdType extra = static_cast<vtkIdType>(points.size()) - 1;
    // Split triangle 0 at the near copy of its third corner: (a, b, near) and (b, c, near) are
    // a sliver and the rest of the triangle, (near, c, a) keeps the face closed.
    triangles[0] = { t[0], t[1], extra };
    triangles.push_back({ t[1], t[2], extra });
    triangles.push_back({ extra, t[2], t[0] });
    ok &= Case("collapsed triangle", Surface(points, triangles), false, { 1, 2, 0, 0, 0, 0 });
  }
  // Two crossing cubes, [0, 1]^3 and [0.5, 1.5]^3: refused without Repair (the error names the
  // intersection); with it, their union, of volume 1 + 1 - 0.5^3 = 1.875.
  {
    std::vector<std::array<double, 3>> points;
    Triangles triangles;
    Cube(points, triangles);
    const vtkIdType offset = static_cast<vtkIdType>(points.size());
    std::vector<std::array<double, 3>> other;
    Triangles otherTriangles;
    Cube(other, otherTriangles, 0.5);
    points.insert(points.end(), other.begin(), other.end());
    for (auto t : otherTriangles)
    {
      triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
    }
    vtkSmartPointer<vtkPolyData> crossing = Surface(points, triangles);
    std::array<vtkIdType, 6> report;
    std::string errors;
    double volume;
    ok &= Check(!Mesh(crossing, false, report, errors, volume), "crossing shells are refused");
    ok &= Check(
      errors.find("intersects itself") != std::string::npos, "the error names the intersection");
    ok &= Check(Mesh(crossing, true, report, errors, volume), "Repair meshes their union");
    std::cout << "crossing cubes: volume " << volume << ", united " << report[5] << "\n";
    ok &= Check(std::abs(volume - 1.875) < 1e-9, "the union's tets fill 1.875");
    ok &= Check(report[5] == 1, "one pair of shells united");
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
