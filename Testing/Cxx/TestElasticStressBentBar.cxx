// Baseline image: the bundled notched bar under pure bending (tension on the notched top),
// coloured by MaxPrincipalStress with MaxPrincipalDirection shown as line glyphs. Paired
// with numbers: the far field matches beam theory and the peak sits at the notch root; the
// colours the picture shows from bottom to top (the colour map spans -+E kappa h / 2) follow
// the exact max principal stress of the bending field layer by layer; and the tight colour
// comparison (FractureTestRendering.h).
#include "vtkElasticStress.h"
#include "vtkTetGenTetrahedralize.h"

#include "FractureTestRendering.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellCenters.h"
#include "vtkCellData.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkDoubleArray.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cmath>
#include <vector>

int TestElasticStressBentBar(int argc, char* argv[])
{
  const double L = 0.2, h = 0.02, kappa = 0.1, E = 70e9;
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(FRACTURE_DATA_DIR "/notched_bar.vtp");
  vtkNew<vtkTetGenTetrahedralize> tetgen;
  tetgen->SetInputConnection(reader->GetOutputPort());
  tetgen->SetRelativeMaxVolume(2e-5);
  tetgen->SetRadiusEdgeRatio(1.5);
  tetgen->Update();
  vtkNew<vtkUnstructuredGrid> bar;
  bar->ShallowCopy(tetgen->GetOutput());

  // Pure bending about y: u_x = kappa x' (z - h/2), u_z = -kappa x'^2 / 2, x' = x - L/2.
  vtkNew<vtkDoubleArray> u;
  u->SetName("Displacement");
  u->SetNumberOfComponents(3);
  u->SetNumberOfTuples(bar->GetNumberOfPoints());
  for (vtkIdType i = 0; i < bar->GetNumberOfPoints(); ++i)
  {
    const double* X = bar->GetPoint(i);
    const double xm = X[0] - L / 2;
    u->SetTuple3(i, kappa * xm * (X[2] - h / 2), 0.0, -0.5 * kappa * xm * xm);
  }
  bar->GetPointData()->AddArray(u);
  vtkNew<vtkElasticStress> stress;
  stress->SetInputData(bar);
  stress->SetYoungsModulus(E);
  stress->SetPoissonRatio(0.0); // so that beam theory's sigma_xx = E kappa (z - h/2) is exact
  stress->Update();
  vtkUnstructuredGrid* out = stress->GetOutput();

  // Beam theory away from the notch: sigma_xx = E kappa (z - h/2) (plus Green strain's
  // quadratic terms). Linear tets interpolate
  // the bilinear displacement with an error of order kappa * (tet size) per cell, so compare
  // averages over the top layer, where the direction must also be the bar's axis. At the
  // notch root (depth 0.005) the stress exceeds the nominal E kappa (h/2 - 0.005) by the
  // notch's stress concentration.
  vtkDataArray* maxPrincipal = out->GetCellData()->GetArray("MaxPrincipalStress");
  vtkDataArray* direction = out->GetCellData()->GetArray("MaxPrincipalDirection");
  vtkNew<vtkCellCenters> centers;
  centers->SetInputData(out);
  centers->Update();
  double topSum = 0.0, topExpected = 0.0, rootPeak = -1e300, alignedX = 0.0;
  vtkIdType topCount = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    const double* x = centers->GetOutput()->GetPoint(c);
    const double s = maxPrincipal->GetTuple1(c);
    if (std::abs(x[0] - L / 2) > 0.03 && x[2] > 0.8 * h)
    {
      topSum += s;
      // Green strain of the bending field: a + (a^2 + (kappa x')^2) / 2, a = kappa (z - h/2).
      const double a = kappa * (x[2] - h / 2), b = kappa * (x[0] - L / 2);
      topExpected += E * (a + 0.5 * (a * a + b * b));
      alignedX += std::abs(direction->GetComponent(c, 0));
      ++topCount;
    }
    if (std::hypot(x[0] - L / 2, x[2] - (h - 0.005)) < 0.0015)
    {
      rootPeak = std::max(rootPeak, s);
    }
  }
  const double nominalRoot = E * kappa * (h / 2 - 0.005);
  std::cout << "top layer: mean stress " << topSum / topCount << ", beam theory "
            << topExpected / topCount << ", mean |direction . x| " << alignedX / topCount
            << "; notch root peak " << rootPeak << " = " << rootPeak / nominalRoot
            << " x nominal\n";
  if (std::abs(topSum / topExpected - 1.0) > 0.02 || alignedX / topCount < 0.98 ||
    rootPeak < 1.15 * nominalRoot)
  {
    std::cerr << "ERROR: the bending stress is not what beam theory and the notch give\n";
    return EXIT_FAILURE;
  }

  // What the colours show, layer by layer: away from the notch, the mean MaxPrincipalStress
  // of the cells in each of 8 layers of z against the exact one at their centres: the
  // largest eigenvalue of E (Green strain) (Poisson 0), whose nonzero entries are
  // E_xx = a + (a^2 + b^2) / 2, E_xz = a b / 2, E_zz = b^2 / 2 (a = kappa (z - h/2),
  // b = kappa x'), and E_yy = 0: so 0, green, where the bar is compressed (the lower half),
  // up to +E kappa h / 2, red, at the top. Within 3 % of the colour map's half range.
  {
    const int layers = 8;
    const double peak = E * kappa * h / 2;
    std::vector<double> got(layers, 0.0), exact(layers, 0.0);
    std::vector<int> count(layers, 0);
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      const double* x = centers->GetOutput()->GetPoint(c);
      if (std::abs(x[0] - L / 2) < 0.03)
      {
        continue;
      }
      const int k = std::min(layers - 1, std::max(0, static_cast<int>(x[2] / h * layers)));
      const double a = kappa * (x[2] - h / 2), b = kappa * (x[0] - L / 2);
      const double exx = a + 0.5 * (a * a + b * b), exz = 0.5 * a * b, ezz = 0.5 * b * b;
      const double mean = 0.5 * (exx + ezz), radius = std::hypot(0.5 * (exx - ezz), exz);
      got[k] += maxPrincipal->GetTuple1(c);
      exact[k] += E * std::max(0.0, mean + radius);
      ++count[k];
    }
    bool layersOk = true;
    for (int k = 0; k < layers; ++k)
    {
      const double g = got[k] / std::max(1, count[k]) / peak;
      const double e = exact[k] / std::max(1, count[k]) / peak;
      std::cout << "layer " << k << " (" << count[k] << " cells): mean max principal " << g
                << " x E kappa h/2, exact " << e << "\n";
      layersOk &= count[k] > 0 && std::abs(g - e) < 0.03;
    }
    if (!layersOk)
    {
      std::cerr
        << "ERROR: the layers' stresses (the picture's colours) are not the bending field's\n";
      return EXIT_FAILURE;
    }
  }

  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(out);
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.667, 0.0);
  lut->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(surface->GetOutputPort());
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray("MaxPrincipalStress");
  mapper->SetScalarRange(-E * kappa * h / 2, E * kappa * h / 2);
  mapper->SetLookupTable(lut);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);

  // Directions as unsigned line glyphs at the centres of the cells touching the front face
  // (y = 0) where the tension is clear (the lateral directions under compression are
  // arbitrary), every 6th of them.
  vtkNew<vtkPoints> glyphPoints;
  vtkNew<vtkDoubleArray> glyphDirections;
  glyphDirections->SetNumberOfComponents(3);
  for (vtkIdType c = 0, k = 0; c < out->GetNumberOfCells(); ++c)
  {
    const double* x = centers->GetOutput()->GetPoint(c);
    if (x[1] < 0.0015 && maxPrincipal->GetTuple1(c) > 0.1 * E * kappa * h / 2 && (k++ % 6) == 0)
    {
      glyphPoints->InsertNextPoint(x[0], -0.0005, x[2]);
      glyphDirections->InsertNextTuple(direction->GetTuple3(c));
    }
  }
  vtkNew<vtkPolyData> glyphSeeds;
  glyphSeeds->SetPoints(glyphPoints);
  glyphSeeds->GetPointData()->SetVectors(glyphDirections);
  vtkSmartPointer<vtkActor> glyphActor = fracture_test::LineGlyphs(glyphSeeds, 0.0025, 1.0);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->AddActor(glyphActor);
  renderer->SetBackground(1, 1, 1);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(800, 240);
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(L / 2, 0.01, h / 2);
  camera->SetPosition(L / 2, -0.5, h / 2 + 0.05);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCamera();
  camera->Zoom(3.2);
  window->Render();
  return fracture_test::CompareWithBaseline(argc, argv, window, interactor);
}
