// The vectorised batch kernel against the scalar EvaluateTet, output by output, on random
// tets (small and large strains, inverted deformed tets, with and without damping), on states
// with repeated principal stresses (where the batch falls back to the scalar solver), on bad
// reference tets, and on partly filled batches.
#include "ElasticityBatch.h"
#include "KernelTest.h"

#include <algorithm>
#include <random>
#include <vector>

using namespace fracture;

namespace
{
struct Tet
{
  double X[4][3], x[4][3], v[4][3];
};

double MaxAbs(const Matrix3& A)
{
  return A.cwiseAbs().maxCoeff();
}

// Every output of lane l against EvaluateTet of the same tet, relative to the tet's largest
// stress (or strain, for the kinematic outputs). Stresses also get an absolute floor of
// 1e-4 (lambda + 2 mu): near rest (a rigid rotation) they are round-off of terms of size
// mu |C|, which the two kernels round differently.
void CompareLane(const TetBatch& b, int l, const Tet& t, const ElasticMaterial& m, bool damped,
  MaterialLaw law = MaterialLaw::StVenantKirchhoff)
{
  Matrix3 DmInv;
  double V0;
  ReferenceShape(t.X[0], t.X[1], t.X[2], t.X[3], DmInv, V0);
  const double* xp[4] = { t.x[0], t.x[1], t.x[2], t.x[3] };
  const double* vp[4] = { t.v[0], t.v[1], t.v[2], t.v[3] };
  TetStress s;
  EvaluateTet(DmInv, V0, xp, damped ? vp : nullptr, m, law, s);
  FRACTURE_CHECK(b.Status[l] == TetEvaluated);
  const double tolerance = 1e-11;
  const double floor = 1e-4 * (m.Lambda + 2.0 * m.Mu);
  const double stress = std::max(MaxAbs(s.Cauchy), MaxAbs(s.PK2)) + floor;
  const double force =
    std::max(s.Tensile.cwiseAbs().maxCoeff(), s.Compressive.cwiseAbs().maxCoeff()) + floor * V0;
  double sym[6];
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      FRACTURE_CHECK_NEAR(b.F[3 * i + j][l], s.F(i, j), tolerance * MaxAbs(s.F));
    }
  }
  StoreSymmetric(s.GreenStrain, sym);
  for (int k = 0; k < 6; ++k)
  {
    FRACTURE_CHECK_NEAR(b.GreenStrain[k][l], sym[k], tolerance * (MaxAbs(s.GreenStrain) + 1e-4));
  }
  StoreSymmetric(s.PK2, sym);
  for (int k = 0; k < 6; ++k)
  {
    FRACTURE_CHECK_NEAR(b.PK2[k][l], sym[k], tolerance * stress);
  }
  StoreSymmetric(s.Cauchy, sym);
  for (int k = 0; k < 6; ++k)
  {
    FRACTURE_CHECK_NEAR(b.Cauchy[k][l], sym[k], tolerance * stress);
  }
  for (int k = 0; k < 3; ++k)
  {
    FRACTURE_CHECK_NEAR(b.Principal[k][l], s.Principal(k), tolerance * stress);
  }
  // The direction of the largest principal stress, up to sign, where it is defined.
  if (s.Principal(0) - s.Principal(1) > 1e-6 * stress)
  {
    const double alignment = std::abs(b.Direction[0][l] * s.Directions(0, 0) +
      b.Direction[1][l] * s.Directions(1, 0) + b.Direction[2][l] * s.Directions(2, 0));
    FRACTURE_CHECK_NEAR(alignment, 1.0, 1e-9);
  }
  FRACTURE_CHECK_NEAR(b.J[l], s.J, tolerance * std::max(1.0, std::abs(s.J)));
  FRACTURE_CHECK_NEAR(b.Volume[l], V0, tolerance * std::abs(V0));
  for (int k = 0; k < 4; ++k)
  {
    double expected[6] = { 0, 0, 0, 0, 0, 0 };
    AddOuterOverNorm(s.Tensile.col(k).data(), 1.0, expected);
    AddOuterOverNorm(s.Compressive.col(k).data(), -1.0, expected);
    for (int i = 0; i < 3; ++i)
    {
      FRACTURE_CHECK_NEAR(b.Tensile[k][i][l], s.Tensile(i, k), tolerance * force);
      FRACTURE_CHECK_NEAR(b.Compressive[k][i][l], s.Compressive(i, k), tolerance * force);
    }
    for (int i = 0; i < 6; ++i)
    {
      FRACTURE_CHECK_NEAR(b.MDifference[k][i][l], expected[i], tolerance * force);
    }
  }
}

void Load(TetBatch& b, int l, const Tet& t, const ElasticMaterial& m)
{
  for (int k = 0; k < 4; ++k)
  {
    for (int i = 0; i < 3; ++i)
    {
      b.Reference[k][i][l] = t.X[k][i];
      b.World[k][i][l] = t.x[k][i];
      b.Velocity[k][i][l] = t.v[k][i];
    }
  }
  b.Lambda[l] = m.Lambda;
  b.Mu[l] = m.Mu;
  b.Phi[l] = m.Phi;
  b.Psi[l] = m.Psi;
}

// x = A X + c for every vertex.
Tet Deformed(const double X[4][3], const Matrix3& A, const Matrix3& Adot)
{
  Tet t;
  for (int k = 0; k < 4; ++k)
  {
    const Vector3 Xk(X[k][0], X[k][1], X[k][2]);
    const Vector3 y = A * Xk, w = Adot * Xk;
    for (int i = 0; i < 3; ++i)
    {
      t.X[k][i] = X[k][i];
      t.x[k][i] = y(i) + 0.25 * i;
      t.v[k][i] = w(i) - 0.5;
    }
  }
  return t;
}
}

int main()
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  ElasticMaterial m = MaterialFromYoungPoisson(70e9, 0.22);
  m.Phi = 3e4;
  m.Psi = 6e4;

  // Random tets: reference shapes from perturbed corners, deformations from mild (1e-4) to
  // large (0.5, some inverted), each batch partly filled once.
  const double corner[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  int inverted = 0, evaluatedTets = 0;
  for (const bool damped : { false, true })
  {
    for (int round = 0; round < 40; ++round)
    {
      const double amplitude = round % 4 == 0 ? 0.5 : (round % 4 == 1 ? 0.05 : 1e-4);
      const int count = round == 3 ? 3 : TetBatchWidth;
      TetBatch b;
      std::vector<Tet> tets;
      for (int l = 0; l < count; ++l)
      {
        double X[4][3];
        for (int k = 0; k < 4; ++k)
        {
          for (int i = 0; i < 3; ++i)
          {
            X[k][i] = corner[k][i] + 0.2 * unit(random);
          }
        }
        Matrix3 A = Matrix3::Identity(), Adot;
        for (int i = 0; i < 9; ++i)
        {
          A(i) += amplitude * unit(random);
          Adot(i) = unit(random);
        }
        if (round % 4 == 0 && l == 0)
        {
          A.col(0) = -A.col(0); // an inverted deformed tet: finite, and the same as scalar
        }
        tets.push_back(Deformed(X, A, Adot));
        inverted += A.determinant() <= 0.0 ? 1 : 0;
        Load(b, l, tets.back(), m);
      }
      EvaluateBatch(b, count, MaterialLaw::StVenantKirchhoff, damped, true);
      for (int l = 0; l < count; ++l)
      {
        CompareLane(b, l, tets[l], m, damped);
        ++evaluatedTets;
      }
    }
  }
  FRACTURE_CHECK(inverted >= 10);
  FRACTURE_CHECK(evaluatedTets == 2 * (39 * TetBatchWidth + 3));

  // Repeated principal stresses (rest, hydrostatic, uniaxial, a rotation) next to general
  // states in one batch: the scalar fallback lanes and the vector lanes both match.
  {
    const double X[4][3] = { { 0.1, 0.0, 0.2 }, { 1.1, 0.1, 0.0 }, { 0.0, 0.9, 0.1 },
      { 0.2, 0.1, 1.3 } };
    const Matrix3 zero = Matrix3::Zero();
    std::vector<Matrix3> states = { Matrix3::Identity(), 1.01 * Matrix3::Identity(),
      0.98 * Matrix3::Identity(), Eigen::Vector3d(1.02, 1.0, 1.0).asDiagonal(),
      Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix(),
      Eigen::Vector3d(1.02, 1.01, 0.99).asDiagonal(), Eigen::Vector3d(0.99, 1.0, 1.0).asDiagonal(),
      (Matrix3() << 1.0, 0.01, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0).finished() };
    TetBatch b;
    std::vector<Tet> tets;
    for (int l = 0; l < TetBatchWidth; ++l)
    {
      tets.push_back(Deformed(X, states[l], zero));
      Load(b, l, tets.back(), m);
    }
    EvaluateBatch(b, TetBatchWidth, MaterialLaw::StVenantKirchhoff, false, true);
    for (int l = 0; l < TetBatchWidth; ++l)
    {
      CompareLane(b, l, tets[l], m, false);
    }
    // At rest: no stress, no force, up to round-off (1e-15 of Young's modulus).
    FRACTURE_CHECK_NEAR(b.Principal[0][0], 0.0, 1e-4);
    FRACTURE_CHECK_NEAR(b.Tensile[1][0][0], 0.0, 1e-4);
  }

  // The other laws run the scalar kernel lane by lane: the same results, the same flags.
  for (const MaterialLaw law : { MaterialLaw::Linear, MaterialLaw::Corotated })
  {
    TetBatch b;
    std::vector<Tet> tets;
    for (int l = 0; l < 5; ++l)
    {
      Matrix3 A = Matrix3::Identity();
      for (int i = 0; i < 9; ++i)
      {
        A(i) += 0.05 * unit(random);
      }
      tets.push_back(Deformed(corner, A, Matrix3::Identity()));
      Load(b, l, tets.back(), m);
    }
    EvaluateBatch(b, 5, law, true, true);
    for (int l = 0; l < 5; ++l)
    {
      CompareLane(b, l, tets[l], m, true, law);
    }
  }

  // Bad reference tets are flagged, not evaluated: a flat one and an inverted one.
  for (const MaterialLaw law : { MaterialLaw::StVenantKirchhoff, MaterialLaw::Corotated })
  {
    TetBatch b;
    Tet flat = Deformed(corner, Matrix3::Identity(), Matrix3::Zero());
    for (int i = 0; i < 3; ++i)
    {
      flat.X[3][i] = 0.5 * flat.X[1][i] + 0.5 * flat.X[2][i];
    }
    Tet mirrored = Deformed(corner, Matrix3::Identity(), Matrix3::Zero());
    std::swap(mirrored.X[1], mirrored.X[2]);
    const Tet good = Deformed(corner, 1.01 * Matrix3::Identity(), Matrix3::Zero());
    Load(b, 0, flat, m);
    Load(b, 1, mirrored, m);
    Load(b, 2, good, m);
    EvaluateBatch(b, 3, law, false, true);
    FRACTURE_CHECK(b.Status[0] == TetDegenerateReference);
    FRACTURE_CHECK(b.Status[1] == TetInvertedReference);
    FRACTURE_CHECK(b.Status[2] == TetEvaluated);
  }
  return FRACTURE_TEST_RESULT();
}
