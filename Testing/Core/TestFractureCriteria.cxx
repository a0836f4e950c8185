// Every criterion on hand-computed stress states: values, plane normals, and compression.
#include "FractureCriteria.h"
#include "KernelTest.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace fracture;

namespace
{
double Evaluate(Criterion kind, const double* t, double* n, double stToSc = 0.1)
{
  CriterionParameters p;
  p.Kind = kind;
  p.TensileToCompressive = stToSc;
  return EvaluateCriterion(t, p, n);
}

// |n . e| = 1 for a unit normal along e (normals have no sign).
double Along(const double* n, double ex, double ey, double ez)
{
  return std::abs(n[0] * ex + n[1] * ey + n[2] * ez);
}
}

int main()
{
  double n[3];
  const double r2 = std::sqrt(0.5);

  // Uniaxial tension s along x.
  const double uniaxial[6] = { 5.0, 0, 0, 0, 0, 0 };
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::MaxPrincipalStress, uniaxial, n), 5.0, 1e-14);
  FRACTURE_CHECK_NEAR(Along(n, 1, 0, 0), 1.0, 1e-14);
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::SeparationTensor, uniaxial, n), 5.0, 1e-14);
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::VonMises, uniaxial, n), 5.0, 1e-13);
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::Tresca, uniaxial, n), 5.0, 1e-14);
  FRACTURE_CHECK_NEAR(n[0] * n[0], 0.5, 1e-13); // 45 degrees off x
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::MohrCoulomb, uniaxial, n), 5.0, 1e-14);

  // Pure shear tau in xy: eigenvalues tau, 0, -tau along (1, 1, 0) and (1, -1, 0).
  const double tau = 2.0;
  const double shear[6] = { 0, 0, 0, tau, 0, 0 };
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::MaxPrincipalStress, shear, n), tau, 1e-14);
  FRACTURE_CHECK_NEAR(Along(n, r2, r2, 0), 1.0, 1e-13);
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::VonMises, shear, n), std::sqrt(3.0) * tau, 1e-13);
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::Tresca, shear, n), 2 * tau, 1e-13);
  // The plane of largest shear is the xz or yz plane: normal x or y.
  FRACTURE_CHECK_NEAR(std::max(Along(n, 1, 0, 0), Along(n, 0, 1, 0)), 1.0, 1e-13);
  // Mohr-Coulomb with St / Sc = 0.1: tau + 0.1 tau; the normal between v1 and v3.
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::MohrCoulomb, shear, n, 0.1), 1.1 * tau, 1e-13);
  const double phi = std::asin(0.9 / 1.1);
  FRACTURE_CHECK_NEAR(Along(n, r2, r2, 0), std::sin(M_PI / 4 + phi / 2), 1e-12);
  // Equal strengths: Mohr-Coulomb is Tresca.
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::MohrCoulomb, shear, n, 1.0), 2 * tau, 1e-13);
  FRACTURE_CHECK_NEAR(std::max(Along(n, 1, 0, 0), Along(n, 0, 1, 0)), 1.0, 1e-12);

  // Biaxial tension 3 (x), 1 (y).
  const double biaxial[6] = { 3, 1, 0, 0, 0, 0 };
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::MaxPrincipalStress, biaxial, n), 3.0, 1e-14);
  FRACTURE_CHECK_NEAR(Along(n, 1, 0, 0), 1.0, 1e-14);
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::VonMises, biaxial, n), std::sqrt(7.0), 1e-13);
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::Tresca, biaxial, n), 3.0, 1e-14);

  // Hydrostatic compression: no tension, no shear.
  const double hydro[6] = { -4, -4, -4, 0, 0, 0 };
  FRACTURE_CHECK(Evaluate(Criterion::MaxPrincipalStress, hydro, n) < 0.0);
  FRACTURE_CHECK(Evaluate(Criterion::SeparationTensor, hydro, n) < 0.0);
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::VonMises, hydro, n), 0.0, 1e-13);
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::Tresca, hydro, n), 0.0, 1e-13);
  // Uniaxial compression: Mohr-Coulomb sees St/Sc of it, max principal nothing.
  const double compression[6] = { -10, 0, 0, 0, 0, 0 };
  FRACTURE_CHECK(Evaluate(Criterion::MaxPrincipalStress, compression, n) <= 1e-14);
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::MohrCoulomb, compression, n, 0.1), 1.0, 1e-13);

  // The 9-component form gives the same tensor.
  const double full[9] = { 1, 2, 3, 2, 5, 6, 3, 6, 9 };
  double sym[6];
  SymmetricPart(full, sym);
  FRACTURE_CHECK(sym[0] == 1 && sym[1] == 5 && sym[2] == 9 && sym[3] == 2 && sym[4] == 6 && sym[5] == 3);

  // NaN: NaN value, zero normal.
  const double bad[6] = { std::numeric_limits<double>::quiet_NaN(), 0, 0, 0, 0, 0 };
  FRACTURE_CHECK(std::isnan(Evaluate(Criterion::MaxPrincipalStress, bad, n)));
  FRACTURE_CHECK(n[0] == 0 && n[1] == 0 && n[2] == 0);
  // The vectorised EvaluateCriteria equals EvaluateCriterion tensor by tensor: random states,
  // repeated eigenvalues (hydrostatic, uniaxial, zero), a NaN, and a count that leaves a
  // partial batch.
  {
    std::mt19937 random(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<double> tensors;
    for (int i = 0; i < 45; ++i)
    {
      for (int k = 0; k < 6; ++k)
      {
        tensors.push_back(1e6 * unit(random));
      }
    }
    const double special[5][6] = { { 2e6, 2e6, 2e6, 0, 0, 0 }, { 3e6, 0, 0, 0, 0, 0 },
      { 0, 0, 0, 0, 0, 0 }, { -1e6, 2e6, 2e6, 0, 0, 0 },
      { std::numeric_limits<double>::quiet_NaN(), 0, 0, 0, 0, 0 } };
    for (const auto& t : special)
    {
      tensors.insert(tensors.begin() + 6 * 9, t, t + 6); // inside a batch, not at its start
    }
    const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(tensors.size() / 6);
    for (const Criterion kind : { Criterion::SeparationTensor, Criterion::MaxPrincipalStress,
           Criterion::VonMises, Criterion::Tresca, Criterion::MohrCoulomb })
    {
      CriterionParameters p;
      p.Kind = kind;
      p.TensileToCompressive = 0.1;
      std::vector<double> values(count), normals(3 * count);
      EvaluateCriteria(tensors.data(), count, p, values.data(), normals.data());
      for (std::ptrdiff_t i = 0; i < count; ++i)
      {
        double normal[3];
        const double expected = EvaluateCriterion(&tensors[6 * i], p, normal);
        if (std::isnan(expected))
        {
          FRACTURE_CHECK(std::isnan(values[i]));
          continue;
        }
        FRACTURE_CHECK_NEAR(values[i], expected, 1e-9 * 1e6);
        // Normals up to sign where the plane is defined (distinct eigenvalues).
        const double dot = std::abs(normals[3 * i] * normal[0] + normals[3 * i + 1] * normal[1] +
          normals[3 * i + 2] * normal[2]);
        if (i >= 9 && i < 14)
        {
          FRACTURE_CHECK_NEAR(normals[3 * i] * normals[3 * i] + normals[3 * i + 1] * normals[3 * i + 1] +
              normals[3 * i + 2] * normals[3 * i + 2],
            1.0, 1e-12);
          continue;
        }
        FRACTURE_CHECK_NEAR(dot, 1.0, 1e-9);
      }
    }
  }
  return FRACTURE_TEST_RESULT();
}
