// Baseline image: the bundled bowl tetrahedralized and crinkle-clipped through its axis so
// the interior tets show; paired with a check of the meshed volume and of the half shown;
// and the tight colour comparison (FractureTestRendering.h).
#include "FractureTestHelpers.h"
#include "vtkTetGenTetrahedralize.h"

#include "FractureTestRendering.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkExtractGeometry.h"
#include "vtkPlane.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkXMLPolyDataReader.h"

int TestTetGenBowl(int argc, char* argv[])
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(FRACTURE_DATA_DIR "/bowl.vtp");
  reader->Update();
  vtkNew<vtkTetGenTetrahedralize> tetgen;
  tetgen->SetInputConnection(reader->GetOutputPort());
  tetgen->SetRelativeMaxVolume(5e-4);
  tetgen->Update();
  const auto stats = fracture_test::MeasureTets(tetgen->GetOutput());
  std::cout << "bowl: " << tetgen->GetOutput()->GetNumberOfCells() << " tets\n";
  if (!fracture_test::Near("bowl volume", stats.TotalVolume,
        fracture_test::EnclosedVolume(reader->GetOutput()), 1e-9) ||
    !fracture_test::Check(stats.MinVolume > 0, "positive tets"))
  {
    return EXIT_FAILURE;
  }

  // Keep the whole tets on the y < 0 side of the plane through the axis.
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0, 0, 0);
  plane->SetNormal(0, 1, 0);
  vtkNew<vtkExtractGeometry> clip;
  clip->SetInputConnection(tetgen->GetOutputPort());
  clip->SetImplicitFunction(plane);
  clip->ExtractInsideOn();
  clip->ExtractBoundaryCellsOn();
  // The picture shows the half y <= 0 with the whole tets the plane cuts: at least half the
  // bowl's volume (the bowl is symmetric about the plane), at most half plus the cut tets,
  // every tet in it touching y <= 0.
  clip->Update();
  {
    vtkUnstructuredGrid* half = vtkUnstructuredGrid::SafeDownCast(clip->GetOutput());
    const double v = fracture_test::MeasureTets(half).TotalVolume;
    double cut = 0.0;
    bool touches = true;
    for (vtkIdType c = 0; c < half->GetNumberOfCells(); ++c)
    {
      double b[6];
      half->GetCellBounds(c, b);
      touches &= b[2] <= 1e-12;
      if (b[3] > 0)
      {
        double x[4][3];
        cut += fracture_test::TetCorners(half, c, x);
      }
    }
    std::cout << "shown half: " << half->GetNumberOfCells() << " tets, volume "
              << v / stats.TotalVolume << " of the bowl's, the cut tets " << cut / stats.TotalVolume
              << "\n";
    if (!fracture_test::Check(touches, "every shown tet touches y <= 0") ||
      !fracture_test::Check(
        v >= 0.5 * stats.TotalVolume * (1 - 1e-9) && v <= 0.5 * stats.TotalVolume + cut + 1e-12,
        "the shown half holds half the bowl and the cut tets"))
    {
      return EXIT_FAILURE;
    }
  }
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputConnection(clip->GetOutputPort());

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(surface->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.62, 0.42);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.25, 0.15, 0.1);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1, 1, 1);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 300);
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0.06);
  camera->SetPosition(0.1, 0.34, 0.14);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCamera();
  window->Render();

  return fracture_test::CompareWithBaseline(argc, argv, window, interactor);
}
