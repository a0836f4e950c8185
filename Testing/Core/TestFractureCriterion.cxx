// Every criterion on hand-computed stress states: values, plane normals, and compression.
#include "FractureCriterion.h"
#include "KernelTest.h"

#include <algorithm>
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

  // Hydrostatic compression: no tension, no shear. s1 = s2 = s3 = -4, so the largest
  // eigenvalue is exactly -4 (below any positive threshold); Mohr-Coulomb -4 + 0.1 * 4.
  const double hydro[6] = { -4, -4, -4, 0, 0, 0 };
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::MaxPrincipalStress, hydro, n), -4.0, 1e-14);
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::SeparationTensor, hydro, n), -4.0, 1e-14);
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::VonMises, hydro, n), 0.0, 1e-13);
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::Tresca, hydro, n), 0.0, 1e-13);
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::MohrCoulomb, hydro, n, 0.1), -3.6, 1e-13);
  // Uniaxial compression -10 along x: eigenvalues 0, 0, -10 with v3 = x. Max principal is
  // exactly 0 (normal in the yz plane); Mohr-Coulomb 0 - 0.1 (-10) = 1 with its normal at
  // 45 deg + phi / 2 from v3 = x, sin phi = 0.9 / 1.1; Tresca and von Mises 10.
  const double compression[6] = { -10, 0, 0, 0, 0, 0 };
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::MaxPrincipalStress, compression, n), 0.0, 1e-14);
  FRACTURE_CHECK_NEAR(Along(n, 1, 0, 0), 0.0, 1e-14);
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::SeparationTensor, compression, n), 0.0, 1e-14);
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::MohrCoulomb, compression, n, 0.1), 1.0, 1e-13);
  FRACTURE_CHECK_NEAR(Along(n, 1, 0, 0), std::cos(M_PI / 4 + phi / 2), 1e-12);
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::Tresca, compression, n), 10.0, 1e-13);
  FRACTURE_CHECK_NEAR(Along(n, 1, 0, 0), r2, 1e-13); // (v1 + v3) / sqrt 2, v3 = x
  FRACTURE_CHECK_NEAR(Evaluate(Criterion::VonMises, compression, n), 10.0, 1e-13);

  // A general state with shear in every component: sigma = Q diag(6, 1, -3) Q^T, Q the
  // rotation by 90 degrees about (1, 1, 1) / sqrt 3, whose columns are (1, 1 + r3, 1 - r3) / 3
  // and its cyclic shifts (r3 = sqrt 3): every criterion's value from 6, 1, -3 and the normal
  // from the columns q1 (of 6) and q3 (of -3).
  {
    const double r3 = std::sqrt(3.0);
    const double q[3][3] = { { 1.0 / 3, (1 + r3) / 3, (1 - r3) / 3 },
      { (1 - r3) / 3, 1.0 / 3, (1 + r3) / 3 }, { (1 + r3) / 3, (1 - r3) / 3, 1.0 / 3 } };
    const double d[3] = { 6.0, 1.0, -3.0 };
    double full[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        for (int k = 0; k < 3; ++k)
        {
          full[i][j] += q[k][i] * q[k][j] * d[k]; // q[k] is the k-th eigenvector
        }
      }
    }
    const double general[6] = { full[0][0], full[1][1], full[2][2], full[0][1], full[1][2],
      full[0][2] };
    const double* q1 = q[0];
    const double* q3 = q[2];
    FRACTURE_CHECK_NEAR(Evaluate(Criterion::MaxPrincipalStress, general, n), 6.0, 1e-13);
    FRACTURE_CHECK_NEAR(Along(n, q1[0], q1[1], q1[2]), 1.0, 1e-13);
    FRACTURE_CHECK_NEAR(Evaluate(Criterion::SeparationTensor, general, n), 6.0, 1e-13);
    FRACTURE_CHECK_NEAR(Along(n, q1[0], q1[1], q1[2]), 1.0, 1e-13);
    FRACTURE_CHECK_NEAR(Evaluate(Criterion::VonMises, general, n), std::sqrt(61.0), 1e-13);
    FRACTURE_CHECK_NEAR(Along(n, q1[0], q1[1], q1[2]), r2, 1e-12);
    FRACTURE_CHECK_NEAR(Along(n, q3[0], q3[1], q3[2]), r2, 1e-12);
    FRACTURE_CHECK_NEAR(Evaluate(Criterion::Tresca, general, n), 9.0, 1e-13);
    FRACTURE_CHECK_NEAR(Along(n, q1[0], q1[1], q1[2]), r2, 1e-12);
    FRACTURE_CHECK_NEAR(Along(n, q3[0], q3[1], q3[2]), r2, 1e-12);
    FRACTURE_CHECK_NEAR(Evaluate(Criterion::MohrCoulomb, general, n, 0.25), 6.75, 1e-13);
    const double angle = M_PI / 4 + 0.5 * std::asin(0.75 / 1.25); // from q3
    FRACTURE_CHECK_NEAR(Along(n, q1[0], q1[1], q1[2]), std::sin(angle), 1e-12);
    FRACTURE_CHECK_NEAR(Along(n, q3[0], q3[1], q3[2]), std::cos(angle), 1e-12);
  }

  // The 9-component form gives the same tensor.
  const double full[9] = { 1, 2, 3, 2, 5, 6, 3, 6, 9 };
  double sym[6];
  SymmetricPart(full, sym);
  FRACTURE_CHECK(
    sym[0] == 1 && sym[1] == 5 && sym[2] == 9 && sym[3] == 2 && sym[4] == 6 && sym[5] == 3);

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
          FRACTURE_CHECK_NEAR(normals[3 * i] * normals[3 * i] +
              normals[3 * i + 1] * normals[3 * i + 1] + normals[3 * i + 2] * normals[3 * i + 2],
            1.0, 1e-12);
          continue;
        }
        FRACTURE_CHECK_NEAR(dot, 1.0, 1e-9);
      }
    }
  }

  // Component orders: by layout, and from names (order[k]: the input component of VTK's k).
  {
    int order[6];
    const int vtk[6] = { 0, 1, 2, 3, 4, 5 }, abaqus[6] = { 0, 1, 2, 3, 5, 4 },
              voigt[6] = { 0, 1, 2, 5, 3, 4 };
    SymmetricTensorOrder(TensorLayout::VTK, order);
    FRACTURE_CHECK(std::equal(order, order + 6, vtk));
    SymmetricTensorOrder(TensorLayout::Abaqus, order);
    FRACTURE_CHECK(std::equal(order, order + 6, abaqus));
    SymmetricTensorOrder(TensorLayout::Voigt, order);
    FRACTURE_CHECK(std::equal(order, order + 6, voigt));
    const char* const s11[6] = { "S11", "S22", "S33", "S12", "S13", "S23" };
    FRACTURE_CHECK(
      SymmetricTensorOrderFromNames(s11, order) && std::equal(order, order + 6, abaqus));
    const char* const sxx[6] = { "Stress_XX", "stress_yy", "Szz", "s-yz", "sxz", "SXY" };
    FRACTURE_CHECK(
      SymmetricTensorOrderFromNames(sxx, order) && std::equal(order, order + 6, voigt));
    const char* const zx[6] = { "XX", "YY", "ZZ", "XY", "YZ", "ZX" }; // CalculiX
    FRACTURE_CHECK(SymmetricTensorOrderFromNames(zx, order) && std::equal(order, order + 6, vtk));
    // Not six distinct pairs: a repeat, a word, a missing name, a single axis.
    const char* const bad[4][6] = { { "XX", "YY", "ZZ", "XY", "YX", "XZ" },
      { "XX", "YY", "ZZ", "XY", "YZ", "Energy" }, { "XX", "YY", "ZZ", "XY", "YZ", nullptr },
      { "X", "YY", "ZZ", "XY", "YZ", "XZ" } };
    for (const auto& names : bad)
    {
      int untouched[6] = { 9, 9, 9, 9, 9, 9 };
      FRACTURE_CHECK(!SymmetricTensorOrderFromNames(names, untouched) && untouched[0] == 9);
    }
  }
  return FRACTURE_TEST_RESULT();
}
