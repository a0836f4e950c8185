// Baseline image: the smooth OpenVDB surfaces of the five fragments of the cracked round pane,
// coloured by FragmentId and pulled apart. Paired with numbers: one surface per fragment and
// level-set volumes within 3 % of the fragments' tet volumes.
#include "RadialPane.h"
#include "vtkFragmentLevelSet.h"

#include "FractureTestRendering.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkLookupTable.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTable.h"
#include "vtkDoubleArray.h"

#include <vector>

#include <iostream>

int TestFragmentLevelSetPane(int argc, char* argv[])
{
  vtkNew<vtkUnstructuredGrid> pane;
  vtkSmartPointer<vtkFractureSplit> split = fracture_test::SplitRadialPane(pane);
  // Pull the fragments apart through a point Displacement (the level sets follow x = X + u):
  // every point moves out by 15 % of its fragment's centre direction.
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
    std::cout << "fragment " << r << ": volume " << v << ", level set " << lv << "\n";
    ok &= std::abs(lv - v) < 0.03 * v;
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
