// The notched bar pulled along its axis (a static equilibrium solved here by matrix-free
// conjugate gradients on the linear elastic forces), then vtkElasticStress and
// vtkFractureCriterion: the candidates sit at the notch root with normals along the bar,
// for the max principal stress and for the separation tensor. Baseline image of the tags.
#include "Elasticity.h"
#include "vtkElasticStress.h"
#include "vtkFractureCriterion.h"
#include "vtkTetGenTetrahedralize.h"

#include "FractureTestHelpers.h"
#include "FractureTestRendering.h"
#include "vtkActor.h"
#include "vtkCamera.h"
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

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
const double L = 0.2, H = 0.02, E = 70e9, Nu = 0.22, Stretch = 1e-4; // end displacement L * 1e-4

// Static equilibrium of the linear law, the end faces pulled apart on rollers (u_x given,
// free to contract), two nodes of the left face holding the rigid motions in y and z.
std::vector<double> Equilibrium(vtkUnstructuredGrid* grid)
{
  const vtkIdType np = grid->GetNumberOfPoints(), nt = grid->GetNumberOfCells();
  std::vector<double> X(3 * np);
  for (vtkIdType p = 0; p < np; ++p)
  {
    grid->GetPoint(p, &X[3 * p]);
  }
  std::vector<vtkIdType> tets(4 * nt);
  std::vector<fracture::Matrix3> DmInv(nt);
  std::vector<double> V0(nt);
  for (vtkIdType c = 0; c < nt; ++c)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    grid->GetCellPoints(c, npts, pts);
    std::copy(pts, pts + 4, &tets[4 * c]);
    fracture::ReferenceShape(
      &X[3 * pts[0]], &X[3 * pts[1]], &X[3 * pts[2]], &X[3 * pts[3]], DmInv[c], V0[c]);
  }
  std::vector<char> fixed(3 * np, 0);
  std::vector<double> prescribed(3 * np, 0.0);
  vtkIdType centre = 0, bottom = 0;
  for (vtkIdType p = 0; p < np; ++p)
  {
    const double* x = &X[3 * p];
    const bool left = x[0]<1e-9, right = x[0]> L - 1e-9;
    fixed[3 * p] = left || right;
    prescribed[3 * p] = right ? Stretch * L : 0.0;
    auto distance = [&](vtkIdType q, double y, double z)
    {
      const double* w = &X[3 * q];
      return w[0] + std::abs(w[1] - y) + std::abs(w[2] - z);
    };
    if (distance(p, H / 2, H / 2) < distance(centre, H / 2, H / 2))
    {
      centre = p;
    }
    if (distance(p, H / 2, 0.0) < distance(bottom, H / 2, 0.0))
    {
      bottom = p;
    }
  }
  fixed[3 * centre + 1] = fixed[3 * centre + 2] = 1;
  fixed[3 * bottom + 1] = 1;
  const fracture::ElasticMaterial m = fracture::MaterialFromYoungPoisson(E, Nu);
  // Internal forces f(u) = -K u of the linear law.
  auto forces = [&](const std::vector<double>& u, std::vector<double>& f)
  {
    std::fill(f.begin(), f.end(), 0.0);
    fracture::TetStress s;
    for (vtkIdType c = 0; c < nt; ++c)
    {
      double x[4][3];
      const double* xp[4];
      for (int k = 0; k < 4; ++k)
      {
        for (int i = 0; i < 3; ++i)
        {
          x[k][i] = X[3 * tets[4 * c + k] + i] + u[3 * tets[4 * c + k] + i];
        }
        xp[k] = x[k];
      }
      fracture::EvaluateTet(DmInv[c], V0[c], xp, nullptr, m, fracture::MaterialLaw::Linear, s);
      for (int k = 0; k < 4; ++k)
      {
        for (int i = 0; i < 3; ++i)
        {
          f[3 * tets[4 * c + k] + i] += s.Tensile(i, k) + s.Compressive(i, k);
        }
      }
    }
  };
  // K_ff u_f = f(u_prescribed) on the free dofs; conjugate gradients, A v = -f(v).
  const std::size_t n = 3 * np;
  std::vector<double> b(n), r(n), d(n), Ad(n), u(n, 0.0);
  forces(prescribed, b);
  double rr = 0.0, bb = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    r[i] = d[i] = fixed[i] ? 0.0 : b[i];
    rr += r[i] * r[i];
  }
  bb = rr;
  int iterations = 0;
  for (; iterations < 5000 && rr > 1e-20 * bb; ++iterations)
  {
    forces(d, Ad);
    double dAd = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
      Ad[i] = fixed[i] ? 0.0 : -Ad[i];
      dAd += d[i] * Ad[i];
    }
    const double alpha = rr / dAd;
    double rrNew = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
      u[i] += alpha * d[i];
      r[i] -= alpha * Ad[i];
      rrNew += r[i] * r[i];
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      d[i] = r[i] + (rrNew / rr) * d[i];
    }
    rr = rrNew;
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    u[i] += prescribed[i];
  }
  std::cout << "equilibrium: relative residual " << std::sqrt(rr / bb) << " after " << iterations
            << " iterations\n";
  return u;
}

// By hand, from the mesh alone: the separation tensor of every node under a uniform
// uniaxial stress s along `axis`. All forces of the linear tets, f = -V sigma grad N_k =
// -s V (d N_k / d axis) e, are then tensile and parallel to e, so m(f) = |f| e e^T and
// varsigma = 1/2 (sum |f| - |sum f|) e e^T. Returns sum_t V_t |d N_k / d axis| / 2 per node
// (the largest eigenvalue per unit stress where the forces balance, an upper bound elsewhere).
std::vector<double> UniformSeparationPerStress(vtkUnstructuredGrid* grid, int axis)
{
  std::vector<double> out(grid->GetNumberOfPoints(), 0.0);
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    grid->GetCellPoints(c, npts, pts);
    double X[4][3];
    for (int k = 0; k < 4; ++k)
    {
      grid->GetPoint(pts[k], X[k]);
    }
    Eigen::Matrix3d Dm;
    for (int k = 0; k < 3; ++k)
    {
      for (int i = 0; i < 3; ++i)
      {
        Dm(i, k) = X[k + 1][i] - X[0][i];
      }
    }
    const double volume = std::abs(Dm.determinant()) / 6.0;
    const Eigen::Matrix3d gradients = Dm.inverse(); // row k - 1: grad of barycentric k
    double g[4] = { 0.0, gradients(0, axis), gradients(1, axis), gradients(2, axis) };
    g[0] = -(g[1] + g[2] + g[3]);
    for (int k = 0; k < 4; ++k)
    {
      out[pts[k]] += 0.5 * volume * std::abs(g[k]);
    }
  }
  return out;
}
}

int TestFractureCriterionNotchedBar(int argc, char* argv[])
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(FRACTURE_DATA_DIR "/notched_bar.vtp");
  vtkNew<vtkTetGenTetrahedralize> tetgen;
  tetgen->SetInputConnection(reader->GetOutputPort());
  tetgen->SetRelativeMaxVolume(3e-4);
  tetgen->SetRadiusEdgeRatio(1.5);
  tetgen->Update();
  vtkNew<vtkUnstructuredGrid> bar;
  bar->ShallowCopy(tetgen->GetOutput());
  const std::vector<double> u = Equilibrium(bar);
  vtkNew<vtkDoubleArray> displacement;
  displacement->SetName("Displacement");
  displacement->SetNumberOfComponents(3);
  displacement->SetNumberOfTuples(bar->GetNumberOfPoints());
  std::copy(u.begin(), u.end(), displacement->GetPointer(0));
  bar->GetPointData()->AddArray(displacement);

  vtkNew<vtkElasticStress> stress;
  stress->SetInputData(bar);
  stress->SetYoungsModulus(E);
  stress->SetPoissonRatio(Nu);
  stress->SetMaterialLawToLinear();
  vtkNew<vtkFractureCriterion> criterion;
  criterion->SetInputConnection(stress->GetOutputPort());

  const double nominal = E * Stretch; // the far-field axial stress (clamping aside)
  const double root[3] = { L / 2, 0.0, H - 0.005 };
  bool ok = true;
  for (int kind = 0; kind < 2; ++kind)
  {
    if (kind == 1)
    {
      criterion->SetCriterionToMaxPrincipalStress();
      criterion->SetInputArrayToProcess(
        0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "CauchyStress");
      // Threshold by hand: away from the notch the bar is in uniaxial tension at most the
      // nominal E * Stretch (exact for the unnotched bar on rollers); the net section under
      // the notch alone raises it by H / (H - 5 mm) = 4 / 3. Twice the nominal is crossed only
      // where the notch root concentrates the stress beyond the net section's.
      criterion->SetThreshold(2.0 * nominal);
    }
    else
    {
      // The separation tensor is a force, so on a graded mesh it also grows with the element
      // size: far from the notch, where TetGen's tets are large, nodes reach 85 % of the
      // notch root's value. Threshold, by hand: were the whole bar at the nominal stress
      // (uniaxial, E * Stretch along x: the stress of the unnotched bar, which the notch only
      // lowers away from it by adding compliance), node k would reach at most
      // nominal * sum_t V_t |d N_k / dx| / 2 (UniformSeparationPerStress). The largest of
      // these over all nodes is the threshold: only a node where the stress concentrates
      // above the nominal can cross it.
      const std::vector<double> uniform = UniformSeparationPerStress(bar, 0);
      const double threshold = nominal * *std::max_element(uniform.begin(), uniform.end());
      criterion->SetCriterionToSeparationTensor();
      criterion->SetInputArrayToProcess(
        0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "SeparationTensor");
      criterion->SetThreshold(threshold);
      std::cout << "separation tensor threshold " << threshold << " N (nominal " << nominal
                << " Pa)\n";
    }
    criterion->Update();
    vtkDataSet* out = criterion->GetOutput();
    vtkDataArray* candidate = out->GetPointData()->GetArray("FractureCandidate");
    vtkDataArray* normal = out->GetPointData()->GetArray("FractureNormal");
    double farthest = 0.0, worstAxis = 1.0, best = -1e300, bestX[3] = { 0, 0, 0 }, bestAxis = 0;
    vtkDataArray* margins = out->GetPointData()->GetArray("FractureMargin");
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
    {
      if (margins->GetTuple1(p) > best)
      {
        best = margins->GetTuple1(p);
        out->GetPoint(p, bestX);
        bestAxis = std::abs(out->GetPointData()->GetArray("FractureNormal")->GetComponent(p, 0));
      }
    }
    const double bestDistance = std::hypot(bestX[0] - root[0], bestX[2] - root[2]);
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
    {
      if (candidate->GetTuple1(p) == 0)
      {
        continue;
      }
      const double* x = out->GetPoint(p);
      farthest = std::max(farthest, std::hypot(x[0] - root[0], x[2] - root[2]));
      worstAxis = std::min(worstAxis, std::abs(normal->GetComponent(p, 0)));
    }
    std::cout << (kind ? "max principal stress" : "separation tensor") << ": "
              << criterion->GetNumberOfCandidates() << " candidates, farthest " << farthest
              << " m from the notch root, smallest |normal . x| " << worstAxis << "; worst node "
              << bestDistance << " m from the root, |normal . x| " << bestAxis << ", worst margin "
              << criterion->GetWorstMargin() << "\n";
    ok &= criterion->GetNumberOfCandidates() > 0 && farthest < 0.006 && worstAxis > 0.8 &&
      bestDistance < 0.006 && bestAxis > 0.95;
  }
  if (!ok)
  {
    std::cerr << "ERROR: the candidates are not at the notch root with normals along the bar\n";
    return EXIT_FAILURE;
  }

  // Picture: the bar coloured by the max principal criterion's margin, candidates as lines
  // along their normals.
  vtkDataSet* tagged = criterion->GetOutput();

  // The colour map spans [-threshold, worst margin]: the threshold is 2 x nominal (by hand,
  // above); away from the notch the bar is in uniaxial tension at the nominal stress (at most:
  // the notch only adds compliance), so its margin, the picture's far-field colour, is
  // -nominal: on average to 1 %, on every node there to 8 % (the linear tets' cell stresses,
  // averaged to the nodes, scatter by 6 % on this coarse mesh: one colour band); the worst
  // margin, the map's red end, is the largest FractureMargin, the notch root's peak less
  // the threshold: a concentration over the net section's stress (4/3 nominal) between 1.5
  // and 4, what a V notch gives on a mesh this coarse (measured 1.9).
  {
    vtkDataArray* margins = tagged->GetPointData()->GetArray("FractureMargin");
    double lo = 1e300, hi = -1e300, sum = 0.0, dataMin = 1e300, dataMax = -1e300;
    vtkIdType n = 0;
    for (vtkIdType p = 0; p < tagged->GetNumberOfPoints(); ++p)
    {
      const double x = tagged->GetPoint(p)[0], m = margins->GetTuple1(p);
      dataMin = std::min(dataMin, m);
      dataMax = std::max(dataMax, m);
      if (std::abs(x - L / 2) > 0.04 && x > 0.02 && x < L - 0.02)
      {
        lo = std::min(lo, m);
        hi = std::max(hi, m);
        sum += m;
        ++n;
      }
    }
    const double peak = criterion->GetWorstMargin() + criterion->GetThreshold();
    const double net = nominal * H / (H - 0.005);
    std::cout << "colour range [" << -criterion->GetThreshold() << ", "
              << criterion->GetWorstMargin() << "] Pa, data [" << dataMin << ", " << dataMax
              << "]; far field (" << n << " nodes): margin " << sum / n / nominal
              << " x nominal, from " << lo / nominal << " to " << hi / nominal
              << "; notch root peak " << peak / net << " x the net section's stress\n";
    if (!fracture_test::Near("threshold", criterion->GetThreshold(), 2.0 * nominal, 1e-12) ||
      !fracture_test::Near(
        "worst margin = largest FractureMargin", dataMax, criterion->GetWorstMargin(), 1e-12) ||
      !fracture_test::Check(n > 50 && std::abs(sum / n + nominal) < 0.01 * nominal &&
          lo > -1.08 * nominal && hi < -0.92 * nominal,
        "the far field's margin is -nominal (uniaxial tension at the nominal stress)") ||
      !fracture_test::Check(peak > 1.5 * net && peak < 4.0 * net,
        "the notch root's peak is a V notch's concentration over the net section"))
    {
      return EXIT_FAILURE;
    }
  }
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(tagged);
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.667, 0.0);
  lut->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(surface->GetOutputPort());
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("FractureMargin");
  mapper->SetScalarRange(-criterion->GetThreshold(), criterion->GetWorstMargin());
  mapper->SetLookupTable(lut);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkPoints> seeds;
  vtkNew<vtkDoubleArray> directions;
  directions->SetNumberOfComponents(3);
  for (vtkIdType p = 0; p < tagged->GetNumberOfPoints(); ++p)
  {
    if (tagged->GetPointData()->GetArray("FractureCandidate")->GetTuple1(p) != 0)
    {
      const double* x = tagged->GetPoint(p);
      seeds->InsertNextPoint(x[0], std::min(x[1], 0.0) - 0.0005, x[2]);
      directions->InsertNextTuple(tagged->GetPointData()->GetArray("FractureNormal")->GetTuple3(p));
    }
  }
  vtkNew<vtkPolyData> seedData;
  seedData->SetPoints(seeds);
  seedData->GetPointData()->SetVectors(directions);
  vtkSmartPointer<vtkActor> glyphActor = fracture_test::LineGlyphs(seedData, 0.004, 2.0);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->AddActor(glyphActor);
  renderer->SetBackground(1, 1, 1);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(500, 300);
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(L / 2, 0.0, H / 2);
  camera->SetPosition(L / 2 + 0.02, -0.12, H / 2 + 0.06);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  window->Render();
  return fracture_test::CompareWithBaseline(argc, argv, window, interactor);
}
