// Shared by the split tests: TetGen meshes of the bundled surfaces, and the property test
// that splits at random nodes along random planes and checks every invariant after each, the
// side-of-plane one of the split (SplitInvariants.h, CheckSplitSides) included.
#ifndef SplitPropertyTest_h
#define SplitPropertyTest_h

#include "FractureSplit.h"
#include "SplitInvariants.h"
#include "vtkTetGenTetrahedralize.h"

#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"

#include <cmath>
#include <iostream>
#include <random>
#include <string>

namespace fracture_test
{
using Id = fracture::FractureSplit::Id;

inline vtkSmartPointer<vtkUnstructuredGrid> Mesh(const char* file, double relativeVolume)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((std::string(FRACTURE_DATA_DIR) + "/" + file).c_str());
  vtkNew<vtkTetGenTetrahedralize> tetgen;
  tetgen->SetInputConnection(reader->GetOutputPort());
  tetgen->SetRelativeMaxVolume(relativeVolume);
  tetgen->Update();
  return tetgen->GetOutput();
}

// Random splits straight on the kernel, every invariant after every split.
inline bool PropertyTest(const char* name, vtkUnstructuredGrid* grid, int splits, unsigned seed,
  double floorFraction = 1e-6)
{
  std::vector<double> X(3 * grid->GetNumberOfPoints());
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
  {
    grid->GetPoint(p, &X[3 * p]);
  }
  std::vector<Id> tets(4 * grid->GetNumberOfCells());
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* p;
    grid->GetCellPoints(c, npts, p);
    std::copy(p, p + 4, &tets[4 * c]);
  }
  fracture::FractureSplit mesh(X, X, tets);
  MeshMeasures initial;
  if (!Measure(mesh, initial).empty())
  {
    return false;
  }
  std::mt19937 random(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  const double floor = floorFraction * initial.MinVolume;
  double smallest = initial.MinVolume;
  int done = 0;
  SideStatistics sides;
  for (int i = 0; i < splits; ++i)
  {
    const Id node = std::uniform_int_distribution<Id>(0, mesh.GetNumberOfPoints() - 1)(random);
    double n[3] = { g(random), g(random), g(random) };
    const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& c : n)
    {
      c /= l;
    }
    const fracture::SplitOptions options;
    const SplitPlane plane = BeforeSplit(mesh, node, n, options, options.SnapAngle);
    const bool split = mesh.Split(node, n, options);
    done += split ? 1 : 0;
    const std::string side = CheckSplitSides(mesh, plane, split, &sides);
    if (!side.empty())
    {
      std::cerr << "ERROR: " << name << ", split " << i << ": " << side << "\n";
      return false;
    }
    MeshMeasures m;
    const std::string problem = Measure(mesh, m);
    smallest = std::min(smallest, m.MinVolume);
    if (!problem.empty() || !(m.MinVolume > floor) ||
      std::abs(m.Volume - initial.Volume) > 1e-12 * initial.Volume ||
      std::abs(m.SurfaceArea - initial.SurfaceArea) > 1e-11 * initial.SurfaceArea)
    {
      std::cerr << "ERROR: " << name << ", split " << i << ": " << problem << " volume " << m.Volume
                << "/" << initial.Volume << ", area " << m.SurfaceArea << "/" << initial.SurfaceArea
                << ", min volume " << m.MinVolume << "\n";
      return false;
    }
  }
  std::vector<Id> fragment;
  std::cout << name << ": " << done << " of " << splits << " random splits, "
            << grid->GetNumberOfCells() << " -> " << mesh.GetNumberOfTets() << " tets, "
            << mesh.ComputeFragments(fragment) << " fragments; invariants held after each; "
            << "smallest tet " << smallest / initial.MinVolume << " of the initial smallest\n";
  std::cout
    << name << ": sides of the plane after each split: " << sides.CopyTets
    << " tets took the copy, " << sides.NodeTets << " kept the node; " << sides.WrongSideVertices
    << " of their vertices on the other side, each one a snap could put on the plane (the farthest "
    << sides.WorstWrongSide << " mean edges off); " << sides.CrackFaces
    << " new crack faces, their "
    << "vertices on the plane by the snap rules; " << sides.EdgePoints << " new edge points, "
    << sides.SharedEdgePoints << " on shared edges; the plane found from them in "
    << sides.PlaneFound << " splits, turned at most " << sides.LargestTurn << " rad (snap angle "
    << fracture::SplitOptions().SnapAngle << "), its points on it to " << sides.WorstOnPlane
    << " mean edges; " << sides.CentroidsOnPlusSide << " copy tets with the centroid at d > 0\n";
  return done > splits / 4 && sides.Splits == done && sides.CrackFaces > 0;
}
}

#endif
