// Baseline image: a round glass pane with a radial crack pattern (every node on five
// half-planes from the impact fails along its half-plane), fragments coloured by FragmentId
// and pulled apart. Paired with the numbers it shows: five wedges of a fifth of the volume
// each, between the rays, ids 0..4 (the colour map's range), five two-sided crack sheets of
// the rays' area; and the tight colour comparison (FractureTestRendering.h).
#include "FractureTestHelpers.h"
#include "RadialPane.h"

#include "FractureTestRendering.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataSetMapper.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkLookupTable.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

int TestFractureSplitSlab(int argc, char* argv[])
{
  vtkNew<vtkUnstructuredGrid> slab;
  vtkSmartPointer<vtkFractureSplit> split = fracture_test::SplitRadialPane(slab);
  const int rays = fracture_test::PaneRays;
  const double centre[2] = { 0.0, 0.0 };
  vtkUnstructuredGrid* pieces = split->GetOutput();
  const double volume = fracture_test::MeasureTets(pieces).TotalVolume;
  std::cout << slab->GetNumberOfCells() << " -> " << pieces->GetNumberOfCells() << " tets, "
            << split->GetNumberOfSplits() << " splits, " << split->GetNumberOfFragments()
            << " fragments, " << split->GetCrackSurface()->GetNumberOfCells() << " crack faces\n";
  if (split->GetNumberOfFragments() != rays ||
    !fracture_test::Near("volume", volume, fracture_test::MeasureTets(slab).TotalVolume, 1e-12) ||
    split->GetCrackSurface()->GetNumberOfCells() == 0)
  {
    std::cerr << "ERROR: the radial cracks did not break the slab as expected\n";
    return EXIT_FAILURE;
  }
  if (!fracture_test::CheckRadialFragments(pieces, split->GetCrackSurface(), volume))
  {
    return EXIT_FAILURE;
  }

  // Pull every fragment away from the centre (each point belongs to one fragment now).
  vtkDataArray* fragment = pieces->GetCellData()->GetArray("FragmentId");
  const vtkIdType count = split->GetNumberOfFragments();
  std::vector<double> sum(3 * count, 0.0), weight(count, 0.0);
  std::vector<vtkIdType> fragmentOfPoint(pieces->GetNumberOfPoints(), 0);
  for (vtkIdType c = 0; c < pieces->GetNumberOfCells(); ++c)
  {
    const vtkIdType f = static_cast<vtkIdType>(fragment->GetTuple1(c));
    vtkIdType npts;
    const vtkIdType* pts;
    pieces->GetCellPoints(c, npts, pts);
    for (int k = 0; k < 4; ++k)
    {
      const double* x = pieces->GetPoint(pts[k]);
      sum[3 * f] += x[0];
      sum[3 * f + 1] += x[1];
      weight[f] += 1;
      fragmentOfPoint[pts[k]] = f;
    }
  }
  vtkNew<vtkPoints> exploded;
  exploded->DeepCopy(pieces->GetPoints());
  for (vtkIdType p = 0; p < pieces->GetNumberOfPoints(); ++p)
  {
    const vtkIdType f = fragmentOfPoint[p];
    double x[3];
    exploded->GetPoint(p, x);
    x[0] += 0.15 * (sum[3 * f] / weight[f] - centre[0]);
    x[1] += 0.15 * (sum[3 * f + 1] / weight[f] - centre[1]);
    exploded->SetPoint(p, x);
  }
  vtkNew<vtkUnstructuredGrid> view;
  view->ShallowCopy(pieces);
  view->SetPoints(exploded);

  vtkNew<vtkLookupTable> lut;
  lut->SetNumberOfTableValues(count);
  lut->SetHueRange(0.0, 0.85);
  lut->SetSaturationRange(0.6, 0.6);
  lut->Build();
  vtkNew<vtkDataSetMapper> mapper;
  mapper->SetInputData(view);
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray("FragmentId");
  mapper->SetScalarRange(0, count - 1);
  mapper->SetLookupTable(lut);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1, 1, 1);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 400);
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(centre[0], centre[1], 0.01);
  camera->SetPosition(centre[0], centre[1] - 0.5, 0.9);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCamera();
  window->Render();
  return fracture_test::CompareWithBaseline(argc, argv, window, interactor);
}
