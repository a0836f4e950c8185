#include "ElasticityBatch.h"

#include <algorithm>
#include <cmath>
#include <utility>

// The lane loop vectorises only if acos and cos have SIMD versions: glibc's libmvec (2.35+
// for acos) has them, but <math.h> declares them so only under -ffast-math, which this file
// must not use (it would drop NaN checks and reorder sums). Declaring the SIMD clones here is
// what -ffast-math would do, without its other effects; this file is built with
// -fno-math-errno (libmvec does not set errno, and nothing here reads it).
#if defined(__GLIBC__) && defined(__x86_64__) && defined(__GNUC__) &&                              \
  (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 35))
extern "C"
{
  __attribute__((simd("notinbranch"))) double acos(double) noexcept;
  __attribute__((simd("notinbranch"))) double cos(double) noexcept;
}
#endif

// One copy of the lane loop per instruction set, chosen when the library loads (ifunc), so one
// build runs AVX-512 where the CPU has it and stays portable.
#if defined(__GNUC__) && defined(__x86_64__) && defined(__linux__) && !defined(__clang__)
#define FRACTURE_TARGET_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define FRACTURE_TARGET_CLONES
#endif

namespace fracture
{
namespace
{
constexpr int W = TetBatchWidth;

// What the lane loop found, kept as doubles so the loop stays in one vector type.
constexpr double LaneEvaluated = 0.0, LaneDegenerate = 1.0, LaneInverted = 2.0,
                 LaneNeedsScalar = 3.0;

#if defined(__GNUC__)
#define FRACTURE_INLINE __attribute__((always_inline)) inline
#else
#define FRACTURE_INLINE inline
#endif
using Lane3x3 = double[3][3];

// out = A B, out = A^T B and out = A B^T for 3x3 matrices of one lane.
FRACTURE_INLINE void Multiply(const Lane3x3& A, const Lane3x3& B, Lane3x3& out)
{
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      out[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
    }
  }
}
FRACTURE_INLINE void TransposeMultiply(const Lane3x3& A, const Lane3x3& B, Lane3x3& out)
{
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      out[i][j] = A[0][i] * B[0][j] + A[1][i] * B[1][j] + A[2][i] * B[2][j];
    }
  }
}
FRACTURE_INLINE void MultiplyTranspose(const Lane3x3& A, const Lane3x3& B, Lane3x3& out)
{
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      out[i][j] = A[i][0] * B[j][0] + A[i][1] * B[j][1] + A[i][2] * B[j][2];
    }
  }
}

// The edge matrix [p1 - p0, p2 - p0, p3 - p0] of lane l's vertices p.
FRACTURE_INLINE void LaneEdges(const double (&p)[4][3][W], int l, Lane3x3& D)
{
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      D[i][j] = p[j + 1][i][l] - p[0][i][l];
    }
  }
}

// A reference tet is unusable when |det Dm| <= 1e-12 of the cube of its longest edge from
// vertex 0 (`scale` its square); squared, so the lane loop needs no square root.
inline bool DegenerateReference(double det, double scale)
{
  return !(det * det > 1e-24 * scale * scale * scale);
}

// The unit eigenvector of symmetric A (a00, a11, a22, a01, a12, a02) for its simple eigenvalue
// e: the longest cross product of two rows of A - e I (as EigenvectorOf in Elasticity.cxx).
FRACTURE_INLINE void LaneEigenvector(double a00, double a11, double a22, double a01, double a12,
  double a02, double e, double& v0, double& v1, double& v2)
{
  const double r00 = a00 - e, r11 = a11 - e, r22 = a22 - e;
  // rows r0 = (r00, a01, a02), r1 = (a01, r11, a12), r2 = (a02, a12, r22)
  const double c00 = a01 * a12 - a02 * r11, c01 = a02 * a01 - r00 * a12,
               c02 = r00 * r11 - a01 * a01;
  const double c10 = a01 * r22 - a02 * a12, c11 = a02 * a02 - r00 * r22,
               c12 = r00 * a12 - a01 * a02;
  const double c20 = r11 * r22 - a12 * a12, c21 = a12 * a02 - a01 * r22,
               c22 = a01 * a12 - r11 * a02;
  const double n0 = c00 * c00 + c01 * c01 + c02 * c02;
  const double n1 = c10 * c10 + c11 * c11 + c12 * c12;
  const double n2 = c20 * c20 + c21 * c21 + c22 * c22;
  const bool first = (n0 >= n1) & (n0 >= n2), second = !first & (n1 >= n2);
  const double x = first ? c00 : (second ? c10 : c20);
  const double y = first ? c01 : (second ? c11 : c21);
  const double z = first ? c02 : (second ? c12 : c22);
  const double n = first ? n0 : (second ? n1 : n2);
  const double s = 1.0 / std::sqrt(n > 0.0 ? n : 1.0);
  v0 = x * s;
  v1 = y * s;
  v2 = z * s;
}

// Eigenvalues of symmetric A (a00, a11, a22, a01, a12, a02) in closed form (as
// ClosedFormEigenvalues in Elasticity.cxx), descending, with the unit eigenvectors of the
// largest (v0) and of the smallest (v2, orthogonalised against v0). Returns false when two
// eigenvalues lie within 1e-6 of the largest magnitude: the eigenvectors are then
// ill-conditioned in closed form.
FRACTURE_INLINE bool LaneEigen(double s00, double s11, double s22, double s01, double s12,
  double s02, double& e0, double& e1, double& e2, double& x0, double& y0, double& z0, double& x2,
  double& y2, double& z2)
{
  const double q = (s00 + s11 + s22) * (1.0 / 3.0);
  const double b00 = s00 - q, b11 = s11 - q, b22 = s22 - q;
  const double p2 = b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * (s01 * s01 + s02 * s02 + s12 * s12);
  const double p = std::sqrt((p2 > 0.0 ? p2 : 6.0) * (1.0 / 6.0));
  const double detB =
    b00 * (b11 * b22 - s12 * s12) - s01 * (s01 * b22 - s12 * s02) + s02 * (s01 * s12 - b11 * s02);
  double r = detB / (2.0 * p * p * p);
  r = r > 1.0 ? 1.0 : r;
  r = r < -1.0 ? -1.0 : r;
  const double phi = std::acos(r) * (1.0 / 3.0);
  e0 = q + 2.0 * p * std::cos(phi);
  e2 = q + 2.0 * p * std::cos(phi + 2.0943951023931957); // + 2 pi / 3
  e1 = 3.0 * q - e0 - e2;
  const double gap = (e0 - e1) < (e1 - e2) ? (e0 - e1) : (e1 - e2);
  const double largest = std::abs(e0) > std::abs(e2) ? std::abs(e0) : std::abs(e2);
  LaneEigenvector(s00, s11, s22, s01, s12, s02, e0, x0, y0, z0);
  double u0, u1, u2;
  LaneEigenvector(s00, s11, s22, s01, s12, s02, e2, u0, u1, u2);
  const double dot = u0 * x0 + u1 * y0 + u2 * z0;
  u0 -= dot * x0;
  u1 -= dot * y0;
  u2 -= dot * z0;
  const double n2 = u0 * u0 + u1 * u1 + u2 * u2;
  const double inv2 = 1.0 / std::sqrt(n2 > 0.0 ? n2 : 1.0);
  x2 = u0 * inv2;
  y2 = u1 * inv2;
  z2 = u2 * inv2;
  return (p2 > 0.0) & (gap > 1e-6 * largest);
}

template <bool Damped>
FRACTURE_TARGET_CLONES void EvaluateLanes(TetBatch& b, double* flag)
{
#pragma omp simd
  for (int l = 0; l < W; ++l)
  {
    // Reference shape: Dm = [X1 - X0, X2 - X0, X3 - X0] = [a b c], Dm^-1 = cof(Dm)^T / det.
    double a[3], bb[3], c[3];
    for (int i = 0; i < 3; ++i)
    {
      a[i] = b.Reference[1][i][l] - b.Reference[0][i][l];
      bb[i] = b.Reference[2][i][l] - b.Reference[0][i][l];
      c[i] = b.Reference[3][i][l] - b.Reference[0][i][l];
    }
    const double bc[3] = { bb[1] * c[2] - bb[2] * c[1], bb[2] * c[0] - bb[0] * c[2],
      bb[0] * c[1] - bb[1] * c[0] };
    const double ca[3] = { c[1] * a[2] - c[2] * a[1], c[2] * a[0] - c[0] * a[2],
      c[0] * a[1] - c[1] * a[0] };
    const double ab[3] = { a[1] * bb[2] - a[2] * bb[1], a[2] * bb[0] - a[0] * bb[2],
      a[0] * bb[1] - a[1] * bb[0] };
    const double det = a[0] * bc[0] + a[1] * bc[1] + a[2] * bc[2];
    const double la = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
    const double lb = bb[0] * bb[0] + bb[1] * bb[1] + bb[2] * bb[2];
    const double lc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    const double scale = la > lb ? (la > lc ? la : lc) : (lb > lc ? lb : lc);
    const bool degenerate = DegenerateReference(det, scale);
    const double invDet = 1.0 / (degenerate ? 1.0 : det);
    double Dmi[3][3]; // Dm^-1: row j is cof(Dm) column j over det
    for (int i = 0; i < 3; ++i)
    {
      Dmi[0][i] = bc[i] * invDet;
      Dmi[1][i] = ca[i] * invDet;
      Dmi[2][i] = ab[i] * invDet;
    }
    const double V0 = det * (1.0 / 6.0); // constants multiply: a division costs a sqrt

    // F = Ds Dm^-1, C = F^T F, cof(F) (columns F1 x F2, F2 x F0, F0 x F1), J = det F.
    double F[3][3], Ds[3][3], C[3][3];
    LaneEdges(b.World, l, Ds);
    Multiply(Ds, Dmi, F);
    TransposeMultiply(F, F, C);
    double G[3][3];
    for (int k = 0; k < 3; ++k)
    {
      const int p = (k + 1) % 3, q = (k + 2) % 3;
      G[0][k] = F[1][p] * F[2][q] - F[2][p] * F[1][q];
      G[1][k] = F[2][p] * F[0][q] - F[0][p] * F[2][q];
      G[2][k] = F[0][p] * F[1][q] - F[1][p] * F[0][q];
    }
    const double J = F[0][0] * G[0][0] + F[1][0] * G[1][0] + F[2][0] * G[2][0];

    // S = lambda tr(E) I + 2 mu E = mu C + (lambda (tr C - 3) / 2 - mu) I, + damping.
    const double mu = b.Mu[l];
    double S[3][3];
    const double diagonal = 0.5 * b.Lambda[l] * (C[0][0] + C[1][1] + C[2][2] - 3.0) - mu;
    for (int m = 0; m < 3; ++m)
    {
      for (int n = 0; n < 3; ++n)
      {
        S[m][n] = mu * C[m][n] + (m == n ? diagonal : 0.0);
      }
    }
    if (Damped)
    {
      // 2 dE/dt = R + R^T with R = F^T Fdot, Fdot = Dv Dm^-1.
      double Fdot[3][3], Dv[3][3], R[3][3];
      LaneEdges(b.Velocity, l, Dv);
      Multiply(Dv, Dmi, Fdot);
      TransposeMultiply(F, Fdot, R);
      const double trace = b.Phi[l] * (R[0][0] + R[1][1] + R[2][2]);
      for (int m = 0; m < 3; ++m)
      {
        for (int n = 0; n < 3; ++n)
        {
          S[m][n] += b.Psi[l] * (R[m][n] + R[n][m]) + (m == n ? trace : 0.0);
        }
      }
    }

    // P = F S; sigma = sym(P F^T) / J, with J kept away from zero as in EvaluateTet.
    double P[3][3], PFt[3][3];
    Multiply(F, S, P);
    MultiplyTranspose(P, F, PFt);
    const double Jsafe = std::abs(J) >= 1e-12 ? J : (J < 0.0 ? -1e-12 : 1e-12);
    const double invJ = 1.0 / Jsafe;
    double sigma[3][3];
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        sigma[i][j] = 0.5 * (PFt[i][j] * invJ + PFt[j][i] * invJ);
      }
    }

    // Eigen-decomposition of sigma.
    const double s00 = sigma[0][0], s11 = sigma[1][1], s22 = sigma[2][2];
    const double s01 = sigma[0][1], s12 = sigma[1][2], s02 = sigma[0][2];
    double e0, e1, e2, v0[3], v2[3];
    const bool separated =
      LaneEigen(s00, s11, s22, s01, s12, s02, e0, e1, e2, v0[0], v0[1], v0[2], v2[0], v2[1], v2[2]);

    // Nodal forces of vertices 1..3: H = sigma B with B = -V0 cof(F) Dm^-T; the tensile part
    // keeps sigma's positive eigenvalues, a rank-one update when one differs in sign.
    double B[3][3], H[3][3];
    MultiplyTranspose(G, Dmi, B);
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        B[i][j] *= -V0;
      }
    }
    Multiply(sigma, B, H);
    const double positive =
      (e0 > 0.0 ? 1.0 : 0.0) + (e1 > 0.0 ? 1.0 : 0.0) + (e2 > 0.0 ? 1.0 : 0.0);
    const bool loneLargest = positive == 1.0;
    const double lambdaK = loneLargest ? e0 : e2;
    double d[3];
    for (int i = 0; i < 3; ++i)
    {
      d[i] = loneLargest ? v0[i] : v2[i];
    }
    double dB[3];
    for (int j = 0; j < 3; ++j)
    {
      dB[j] = d[0] * B[0][j] + d[1] * B[1][j] + d[2] * B[2][j];
    }
    for (int i = 0; i < 3; ++i)
    {
      double tensile0 = 0.0, compressive0 = 0.0;
      for (int j = 0; j < 3; ++j)
      {
        const double lone = lambdaK * d[i] * dB[j];
        const double hp = positive == 3.0 ? H[i][j]
          : positive == 0.0               ? 0.0
          : loneLargest                   ? lone
                                          : H[i][j] - lone;
        b.Tensile[j + 1][i][l] = hp;
        b.Compressive[j + 1][i][l] = H[i][j] - hp;
        tensile0 -= hp;
        compressive0 -= H[i][j] - hp;
      }
      b.Tensile[0][i][l] = tensile0;
      b.Compressive[0][i][l] = compressive0;
    }

    // Outputs.
    for (int i = 0; i < 3; ++i)
    {
      for (int m = 0; m < 3; ++m)
      {
        b.F[3 * i + m][l] = F[i][m];
      }
    }
    const int sym[6][2] = { { 0, 0 }, { 1, 1 }, { 2, 2 }, { 0, 1 }, { 1, 2 }, { 0, 2 } };
    for (int k = 0; k < 6; ++k)
    {
      const int i = sym[k][0], j = sym[k][1];
      b.GreenStrain[k][l] = 0.5 * (C[i][j] - (i == j ? 1.0 : 0.0));
      b.PK2[k][l] = S[i][j];
      b.Cauchy[k][l] = sigma[i][j];
    }
    b.Principal[0][l] = e0;
    b.Principal[1][l] = e1;
    b.Principal[2][l] = e2;
    for (int i = 0; i < 3; ++i)
    {
      b.Direction[i][l] = v0[i];
    }
    b.J[l] = J;
    b.Volume[l] = V0;
    flag[l] = degenerate ? LaneDegenerate
      : det < 0.0        ? LaneInverted
      : separated        ? LaneEvaluated
                         : LaneNeedsScalar;
  }
}

// m(f+) - m(f-) per vertex, m(a) = a a^T / |a| (0 for a = 0), as AddOuterOverNorm.
FRACTURE_TARGET_CLONES
void MDifferenceLanes(TetBatch& b)
{
#pragma omp simd
  for (int l = 0; l < W; ++l)
  {
    for (int k = 0; k < 4; ++k)
    {
      const double p0 = b.Tensile[k][0][l], p1 = b.Tensile[k][1][l], p2 = b.Tensile[k][2][l];
      const double m0 = b.Compressive[k][0][l], m1 = b.Compressive[k][1][l],
                   m2 = b.Compressive[k][2][l];
      const double np = p0 * p0 + p1 * p1 + p2 * p2, nm = m0 * m0 + m1 * m1 + m2 * m2;
      const double sp = np > 0.0 ? 1.0 / std::sqrt(np > 0.0 ? np : 1.0) : 0.0;
      const double sm = nm > 0.0 ? 1.0 / std::sqrt(nm > 0.0 ? nm : 1.0) : 0.0;
      b.MDifference[k][0][l] = sp * p0 * p0 - sm * m0 * m0;
      b.MDifference[k][1][l] = sp * p1 * p1 - sm * m1 * m1;
      b.MDifference[k][2][l] = sp * p2 * p2 - sm * m2 * m2;
      b.MDifference[k][3][l] = sp * p0 * p1 - sm * m0 * m1;
      b.MDifference[k][4][l] = sp * p1 * p2 - sm * m1 * m2;
      b.MDifference[k][5][l] = sp * p0 * p2 - sm * m0 * m2;
    }
  }
}

// Lane l from the scalar EvaluateTet, for any law; exact for repeated eigenvalues. Returns
// the lane's TetBatchStatus, by the same tests as the lane loop.
int EvaluateLaneScalar(TetBatch& b, int l, MaterialLaw law, bool damped)
{
  double X[4][3], x[4][3], v[4][3];
  const double* xp[4];
  const double* vp[4];
  for (int k = 0; k < 4; ++k)
  {
    for (int i = 0; i < 3; ++i)
    {
      X[k][i] = b.Reference[k][i][l];
      x[k][i] = b.World[k][i][l];
      v[k][i] = damped ? b.Velocity[k][i][l] : 0.0;
    }
    xp[k] = x[k];
    vp[k] = v[k];
  }
  Matrix3 DmInverse;
  double volume;
  ReferenceShape(X[0], X[1], X[2], X[3], DmInverse, volume);
  double scale = 0.0;
  for (int k = 1; k < 4; ++k)
  {
    scale = std::max(scale,
      (Vector3(X[k][0], X[k][1], X[k][2]) - Vector3(X[0][0], X[0][1], X[0][2])).squaredNorm());
  }
  if (DegenerateReference(6.0 * volume, scale))
  {
    return TetDegenerateReference;
  }
  if (volume < 0.0)
  {
    return TetInvertedReference;
  }
  ElasticMaterial m;
  m.Lambda = b.Lambda[l];
  m.Mu = b.Mu[l];
  m.Phi = b.Phi[l];
  m.Psi = b.Psi[l];
  TetStress s;
  EvaluateTet(DmInverse, volume, xp, damped ? vp : nullptr, m, law, s);
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      b.F[3 * i + j][l] = s.F(i, j);
    }
  }
  for (auto [tensor, out] :
    { std::pair<const Matrix3*, double(*)[W]>{ &s.GreenStrain, b.GreenStrain }, { &s.PK2, b.PK2 },
      { &s.Cauchy, b.Cauchy } })
  {
    double sym[6];
    StoreSymmetric(*tensor, sym);
    for (int k = 0; k < 6; ++k)
    {
      out[k][l] = sym[k];
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    b.Principal[i][l] = s.Principal(i);
    b.Direction[i][l] = s.Directions(i, 0);
  }
  b.J[l] = s.J;
  b.Volume[l] = volume;
  for (int k = 0; k < 4; ++k)
  {
    for (int i = 0; i < 3; ++i)
    {
      b.Tensile[k][i][l] = s.Tensile(i, k);
      b.Compressive[k][i][l] = s.Compressive(i, k);
    }
  }
  return TetEvaluated;
}

FRACTURE_TARGET_CLONES
void EigenLanes(EigenBatch& b, double* separated)
{
#pragma omp simd
  for (int l = 0; l < W; ++l)
  {
    double e0, e1, e2, v0[3], v2[3];
    separated[l] =
      LaneEigen(b.Tensor[0][l], b.Tensor[1][l], b.Tensor[2][l], b.Tensor[3][l], b.Tensor[4][l],
        b.Tensor[5][l], e0, e1, e2, v0[0], v0[1], v0[2], v2[0], v2[1], v2[2])
      ? 1.0
      : 0.0;
    b.Values[0][l] = e0;
    b.Values[1][l] = e1;
    b.Values[2][l] = e2;
    for (int i = 0; i < 3; ++i)
    {
      b.Largest[i][l] = v0[i];
      b.Smallest[i][l] = v2[i];
    }
  }
}

// Lanes past `count` copy lane 0, so the lane loop never reads unset memory.
void FillUnusedLanes(TetBatch& b, int count, bool damped)
{
  for (int l = count; l < W; ++l)
  {
    for (int k = 0; k < 4; ++k)
    {
      for (int i = 0; i < 3; ++i)
      {
        b.Reference[k][i][l] = b.Reference[k][i][0];
        b.World[k][i][l] = b.World[k][i][0];
        if (damped)
        {
          b.Velocity[k][i][l] = b.Velocity[k][i][0];
        }
      }
    }
    b.Lambda[l] = b.Lambda[0];
    b.Mu[l] = b.Mu[0];
    b.Phi[l] = b.Phi[0];
    b.Psi[l] = b.Psi[0];
  }
}
}

void EvaluateBatch(TetBatch& b, int count, MaterialLaw law, bool damped, bool mDifference)
{
  if (count <= 0)
  {
    return;
  }
  if (law != MaterialLaw::StVenantKirchhoff)
  {
    for (int l = 0; l < W; ++l)
    {
      b.Status[l] = l < count ? EvaluateLaneScalar(b, l, law, damped) : TetDegenerateReference;
      if (b.Status[l] != TetEvaluated) // no forces: the m(f) lane loop reads every lane
      {
        for (int k = 0; k < 4; ++k)
        {
          for (int i = 0; i < 3; ++i)
          {
            b.Tensile[k][i][l] = b.Compressive[k][i][l] = 0.0;
          }
        }
      }
    }
  }
  else
  {
    FillUnusedLanes(b, count, damped);
    alignas(64) double flag[W];
    if (damped)
    {
      EvaluateLanes<true>(b, flag);
    }
    else
    {
      EvaluateLanes<false>(b, flag);
    }
    for (int l = 0; l < count; ++l)
    {
      b.Status[l] = flag[l] == LaneDegenerate ? TetDegenerateReference
        : flag[l] == LaneInverted             ? TetInvertedReference
        : flag[l] == LaneNeedsScalar
        ? EvaluateLaneScalar(b, l, MaterialLaw::StVenantKirchhoff, damped)
        : TetEvaluated;
    }
  }
  if (mDifference)
  {
    MDifferenceLanes(b);
  }
}

void SymmetricEigenBatch(EigenBatch& b, int count)
{
  if (count <= 0)
  {
    return; // lane 0 would be copied unset
  }
  for (int l = count; l < W; ++l)
  {
    for (int k = 0; k < 6; ++k)
    {
      b.Tensor[k][l] = b.Tensor[k][0];
    }
  }
  alignas(64) double separated[W];
  EigenLanes(b, separated);
  for (int l = 0; l < count; ++l)
  {
    if (separated[l] == 0.0)
    {
      double t[6];
      for (int k = 0; k < 6; ++k)
      {
        t[k] = b.Tensor[k][l];
      }
      Vector3 values;
      Matrix3 vectors;
      SymmetricEigen(LoadSymmetric(t), values, vectors);
      for (int i = 0; i < 3; ++i)
      {
        b.Values[i][l] = values(i);
        b.Largest[i][l] = vectors(i, 0);
        b.Smallest[i][l] = vectors(i, 2);
      }
    }
  }
}

}
