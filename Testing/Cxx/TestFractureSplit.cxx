// vtkFractureSplit: a lattice plane of a block separates it into two fragments; linear point
// fields stay exact; random splits on TetGen meshes of the sphere and the bowl keep every
// invariant after every split, and FragmentId equals the face-connected components; bad
// input is refused.
#include "FractureSplit.h"
#include "FractureTestHelpers.h"
#include "SplitPropertyTest.h"
#include "vtkFractureSplit.h"

#include "vtkCellData.h"
#include "vtkCellTypeSource.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"

#include <array>
#include <functional>
#include <map>
#include <numeric>
#include <random>

using namespace fracture_test;
using Id = fracture::FractureSplit::Id;

namespace
{
void AddCandidates(vtkUnstructuredGrid* grid, const std::vector<Id>& nodes,
  const std::vector<std::array<double, 3>>& normals)
{
  vtkNew<vtkUnsignedCharArray> candidate;
  candidate->SetName("FractureCandidate");
  candidate->SetNumberOfTuples(grid->GetNumberOfPoints());
  candidate->FillValue(0);
  vtkNew<vtkDoubleArray> normal;
  normal->SetName("FractureNormal");
  normal->SetNumberOfComponents(3);
  normal->SetNumberOfTuples(grid->GetNumberOfPoints());
  normal->FillValue(0.0);
  vtkNew<vtkDoubleArray> margin;
  margin->SetName("FractureMargin");
  margin->SetNumberOfTuples(grid->GetNumberOfPoints());
  margin->FillValue(-1.0);
  for (std::size_t i = 0; i < nodes.size(); ++i)
  {
    candidate->SetValue(nodes[i], 1);
    normal->SetTuple(nodes[i], normals[i].data());
    margin->SetValue(nodes[i], 1.0 + 1e-3 * static_cast<double>(i % 7));
  }
  grid->GetPointData()->AddArray(candidate);
  grid->GetPointData()->AddArray(normal);
  grid->GetPointData()->AddArray(margin);
}

// Face-connected components, computed here independently of the kernel.
std::vector<Id> FaceComponents(vtkUnstructuredGrid* grid, Id& count)
{
  const Id n = grid->GetNumberOfCells();
  std::vector<Id> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<Id(Id)> root = [&](Id i)
  { return parent[i] == i ? i : parent[i] = root(parent[i]); };
  std::map<std::array<Id, 3>, Id> owner;
  for (Id c = 0; c < n; ++c)
  {
    vtkIdType npts;
    const vtkIdType* p;
    grid->GetCellPoints(c, npts, p);
    const int faces[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
    for (const auto& f : faces)
    {
      std::array<Id, 3> key = { p[f[0]], p[f[1]], p[f[2]] };
      std::sort(key.begin(), key.end());
      auto [it, first] = owner.emplace(key, c);
      if (!first)
      {
        parent[root(c)] = root(it->second);
      }
    }
  }
  std::map<Id, Id> label;
  std::vector<Id> component(n);
  for (Id c = 0; c < n; ++c)
  {
    component[c] = label.emplace(root(c), static_cast<Id>(label.size())).first->second;
  }
  count = static_cast<Id>(label.size());
  return component;
}

}

int TestFractureSplit(int, char*[])
{
  bool ok = true;

  // A block of 4^3 cubes (12 tets each): every node of the plane x = 2, normal x.
  {
    vtkNew<vtkCellTypeSource> source;
    source->SetCellType(VTK_TETRA);
    source->SetBlocksDimensions(4, 4, 4);
    source->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    source->Update();
    vtkNew<vtkUnstructuredGrid> block;
    block->ShallowCopy(source->GetOutput());
    std::vector<Id> nodes;
    std::vector<std::array<double, 3>> normals;
    for (vtkIdType p = 0; p < block->GetNumberOfPoints(); ++p)
    {
      if (std::abs(block->GetPoint(p)[0] - 2.0) < 1e-12)
      {
        nodes.push_back(p);
        normals.push_back({ 1, 0, 0 });
      }
    }
    AddCandidates(block, nodes, normals);
    vtkNew<vtkDoubleArray> f; // a linear field, interpolated exactly
    f->SetName("Linear");
    for (vtkIdType p = 0; p < block->GetNumberOfPoints(); ++p)
    {
      const double* x = block->GetPoint(p);
      f->InsertNextValue(2 * x[0] - 3 * x[1] + 0.5 * x[2] + 1);
    }
    block->GetPointData()->AddArray(f);
    vtkNew<vtkFractureSplit> split;
    split->SetInputData(block);
    ok &= Check(split->GetExecutive()->Update() == 1, "block split succeeds");
    vtkUnstructuredGrid* out = split->GetOutput();
    ok &=
      Check(split->GetNumberOfSplits() == static_cast<vtkIdType>(nodes.size()), "every node split");
    ok &= Check(split->GetNumberOfFragments() == 2, "two fragments");
    vtkDataArray* fragment = out->GetCellData()->GetArray("FragmentId");
    double volume[2] = { 0, 0 };
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      double x[4][3];
      volume[static_cast<int>(fragment->GetTuple1(c))] += fracture_test::TetCorners(out, c, x);
    }
    ok &= Near("fragment 0 volume", volume[0], 32.0, 1e-12);
    ok &= Near("fragment 1 volume", volume[1], 32.0, 1e-12);
    vtkPolyData* crack = split->GetCrackSurface();
    ok &= Near("crack area (both sides)", SurfaceArea(crack), 32.0, 1e-12);
    double range[2];
    crack->GetCellData()->GetArray("CrackId")->GetRange(range);
    ok &= Check(range[0] == 0 && range[1] == 0, "one crack sheet");
    ok &= Check(out->GetPointData()->GetArray("ReferencePosition") != nullptr, "ReferencePosition");
  }

  // Random candidates on a TetGen sphere through the filter: linear fields stay exact and
  // FragmentId equals the face-connected components.
  {
    auto sphere = Mesh("sphere.vtp", 2e-3);
    std::mt19937 random(5);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<Id> nodes;
    std::vector<std::array<double, 3>> normals;
    for (vtkIdType p = 0; p < sphere->GetNumberOfPoints(); p += 3)
    {
      std::array<double, 3> n = { g(random), g(random), g(random) };
      const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      normals.push_back({ n[0] / l, n[1] / l, n[2] / l });
      nodes.push_back(p);
    }
    AddCandidates(sphere, nodes, normals);
    vtkNew<vtkDoubleArray> u;
    u->SetName("Displacement");
    u->SetNumberOfComponents(3);
    for (vtkIdType p = 0; p < sphere->GetNumberOfPoints(); ++p)
    {
      const double* x = sphere->GetPoint(p);
      u->InsertNextTuple3(0.01 * x[1], -0.02 * x[2], 0.005 * x[0] + 0.001);
    }
    sphere->GetPointData()->AddArray(u);
    vtkNew<vtkFractureSplit> split;
    split->SetInputData(sphere);
    split->Update();
    vtkUnstructuredGrid* out = split->GetOutput();
    vtkDataArray* X = out->GetPointData()->GetArray("ReferencePosition");
    vtkDataArray* uo = out->GetPointData()->GetArray("Displacement");
    double worst = 0.0;
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
    {
      const double* x = X->GetTuple3(p);
      const double* y = out->GetPoint(p);
      const double expected[3] = { 0.01 * x[1], -0.02 * x[2], 0.005 * x[0] + 0.001 };
      for (int k = 0; k < 3; ++k)
      {
        worst = std::max(
          { worst, std::abs(uo->GetComponent(p, k) - expected[k]), std::abs(y[k] - x[k]) });
      }
    }
    ok &= Check(worst < 1e-15, "point data interpolation is exact for linear fields");
    Id components = 0;
    const std::vector<Id> expected = FaceComponents(out, components);
    vtkDataArray* fragment = out->GetCellData()->GetArray("FragmentId");
    std::map<Id, Id> mapping;
    bool same = components == split->GetNumberOfFragments();
    for (vtkIdType c = 0; c < out->GetNumberOfCells() && same; ++c)
    {
      same = mapping.emplace(expected[c], static_cast<Id>(fragment->GetTuple1(c))).first->second ==
        static_cast<Id>(fragment->GetTuple1(c));
    }
    std::cout << "sphere through the filter: " << split->GetNumberOfSplits() << " splits, "
              << out->GetNumberOfCells() << " tets, " << components << " fragments\n";
    ok &= Check(same, "FragmentId equals the face-connected components");
    ok &=
      Near("sphere volume", MeasureTets(out).TotalVolume, MeasureTets(sphere).TotalVolume, 1e-12);
  }

  // Thousands of random splits: TestFractureSplitPropertySphere and ...Bowl.

  // Bad input.
  {
    vtkNew<vtkCellTypeSource> source;
    source->SetCellType(VTK_TETRA);
    source->SetBlocksDimensions(1, 1, 1);
    source->Update();
    vtkNew<vtkFractureSplit> split;
    vtkNew<vtkTest::ErrorObserver> errors;
    split->AddObserver(vtkCommand::ErrorEvent, errors);
    split->AddObserver(vtkCommand::WarningEvent, errors);
    split->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
    split->SetInputData(source->GetOutput());
    ok &= Check(split->GetExecutive()->Update() == 0, "no candidate arrays fails");
    ok &=
      Check(errors->CheckErrorMessage("lacks the point array FractureCandidate") == 0, "message");
    vtkNew<vtkUnstructuredGrid> withZero;
    withZero->DeepCopy(source->GetOutput());
    AddCandidates(withZero, { 0 }, { { 0.0, 0.0, 0.0 } });
    split->SetInputData(withZero);
    ok &= Check(split->GetExecutive()->Update() == 1, "a zero normal is skipped");
    ok &= Check(errors->CheckWarningMessage("1 candidates have a zero or NaN FractureNormal") == 0,
      "warning");
    vtkNew<vtkCellTypeSource> hexes;
    hexes->SetCellType(VTK_HEXAHEDRON);
    hexes->Update();
    vtkNew<vtkUnstructuredGrid> hexGrid;
    hexGrid->DeepCopy(hexes->GetOutput());
    AddCandidates(hexGrid, { 0 }, { { 1.0, 0.0, 0.0 } });
    split->SetInputData(hexGrid);
    ok &= Check(split->GetExecutive()->Update() == 0, "hexahedra fail");
    ok &= Check(errors->CheckErrorMessage("are not linear tetrahedra") == 0, "message");
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
