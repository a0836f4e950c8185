// vtkElasticStress on a block of tets under homogeneous deformations with closed-form
// answers, nodal-force balance, the separation tensor, and the mesh-level energy gradient.
#include "FractureTestHelpers.h"
#include "vtkElasticStress.h"

#include "vtkCellData.h"
#include "vtkCellTypeSource.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkMath.h"
#include "vtkPointData.h"

#include <functional>

using namespace fracture_test;

namespace
{
const double E = 2.0e9, Nu = 0.25;
const double Lambda = E * Nu / ((1 + Nu) * (1 - 2 * Nu)), Mu = E / (2 * (1 + Nu));

vtkSmartPointer<vtkUnstructuredGrid> Block(int n)
{
  vtkNew<vtkCellTypeSource> source;
  source->SetCellType(VTK_TETRA);
  source->SetBlocksDimensions(n, n, n);
  source->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  source->Update();
  return source->GetOutput();
}

// Displacement u(X) = map(X) - X.
void Displace(vtkUnstructuredGrid* grid, const std::function<void(const double*, double*)>& map)
{
  vtkNew<vtkDoubleArray> u;
  u->SetName("Displacement");
  u->SetNumberOfComponents(3);
  u->SetNumberOfTuples(grid->GetNumberOfPoints());
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
  {
    double X[3], x[3];
    grid->GetPoint(i, X);
    map(X, x);
    u->SetTuple3(i, x[0] - X[0], x[1] - X[1], x[2] - X[2]);
  }
  grid->GetPointData()->AddArray(u);
}

double MaxRelative(vtkDataArray* a, const double* expected, double scale)
{
  double worst = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int k = 0; k < a->GetNumberOfComponents(); ++k)
    {
      worst = std::max(worst, std::abs(a->GetComponent(i, k) - expected[k]) / scale);
    }
  }
  return worst;
}

bool Interior(const double* X, int n)
{
  for (int k = 0; k < 3; ++k)
  {
    if (X[k] < 1e-9 || X[k] > n - 1e-9)
    {
      return false;
    }
  }
  return true;
}

// Largest eigenvalue and its eigenvector of a 6-component symmetric tensor.
double LargestEigen(const double* s, double direction[3])
{
  double A[3][3] = { { s[0], s[3], s[5] }, { s[3], s[1], s[4] }, { s[5], s[4], s[2] } };
  double* rows[3] = { A[0], A[1], A[2] };
  double w[3], V[3][3];
  double* vrows[3] = { V[0], V[1], V[2] };
  vtkMath::Jacobi(rows, w, vrows); // descending, eigenvectors in columns
  for (int k = 0; k < 3; ++k)
  {
    direction[k] = V[k][0];
  }
  return w[0];
}
}

int TestElasticStress(int, char*[])
{
  bool ok = true;
  const int n = 4;
  vtkNew<vtkElasticStress> stress;
  stress->SetYoungsModulus(E);
  stress->SetPoissonRatio(Nu);

  // Uniaxial tension along x: Green strain diag(e, -nu e, -nu e) makes S = diag(E e, 0, 0)
  // exactly for St. Venant-Kirchhoff; every output equals its closed form.
  {
    const double e = 0.002, l1 = std::sqrt(1 + 2 * e), l2 = std::sqrt(1 - 2 * Nu * e);
    auto grid = Block(n);
    Displace(grid,
      [&](const double* X, double* x)
      {
        x[0] = l1 * X[0];
        x[1] = l2 * X[1];
        x[2] = l2 * X[2];
      });
    stress->SetInputData(grid);
    ok &= Check(stress->GetExecutive()->Update() == 1, "uniaxial: succeeds");
    vtkUnstructuredGrid* out = stress->GetOutput();
    vtkCellData* cd = out->GetCellData();
    const double J = l1 * l2 * l2, S11 = E * e, s11 = l1 * l1 * S11 / J;
    const double F[9] = { l1, 0, 0, 0, l2, 0, 0, 0, l2 };
    const double strain[6] = { e, -Nu * e, -Nu * e, 0, 0, 0 };
    const double pk2[6] = { S11, 0, 0, 0, 0, 0 };
    const double cauchy[6] = { s11, 0, 0, 0, 0, 0 };
    const double principal[3] = { s11, 0, 0 };
    const double vonMises = s11;
    const double volumeRatio = J;
    ok &= Check(MaxRelative(cd->GetArray("DeformationGradient"), F, 1.0) < 1e-12, "F");
    ok &= Check(MaxRelative(cd->GetArray("GreenStrain"), strain, e) < 1e-9, "GreenStrain");
    ok &= Check(MaxRelative(cd->GetArray("PK2Stress"), pk2, S11) < 1e-10, "PK2Stress");
    ok &= Check(MaxRelative(cd->GetArray("CauchyStress"), cauchy, s11) < 1e-10, "CauchyStress");
    ok &= Check(
      MaxRelative(cd->GetArray("PrincipalStresses"), principal, s11) < 1e-10, "PrincipalStresses");
    ok &= Check(
      MaxRelative(cd->GetArray("MaxPrincipalStress"), &s11, s11) < 1e-10, "MaxPrincipalStress");
    ok &= Check(MaxRelative(cd->GetArray("VonMisesStress"), &vonMises, s11) < 1e-10, "VonMises");
    ok &= Check(MaxRelative(cd->GetArray("VolumeRatio"), &volumeRatio, 1.0) < 1e-12, "J");
    vtkDataArray* dir = cd->GetArray("MaxPrincipalDirection");
    for (vtkIdType c = 0; c < dir->GetNumberOfTuples(); ++c)
    {
      ok &= Check(std::abs(std::abs(dir->GetComponent(c, 0)) - 1.0) < 1e-12, "direction is x");
    }

    // Forces: zero sum over the body; zero at interior nodes (a homogeneous stress);
    // the separation tensor at interior nodes opens across x.
    vtkPointData* pd = out->GetPointData();
    vtkDataArray* f = pd->GetArray("NodalForce");
    vtkDataArray* ft = pd->GetArray("TensileForce");
    vtkDataArray* fc = pd->GetArray("CompressiveForce");
    vtkDataArray* sep = pd->GetArray("SeparationTensor");
    double fmax = 0.0, sum[3] = { 0, 0, 0 }, interiorMax = 0.0, split = 0.0;
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
    {
      for (int k = 0; k < 3; ++k)
      {
        fmax = std::max(fmax, std::abs(f->GetComponent(p, k)));
        sum[k] += f->GetComponent(p, k);
        split = std::max(
          split, std::abs(ft->GetComponent(p, k) + fc->GetComponent(p, k) - f->GetComponent(p, k)));
        if (Interior(out->GetPoint(p), n))
        {
          interiorMax = std::max(interiorMax, std::abs(f->GetComponent(p, k)));
        }
      }
      if (Interior(out->GetPoint(p), n))
      {
        double direction[3];
        const double value = LargestEigen(sep->GetTuple(p), direction);
        ok &= Check(value > 0.0 && std::abs(std::abs(direction[0]) - 1.0) < 1e-9,
          "separation tensor opens across the tension axis at interior nodes");
      }
    }
    ok &= Check(fmax > 0.0, "forces are not zero");
    ok &= Check(std::abs(sum[0]) + std::abs(sum[1]) + std::abs(sum[2]) < 1e-12 * fmax,
      "nodal forces sum to zero");
    ok &= Check(interiorMax < 1e-12 * fmax, "no force at interior nodes of a linear field");
    ok &= Check(split < 1e-12 * fmax, "tensile + compressive = nodal force");
  }

  // Uniform compression: no positive separation eigenvalue at interior nodes. (At surface
  // nodes the paper's tensor does open along the normal: the compressive element forces add
  // up there into a net push that m(sum f-) counts more than the sum of the m(f-).)
  // Rigid rotation plus translation: nothing anywhere (round-off of a stress-free state).
  const double t = vtkMath::Pi() / 6;
  for (int motion = 0; motion < 2; ++motion)
  {
    auto grid = Block(n);
    Displace(grid,
      [&](const double* X, double* x)
      {
        if (motion == 0)
        {
          for (int k = 0; k < 3; ++k)
          {
            x[k] = 0.995 * X[k];
          }
        }
        else
        {
          x[0] = std::cos(t) * X[0] - std::sin(t) * X[1] + 3.0;
          x[1] = std::sin(t) * X[0] + std::cos(t) * X[1] - 1.0;
          x[2] = X[2] + 0.5;
        }
      });
    stress->SetInputData(grid);
    stress->Update();
    vtkUnstructuredGrid* out = stress->GetOutput();
    vtkDataArray* sep = out->GetPointData()->GetArray("SeparationTensor");
    vtkDataArray* f = out->GetPointData()->GetArray("CompressiveForce");
    // Forces of a unit-sized block scale with Mu; round-off is far below 1e-9 of that.
    double fmax = 0.0, worst = -1e300;
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
    {
      double direction[3];
      fmax = std::max(fmax, vtkMath::Norm(f->GetTuple3(p)));
      if (motion == 1 || Interior(out->GetPoint(p), n))
      {
        worst = std::max(worst, LargestEigen(sep->GetTuple(p), direction));
      }
    }
    std::cout << (motion ? "rigid motion" : "uniform compression")
              << ": largest separation eigenvalue " << worst << " (compressive force scale " << fmax
              << ")\n";
    ok &= Check(worst <= 1e-9 * Mu, "no positive separation eigenvalue");
    ok &= Check(motion == 1 || fmax > 1e-4 * Mu, "compression makes forces");
    if (motion == 1)
    {
      double range[2];
      out->GetCellData()->GetArray("VonMisesStress")->GetRange(range);
      ok &= Check(range[1] < 1e-6 * Mu * 1e-6, "rigid motion: no StVK stress");
    }
  }

  // Mesh-level energy gradient: NodalForce = -d(sum V0 W)/dx by central differences.
  {
    auto grid = Block(2);
    std::vector<double> u(3 * grid->GetNumberOfPoints());
    for (std::size_t i = 0; i < u.size(); ++i)
    {
      u[i] = 0.01 * std::sin(1.7 * i + 0.3);
    }
    vtkNew<vtkDoubleArray> ua;
    ua->SetName("Displacement");
    ua->SetNumberOfComponents(3);
    ua->SetNumberOfTuples(grid->GetNumberOfPoints());
    grid->GetPointData()->AddArray(ua);
    auto energy = [&]()
    {
      for (std::size_t i = 0; i < u.size(); ++i)
      {
        ua->SetValue(i, u[i]);
      }
      ua->Modified();
      stress->SetInputData(grid);
      stress->Update();
      vtkDataArray* strain = stress->GetOutput()->GetCellData()->GetArray("GreenStrain");
      double total = 0.0;
      for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
      {
        const double* s = strain->GetTuple6(c);
        const double tr = s[0] + s[1] + s[2];
        const double EE =
          s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + 2 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]);
        double x[4][3];
        total += fracture_test::TetCorners(grid, c, x) * (Mu * EE + 0.5 * Lambda * tr * tr);
      }
      return total;
    };
    energy();
    vtkNew<vtkDoubleArray> force;
    force->DeepCopy(stress->GetOutput()->GetPointData()->GetArray("NodalForce"));
    double worst = 0.0, fmax = 0.0;
    for (std::size_t i = 0; i < u.size(); ++i)
    {
      const double h = 1e-7, keep = u[i];
      u[i] = keep + h;
      const double ep = energy();
      u[i] = keep - h;
      const double em = energy();
      u[i] = keep;
      const double fi = force->GetValue(i);
      worst = std::max(worst, std::abs(-(ep - em) / (2 * h) - fi));
      fmax = std::max(fmax, std::abs(fi));
    }
    std::cout << "energy gradient: worst difference " << worst << " of " << fmax << "\n";
    ok &= Check(worst < 1e-6 * fmax, "NodalForce is minus the energy gradient");
  }

  // Output switches remove their arrays.
  {
    auto grid = Block(1);
    Displace(grid, [](const double* X, double* x) { std::copy(X, X + 3, x); });
    stress->SetInputData(grid);
    stress->ComputeDeformationGradientOff();
    stress->ComputeSeparationTensorOff();
    stress->ComputeNodalForcesOff();
    stress->Update();
    vtkUnstructuredGrid* out = stress->GetOutput();
    ok &= Check(!out->GetCellData()->GetArray("DeformationGradient") &&
        !out->GetPointData()->GetArray("SeparationTensor") &&
        !out->GetPointData()->GetArray("NodalForce") &&
        !out->GetPointData()->GetArray("TensileForce") &&
        out->GetCellData()->GetArray("CauchyStress") &&
        out->GetPointData()->GetArray("Displacement"),
      "output switches");
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
