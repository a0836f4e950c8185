// Cost of one split against mesh size: 1,000 well-spread splits (random nodes, random planes,
// fixed seed) on meshes of about 20k, 200k and 2M tets, with the fixed cost of building the
// remesher's adjacency measured apart; then one planar cut of the 2M mesh with
// vtkTableBasedClipDataSet, the way a VTK user would cut, against one split.
//
//   build/bin/FractureBenchFractureSplit
#include "FractureSplit.h"

#include "vtkCellArray.h"
#include "vtkCellTypeSource.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkTableBasedClipDataSet.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using fracture::FractureSplit;
using Clock = std::chrono::steady_clock;

namespace
{
double Seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

vtkSmartPointer<vtkUnstructuredGrid> Block(int n)
{
  vtkNew<vtkCellTypeSource> source;
  source->SetCellType(VTK_TETRA);
  source->SetBlocksDimensions(n, n, n);
  source->SetOutputPrecision(1);
  source->Update();
  return source->GetOutput();
}
}

int main()
{
  const int splits = 1000;
  double first = 0.0, last = 0.0, lastSplit = 0.0;
  vtkSmartPointer<vtkUnstructuredGrid> biggest;
  std::printf(
    "%10s %12s %14s %14s %12s\n", "tets", "adjacency s", "us per split", "tets after", "fragments");
  for (int n : { 12, 26, 56 })
  {
    vtkSmartPointer<vtkUnstructuredGrid> grid = Block(n);
    const vtkIdType np = grid->GetNumberOfPoints(), nt = grid->GetNumberOfCells();
    std::vector<double> X(3 * np);
    for (vtkIdType p = 0; p < np; ++p)
    {
      grid->GetPoint(p, &X[3 * p]);
    }
    std::vector<FractureSplit::Id> tets(4 * nt);
    for (vtkIdType c = 0; c < nt; ++c)
    {
      vtkIdType npts;
      const vtkIdType* pts;
      grid->GetCellPoints(c, npts, pts);
      std::copy(pts, pts + 4, &tets[4 * c]);
    }
    auto start = Clock::now();
    FractureSplit mesh(X, X, tets);
    const double fixed = Seconds(start);
    std::mt19937 random(42);
    std::normal_distribution<double> g(0.0, 1.0);
    // Well spread: every k-th original point, in random order.
    std::vector<FractureSplit::Id> nodes;
    for (vtkIdType p = 0; p < np; p += std::max<vtkIdType>(1, np / (2 * splits)))
    {
      nodes.push_back(p);
    }
    std::shuffle(nodes.begin(), nodes.end(), random);
    nodes.resize(splits);
    std::vector<std::array<double, 3>> normals(splits);
    for (auto& v : normals)
    {
      v = { g(random), g(random), g(random) };
      const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      for (double& c : v)
      {
        c /= l;
      }
    }
    start = Clock::now();
    int done = 0;
    for (int i = 0; i < splits; ++i)
    {
      done += mesh.Split(nodes[i], normals[i].data()) ? 1 : 0;
    }
    const double perSplit = Seconds(start) / splits;
    std::vector<FractureSplit::Id> fragments;
    std::printf("%10lld %12.3f %14.2f %14lld %12lld\n", static_cast<long long>(nt), fixed,
      1e6 * perSplit, static_cast<long long>(mesh.GetNumberOfTets()),
      static_cast<long long>(mesh.ComputeFragments(fragments)));
    (n == 12 ? first : last) = perSplit;
    lastSplit = perSplit;
    biggest = grid;
  }
  std::printf("per split, largest / smallest mesh: %.2f (target <= 2)\n", last / first);

  vtkNew<vtkPlane> plane;
  plane->SetOrigin(28.3, 28.1, 27.9);
  plane->SetNormal(0.3, 0.5, 0.81);
  vtkNew<vtkTableBasedClipDataSet> clip;
  clip->SetInputData(biggest);
  clip->SetClipFunction(plane);
  auto start = Clock::now();
  clip->Update();
  const double clipSeconds = Seconds(start);
  std::printf("vtkTableBasedClipDataSet, one plane through %lld tets: %.3f s = %.0f splits\n",
    static_cast<long long>(biggest->GetNumberOfCells()), clipSeconds, clipSeconds / lastSplit);
  return 0;
}
