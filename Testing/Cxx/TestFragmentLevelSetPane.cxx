// Baseline image: the smooth OpenVDB surfaces of the five fragments of the cracked round pane,
// coloured by FragmentId and pulled apart. Paired with the numbers it shows: the five wedges
// (a fifth of the pane each, between their rays, two-sided crack sheets of the rays' area),
// one surface per fragment carrying its id (0..4, the colour map's range), each table row's
// tet volume a fifth of the pane and its level-set volume within 3 % of it, its centroid
// the wedge's moved out by the displacement; and the tight colour comparison.
#include "FractureTestHelpers.h"
#include "RadialPane.h"
#include "vtkFragmentLevelSet.h"

#include "FractureTestRendering.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkLookupTable.h"
#include "vtkMath.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTable.h"

#include <set>
#include <vector>

#include <iostream>

int TestFragmentLevelSetPane(int argc, char* argv[])
{
  vtkNew<vtkUnstructuredGrid> pane;
  vtkSmartPointer<vtkFractureSplit> split = fracture_test::SplitRadialPane(pane);
  // Pull the fragments apart through a point Displacement (the level sets follow x = X + u):
  // every point moves out by 15 % of its fragment's centre direction.
  const double paneVolume = fracture_test::MeasureTets(pane).TotalVolume;
  if (!fracture_test::CheckRadialFragments(
        split->GetOutput(), split->GetCrackSurface(), paneVolume))
  {
    return EXIT_FAILURE;
  }
  const fracture_test::Fragments wedges =
    fracture_test::MeasureFragments(split->GetOutput(), fracture_test::PaneRays);
  vtkNew<vtkUnstructuredGrid> pieces;
  pieces->ShallowCopy(split->GetOutput());
  vtkDataArray* fragment = pieces->GetCellData()->GetArray("FragmentId");
  std::vector<double> sum(3 * fracture_test::PaneRays, 0.0);
  std::vector<vtkIdType> fragmentOfPoint(pieces->GetNumberOfPoints(), 0);
  for (vtkIdType c = 0; c < pieces->GetNumberOfCells(); ++c)
  {
    const vtkIdType f = static_cast<vtkIdType>(fragment->GetTuple1(c));
    vtkIdType npts;
    const vtkIdType* pts;
    pieces->GetCellPoints(c, npts, pts);
    for (int k = 0; k < 4; ++k)
    {
      fragmentOfPoint[pts[k]] = f;
      sum[3 * f] += pieces->GetPoint(pts[k])[0];
      sum[3 * f + 1] += pieces->GetPoint(pts[k])[1];
    }
  }
  vtkNew<vtkDoubleArray> u;
  u->SetName("Displacement");
  u->SetNumberOfComponents(3);
  for (vtkIdType p = 0; p < pieces->GetNumberOfPoints(); ++p)
  {
    const vtkIdType f = fragmentOfPoint[p];
    const double n = std::hypot(sum[3 * f], sum[3 * f + 1]);
    u->InsertNextTuple3(0.03 * sum[3 * f] / n, 0.03 * sum[3 * f + 1] / n, 0.0);
  }
  pieces->GetPointData()->AddArray(u);
  vtkNew<vtkFragmentLevelSet> levels;
  levels->SetInputData(pieces);
  levels->SetVoxelSize(0.002);
  levels->Update();
  vtkTable* table = levels->GetFragmentTable();
  bool ok = table->GetNumberOfRows() == fracture_test::PaneRays;
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    const double v = table->GetValueByName(r, "Volume").ToDouble();
    const double lv = table->GetValueByName(r, "LevelSetVolume").ToDouble();
    const vtkIdType id = table->GetValueByName(r, "FragmentId").ToLongLong();
    double centroid[3] = { 0, 0, 0 };
    vtkDataArray* c = vtkDataArray::SafeDownCast(table->GetColumnByName("Centroid"));
    if (c && id >= 0 && id < fracture_test::PaneRays)
    {
      c->GetTuple(r, centroid);
      // The wedge's tet centroid moved out by its displacement, 0.03 along its direction.
      const double* w = wedges.Centroid[id].data();
      const double n = std::hypot(w[0], w[1]);
      const double expected[3] = { w[0] + 0.03 * w[0] / n, w[1] + 0.03 * w[1] / n, w[2] };
      const double off = std::sqrt(vtkMath::Distance2BetweenPoints(centroid, expected));
      std::cout << "fragment " << id << ": volume " << v << ", level set " << lv << ", centroid "
                << off << " from the moved wedge's\n";
      ok &= fracture_test::Near("table volume", v, paneVolume / fracture_test::PaneRays, 1e-9);
      ok &= fracture_test::Check(off < 1e-9, "the table's centroid is the moved wedge's");
    }
    else
    {
      ok = fracture_test::Check(false, "table rows carry FragmentId 0..4 and Centroid");
    }
    ok &= id == r;
    ok &= std::abs(lv - v) < 0.03 * v;
  }
  // The surfaces carry their fragment's id: each of 0..4 (the colour map's range) present.
  {
    vtkDataArray* ids = levels->GetOutput()->GetCellData()->GetArray("FragmentId");
    std::set<vtkIdType> seen;
    for (vtkIdType f = 0; ids && f < ids->GetNumberOfTuples(); ++f)
    {
      seen.insert(static_cast<vtkIdType>(ids->GetTuple1(f)));
    }
    ok &= fracture_test::Check(seen.size() == std::size_t(fracture_test::PaneRays) &&
        *seen.begin() == 0 && *seen.rbegin() == fracture_test::PaneRays - 1,
      "the surfaces' FragmentId covers 0..4");
  }
  if (!ok)
  {
    std::cerr << "ERROR: the fragment level sets do not hold the fragments' volumes\n";
    return EXIT_FAILURE;
  }

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  vtkPolyData* surfaces = levels->GetOutput();
  vtkNew<vtkLookupTable> lut;
  lut->SetNumberOfTableValues(fracture_test::PaneRays);
  lut->SetHueRange(0.0, 0.85);
  lut->SetSaturationRange(0.5, 0.5);
  lut->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surfaces);
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray("FragmentId");
  mapper->SetScalarRange(0, fracture_test::PaneRays - 1);
  mapper->SetLookupTable(lut);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 400);
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0.01);
  camera->SetPosition(0, -0.5, 0.9);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCamera();
  window->Render();
  return fracture_test::CompareWithBaseline(argc, argv, window, interactor);
}
