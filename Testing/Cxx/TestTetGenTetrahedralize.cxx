// vtkTetGenTetrahedralize on shapes whose volume and area are known independently:
// every tet positive, volume and boundary area equal to the input's, quality switches work,
// input points and their data kept, holes and regions.
#include "FractureTestHelpers.h"
#include "vtkTetGenTetrahedralize.h"

#include "vtkAppendPolyData.h"
#include "vtkCellData.h"
#include "vtkCubeSource.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMeshQuality.h"
#include "vtkPointData.h"
#include "vtkReverseSense.h"
#include "vtkSphereSource.h"

#include <set>

using namespace fracture_test;

namespace
{
vtkSmartPointer<vtkPolyData> Sphere(double radius, int resolution)
{
  vtkNew<vtkSphereSource> s;
  s->SetRadius(radius);
  s->SetThetaResolution(resolution);
  s->SetPhiResolution(resolution);
  s->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  s->Update();
  return s->GetOutput();
}

vtkSmartPointer<vtkPolyData> Cube(double x, double y, double z, double side)
{
  vtkNew<vtkCubeSource> c; // 24 points: the filter must merge the faces' copies
  c->SetBounds(x, x + side, y, y + side, z, z + side);
  c->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  c->Update();
  return c->GetOutput();
}

double MinDihedralAngle(vtkUnstructuredGrid* grid)
{
  vtkNew<vtkMeshQuality> quality;
  quality->SetInputData(grid);
  quality->SetTetQualityMeasureToMinAngle();
  quality->Update();
  double range[2];
  vtkDataSet::SafeDownCast(quality->GetOutput())
    ->GetCellData()
    ->GetArray("Quality")
    ->GetRange(range);
  return range[0];
}

// The largest dihedral angle of any tet (degrees), from the faces' outward normals.
double MaxDihedralAngle(vtkUnstructuredGrid* grid)
{
  double largest = 0.0;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    const vtkIdType* ids;
    vtkIdType n;
    grid->GetCellPoints(c, n, ids);
    double p[4][3];
    for (int k = 0; k < 4; ++k)
    {
      grid->GetPoint(ids[k], p[k]);
    }
    double normal[4][3]; // outward normal of the face opposite vertex k
    for (int k = 0; k < 4; ++k)
    {
      const double* a = p[(k + 1) % 4];
      const double* b = p[(k + 2) % 4];
      const double* d = p[(k + 3) % 4];
      double u[3], v[3], w[3];
      vtkMath::Subtract(b, a, u);
      vtkMath::Subtract(d, a, v);
      vtkMath::Cross(u, v, normal[k]);
      vtkMath::Subtract(p[k], a, w);
      if (vtkMath::Dot(normal[k], w) > 0.0)
      {
        vtkMath::MultiplyScalar(normal[k], -1.0);
      }
      vtkMath::Normalize(normal[k]);
    }
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        const double cosine = std::max(-1.0, std::min(1.0, vtkMath::Dot(normal[i], normal[j])));
        largest = std::max(largest, 180.0 - vtkMath::DegreesFromRadians(std::acos(cosine)));
      }
    }
  }
  return largest;
}

// Volume and boundary area of the mesh equal those of the surface; all tets positive.
bool CheckMeshOfSurface(const char* name, vtkPolyData* surface, vtkTetGenTetrahedralize* tetgen)
{
  tetgen->SetInputData(surface);
  if (!Check(tetgen->GetExecutive()->Update() == 1, "the filter succeeds"))
  {
    return false;
  }
  vtkUnstructuredGrid* grid = tetgen->GetOutput();
  const TetStatistics s = MeasureTets(grid);
  std::cout << name << ": " << grid->GetNumberOfPoints() << " points, " << grid->GetNumberOfCells()
            << " tets, min volume " << s.MinVolume << "\n";
  bool ok = Check(grid->GetNumberOfCells() > 0, "tets were made");
  ok &= Check(s.NonTets == 0, "only tets");
  ok &= Check(s.MinVolume > 0.0, "every tet has positive volume in VTK order");
  ok &= Near("tet volume / enclosed volume", s.TotalVolume, EnclosedVolume(surface), 1e-9);
  ok &= Near("boundary area / input area", SurfaceArea(grid), SurfaceArea(surface), 1e-9);
  return ok;
}
}

int TestTetGenTetrahedralize(int, char*[])
{
  bool ok = true;
  vtkNew<vtkTetGenTetrahedralize> tetgen;

  // Cube and sphere with the default parameters, then a volume bound.
  ok &= CheckMeshOfSurface("cube", Cube(0, 0, 0, 2.0), tetgen);
  ok &= Near("cube volume", MeasureTets(tetgen->GetOutput()).TotalVolume, 8.0, 1e-12);
  vtkSmartPointer<vtkPolyData> sphere = Sphere(0.5, 24);
  ok &= CheckMeshOfSurface("sphere", sphere, tetgen);
  tetgen->SetRelativeMaxVolume(1e-3);
  ok &= CheckMeshOfSurface("sphere, relative volume bound", sphere, tetgen);
  const TetStatistics bounded = MeasureTets(tetgen->GetOutput());
  ok &= Check(bounded.MaxVolume <= 1e-3 * bounded.TotalVolume * (1 + 1e-9),
    "RelativeMaxVolume bounds every tet");
  ok &= Check(tetgen->GetOutput()->GetNumberOfCells() >= 1000, "at least 1000 tets");
  // The same relative bound in another unit (millimetres) gives the same mesh size.
  const vtkIdType tetsInMetres = tetgen->GetOutput()->GetNumberOfCells();
  ok &= CheckMeshOfSurface("sphere in mm", Sphere(500.0, 24), tetgen);
  // TetGen's tolerances are not exactly scale free: allow 2 % difference.
  ok &= Near("tets in mm / tets in m", tetgen->GetOutput()->GetNumberOfCells(), tetsInMetres, 0.02);
  tetgen->SetRelativeMaxVolume(0.0);

  // Quality: without refinement the minimum dihedral angle is poor; q/15 raises it.
  tetgen->SetRadiusEdgeRatio(0.0);
  ok &= CheckMeshOfSurface("sphere, no quality", sphere, tetgen);
  const double rawAngle = MinDihedralAngle(tetgen->GetOutput());
  tetgen->SetRadiusEdgeRatio(1.5);
  tetgen->SetMinDihedralAngle(15.0);
  ok &= CheckMeshOfSurface("sphere, q1.5/15", sphere, tetgen);
  const double qualityAngle = MinDihedralAngle(tetgen->GetOutput());
  std::cout << "min dihedral angle: " << rawAngle << " -> " << qualityAngle << " degrees\n";
  ok &= Check(qualityAngle > rawAngle + 1.0, "quality switches raise the minimum dihedral angle");

  // Optimisation: aiming the flips and smoothing below 120 degrees removes the flattest tets.
  tetgen->SetOptimizationLevel(0);
  ok &= CheckMeshOfSurface("sphere, q1.5/15, no optimisation", sphere, tetgen);
  const double unoptimised = MaxDihedralAngle(tetgen->GetOutput());
  tetgen->SetOptimizationLevel(9);
  tetgen->SetMaxDihedralAngle(120.0);
  ok &= Check(tetgen->GetEffectiveSwitches(1.0, false).find("O9o/120") != std::string::npos,
    "optimisation switches O9o/120");
  ok &= CheckMeshOfSurface("sphere, q1.5/15, O9o/120", sphere, tetgen);
  const double optimised = MaxDihedralAngle(tetgen->GetOutput());
  std::cout << "max dihedral angle: " << unoptimised << " -> " << optimised << " degrees\n";
  ok &= Check(optimised < unoptimised - 5.0, "optimisation lowers the maximum dihedral angle");
  tetgen->SetOptimizationLevel(2);
  tetgen->SetMaxDihedralAngle(0.0);
  tetgen->SetRadiusEdgeRatio(2.0);
  tetgen->SetMinDihedralAngle(0.0);

  // Input points stay first and in order, with their data; the rest get zero.
  vtkNew<vtkDoubleArray> height;
  height->SetName("Height");
  for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); ++i)
  {
    height->InsertNextValue(1.0 + sphere->GetPoint(i)[2]);
  }
  sphere->GetPointData()->AddArray(height);
  tetgen->SetInputData(sphere);
  tetgen->SetRelativeMaxVolume(1e-3);
  tetgen->Update();
  vtkUnstructuredGrid* grid = tetgen->GetOutput();
  vtkDataArray* outHeight = grid->GetPointData()->GetArray("Height");
  ok &= Check(outHeight != nullptr, "point data passes through");
  if (outHeight)
  {
    double worst = 0.0;
    for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        worst = std::max(worst, std::abs(grid->GetPoint(i)[k] - sphere->GetPoint(i)[k]));
      }
      worst = std::max(worst, std::abs(outHeight->GetTuple1(i) - height->GetValue(i)));
    }
    ok &= Check(worst == 0.0, "input points and their data come first, in order");
    ok &= Check(grid->GetNumberOfPoints() > sphere->GetNumberOfPoints(), "Steiner points added");
    ok &=
      Check(outHeight->GetTuple1(grid->GetNumberOfPoints() - 1) == 0.0, "added points get zero");
  }
  tetgen->SetRelativeMaxVolume(0.0);

  // PreserveSurface keeps exactly the input triangles as the boundary.
  tetgen->SetPreserveSurface(true);
  ok &= CheckMeshOfSurface("sphere, preserved surface", sphere, tetgen);
  {
    vtkNew<vtkDataSetSurfaceFilter> boundary;
    boundary->SetInputData(tetgen->GetOutput());
    boundary->Update();
    ok &= Check(boundary->GetOutput()->GetNumberOfCells() == sphere->GetNumberOfPolys(),
      "PreserveSurface: boundary triangles are the input triangles");
  }
  tetgen->SetPreserveSurface(false);

  // Raw switches replace the parameters.
  tetgen->SetSwitches("pq1.414a0.001");
  ok &= CheckMeshOfSurface("sphere, raw switches", sphere, tetgen);
  ok &= Check(MeasureTets(tetgen->GetOutput()).MaxVolume <= 0.001 * (1 + 1e-9),
    "the raw `a` switch bounds the volume");
  tetgen->SetSwitches(nullptr);

  // A hole: a sphere inside a sphere (the inner one oriented either way).
  for (bool reverse : { false, true })
  {
    vtkNew<vtkAppendPolyData> append;
    append->AddInputData(Sphere(1.0, 24));
    vtkNew<vtkReverseSense> flip;
    flip->SetInputData(Sphere(0.5, 16));
    flip->SetReverseCells(reverse);
    flip->Update();
    append->AddInputData(flip->GetOutput());
    append->Update();
    tetgen->SetInputData(append->GetOutput());
    ok &= Check(tetgen->GetExecutive()->Update() == 1, "hollow sphere succeeds");
    const double expected = EnclosedVolume(Sphere(1.0, 24)) - EnclosedVolume(Sphere(0.5, 16));
    ok &=
      Near("hollow sphere volume", MeasureTets(tetgen->GetOutput()).TotalVolume, expected, 1e-9);
    ok &= Check(tetgen->GetOutput()->GetCellData()->GetArray("RegionId")->GetRange()[1] == 0,
      "a hollow sphere is one region");
  }

  // Two disjoint cubes: two regions, each of its cube's volume.
  {
    vtkNew<vtkAppendPolyData> append;
    append->AddInputData(Cube(0, 0, 0, 1.0));
    append->AddInputData(Cube(3, 0, 0, 2.0));
    append->Update();
    tetgen->SetInputData(append->GetOutput());
    ok &= Check(tetgen->GetExecutive()->Update() == 1, "two cubes succeed");
    vtkUnstructuredGrid* two = tetgen->GetOutput();
    vtkDataArray* region = two->GetCellData()->GetArray("RegionId");
    double volume[2] = { 0, 0 };
    for (vtkIdType c = 0; c < two->GetNumberOfCells(); ++c)
    {
      double x[4][3];
      const double v = fracture_test::TetCorners(two, c, x);
      const int r = static_cast<int>(region->GetTuple1(c));
      if (r == 0 || r == 1)
      {
        volume[r] += v;
      }
      else
      {
        ok = Check(false, "RegionId is 0 or 1");
        break;
      }
    }
    ok &= Near("region 0 volume", volume[0], 1.0, 1e-12);
    ok &= Near("region 1 volume", volume[1], 8.0, 1e-12);
  }

  // Any dataset with a closed outer surface: a block of 2 x 3 x 4 voxels.
  {
    vtkNew<vtkImageData> block;
    block->SetDimensions(3, 4, 5);
    block->SetSpacing(0.5, 0.5, 0.5);
    tetgen->SetInputData(block);
    ok &= Check(tetgen->GetExecutive()->Update() == 1, "image data input succeeds");
    ok &=
      Near("block volume", MeasureTets(tetgen->GetOutput()).TotalVolume, 1.0 * 1.5 * 2.0, 1e-12);
  }

  // A graded mesh: MeshSize asks for edges of 0.1 in the upper half of a unit sphere and 0.4
  // in the lower half (the surface triangles are about 0.26 long).
  {
    vtkSmartPointer<vtkPolyData> sphere = Sphere(1.0, 24);
    vtkNew<vtkDoubleArray> size;
    size->SetName("MeshSize");
    for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); ++i)
    {
      size->InsertNextValue(sphere->GetPoint(i)[2] > 0.0 ? 0.1 : 0.4);
    }
    sphere->GetPointData()->AddArray(size);
    tetgen->SetInputData(sphere);
    ok &= CheckMeshOfSurface("sphere, graded by MeshSize", sphere, tetgen);
    ok &= Check(tetgen->GetEffectiveSwitches(1.0, false, true).find('m') != std::string::npos,
      "a mesh size array adds TetGen's m");
    // The mean edge of the tets wholly above z = 0.3 and wholly below z = -0.3.
    vtkUnstructuredGrid* grid = tetgen->GetOutput();
    double sum[2] = { 0.0, 0.0 };
    int count[2] = { 0, 0 };
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
    {
      double x[4][3];
      TetCorners(grid, c, x);
      double lowest = 1.0, highest = -1.0, edges = 0.0;
      for (int i = 0; i < 4; ++i)
      {
        lowest = std::min(lowest, x[i][2]);
        highest = std::max(highest, x[i][2]);
        for (int j = i + 1; j < 4; ++j)
        {
          edges += std::sqrt(vtkMath::Distance2BetweenPoints(x[i], x[j])) / 6.0;
        }
      }
      const int half = lowest > 0.3 ? 0 : highest < -0.3 ? 1 : -1;
      if (half >= 0)
      {
        sum[half] += edges;
        ++count[half];
      }
    }
    const double fine = sum[0] / std::max(1, count[0]), coarse = sum[1] / std::max(1, count[1]);
    std::cout << "graded sphere: mean edge " << fine << " above, " << coarse << " below ("
              << count[0] << " and " << count[1] << " tets)\n";
    ok &= Check(fine < 0.15, "the fine half's edges are near the asked 0.1");
    ok &= Check(coarse > 0.2, "the coarse half keeps edges near the surface's 0.26");
    sphere->GetPointData()->RemoveArray("MeshSize");
  }

  std::cout << "effective default switches: " << tetgen->GetEffectiveSwitches(1.0, false) << "\n";
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
