// Linear-tetrahedron elasticity on flat arrays: deformation gradient, strain, stresses,
// principal stresses, nodal forces split into tensile and compressive parts, and the
// separation tensor of O'Brien & Hodgins (SIGGRAPH 1999). No VTK here; the VTK filter and
// the simulation both call these functions.
//
// Conventions: F = Ds Dm^-1 with edge matrices Dm = [X1-X0, X2-X0, X3-X0] (material) and
// Ds (world); Green strain E = (F^T F - I) / 2; P = dW/dF the first Piola-Kirchhoff stress;
// S = F^-1 P the second; Cauchy sigma = P F^T / J with J = det F. Nodal forces are
// f = -V0 P Dm^-T on vertices 1..3, vertex 0 gets minus their sum.
// Symmetric tensors are stored XX, YY, ZZ, XY, YZ, XZ (VTK's order).
#ifndef fracture_Elasticity_h
#define fracture_Elasticity_h

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

#include <cstddef>
#include <cstdint>
#include <string>

namespace fracture
{

enum class MaterialLaw : int
{
  StVenantKirchhoff = 0, // S = lambda tr(E) I + 2 mu E
  Linear = 1,            // small strain: sigma = lambda tr(eps) I + 2 mu eps, eps = sym(F) - I
  Corotated = 2          // P = 2 mu (F - R) + lambda (J - 1) cof(F); robust under inversion
};

struct ElasticMaterial
{
  double Lambda = 0.0; // Lame's first parameter
  double Mu = 0.0;     // shear modulus
  double Phi = 0.0;    // damping: strain-rate stress phi tr(nu) I + 2 psi nu
  double Psi = 0.0;
};

// Lame parameters from Young's modulus E and Poisson's ratio nu (nu in (-1, 1/2)):
// lambda = E nu / ((1 + nu)(1 - 2 nu)), mu = E / (2 (1 + nu)).
ElasticMaterial MaterialFromYoungPoisson(double youngsModulus, double poissonRatio);

// The inverse: E = mu (3 lambda + 2 mu) / (lambda + mu), nu = lambda / (2 (lambda + mu)).
void YoungPoissonFromLame(double lambda, double mu, double& youngsModulus, double& poissonRatio);

// Whether E and nu make a material: E > 0 and nu in (-1, 1/2) (false for NaN).
inline bool IsMaterial(double youngsModulus, double poissonRatio)
{
  return youngsModulus > 0.0 && poissonRatio > -1.0 && poissonRatio < 0.5;
}

// Why E and nu make no material (E <= 0 or nu outside (-1, 1/2), NaN included), in words for
// an error message; empty when they do. The filters that take a material share it.
std::string MaterialProblem(double youngsModulus, double poissonRatio);

// The materials of a mesh's cells: one E, nu and damping for all, E and nu overridden cell by
// cell where per-cell arrays are given (the damping stays uniform).
struct CellMaterials
{
  double YoungsModulus = 0.0; // where there is no per-cell array
  double PoissonRatio = 0.0;
  const double* CellYoungsModulus = nullptr; // one per cell, or null
  const double* CellPoissonRatio = nullptr;
  ElasticMaterial Uniform; // from YoungsModulus and PoissonRatio, with every cell's Phi and Psi

  bool PerCell() const { return this->CellYoungsModulus || this->CellPoissonRatio; }

  // Cell c's material into m; false, m untouched, when the cell's own E and nu make none.
  bool At(std::int64_t c, ElasticMaterial& m) const
  {
    if (!this->PerCell())
    {
      m = this->Uniform;
      return true;
    }
    const double E = this->CellYoungsModulus ? this->CellYoungsModulus[c] : this->YoungsModulus;
    const double nu = this->CellPoissonRatio ? this->CellPoissonRatio[c] : this->PoissonRatio;
    if (!IsMaterial(E, nu))
    {
      return false;
    }
    m = MaterialFromYoungPoisson(E, nu);
    m.Phi = this->Uniform.Phi;
    m.Psi = this->Uniform.Psi;
    return true;
  }
};

using Matrix3 = Eigen::Matrix3d;
using Vector3 = Eigen::Vector3d;

// Reference shape of a tet: Dm^-1 and the signed volume det(Dm) / 6.
// Returns false when Dm is singular (the volume is returned anyway).
bool ReferenceShape(const double* X0, const double* X1, const double* X2, const double* X3,
  Matrix3& DmInverse, double& volume);

// Eigenvalues of a symmetric 3x3 matrix in descending order, with orthonormal eigenvectors
// as the columns of `vectors` (right-handed). Exact for repeated eigenvalues.
void SymmetricEigen(const Matrix3& A, Vector3& values, Matrix3& vectors);

// cof(F) = det(F) F^-T, defined for every F: columns b x c, c x a, a x b of F = [a b c].
inline Matrix3 Cofactor(const Matrix3& F)
{
  Matrix3 C;
  C.col(0) = F.col(1).cross(F.col(2));
  C.col(1) = F.col(2).cross(F.col(0));
  C.col(2) = F.col(0).cross(F.col(1));
  return C;
}

// The rotation of F's polar decomposition, a proper rotation even when F is inverted.
Matrix3 PolarRotation(const Matrix3& F);

// St. Venant-Kirchhoff's second Piola-Kirchhoff stress S = lambda tr(E) I + 2 mu E, plus the
// damping phi tr(dE/dt) I + 2 psi dE/dt when the rate Fdot is given, with E = (F^T F - I) / 2.
// Inline and fused (2 mu E = mu (C - I), 2 dE/dt = R + R^T with R = F^T Fdot): the hot path of
// the simulation and of vtkElasticStress.
inline Matrix3 StVenantKirchhoffPK2(
  const Matrix3& F, const Matrix3& C, const Matrix3* Fdot, const ElasticMaterial& m)
{
  Matrix3 S = m.Mu * C;
  S.diagonal().array() += 0.5 * m.Lambda * (C.trace() - 3.0) - m.Mu;
  if (Fdot)
  {
    const Matrix3 R = F.transpose() * *Fdot;
    S += m.Psi * (R + R.transpose());
    S.diagonal().array() += m.Phi * R.trace();
  }
  return S;
}
// The damping part alone, phi tr(dE/dt) I + 2 psi dE/dt from R = F^T dF/dt (as above).
inline Matrix3 StrainRateStress(const Matrix3& R, const ElasticMaterial& m)
{
  Matrix3 S = m.Psi * (R + R.transpose());
  S.diagonal().array() += m.Phi * R.trace();
  return S;
}

// An upper bound of lambda_max(C) for symmetric C: tr C / 3 + sqrt(2/3) |dev C|, exact for a
// rotation and a uniaxial stretch (C = F^T F: the largest principal stretch squared).
inline double LargestEigenvalueBound(const Matrix3& C)
{
  const double mean = C.trace() / 3.0;
  return mean + std::sqrt((2.0 / 3.0) * (C - mean * Matrix3::Identity()).squaredNorm());
}

// The same from F alone (C = F^T F).
inline Matrix3 StVenantKirchhoffPK2(const Matrix3& F, const Matrix3* Fdot, const ElasticMaterial& m)
{
  return StVenantKirchhoffPK2(F, F.transpose() * F, Fdot, m);
}

// St. Venant-Kirchhoff made invertible (Irving, Teran & Fedkiw 2004): StVK's resistance to
// compression peaks at a principal stretch of 1/sqrt(3) and vanishes at 0, so a crushed tet
// flattens and inverts. With F = U Sigma V^T (U, V rotations, the smallest singular value
// negative when F is inverted), every singular value below `floor` is clamped to it and the
// diagonal stress continued linearly below it, with the stiffer of its slope there and the
// rest modulus lambda + 2 mu (StVK's slope at 0.7 is under a quarter of it: so weak a push
// let a crushed tet's neighbours hold it inverted for milliseconds). The same P as StVK
// wherever all stretches are at least `floor`, continuous everywhere, pushing an inverted tet
// back at least as hard as the material resists at rest. Without damping.
Matrix3 InvertibleStVenantKirchhoffP(
  const Matrix3& F, const ElasticMaterial& m, double floor = 0.7);

// F with every principal stretch under `floor` (negative where F is inverted) raised to 1:
// where StVK's material stiffness at F (about stretch^2 (lambda + 2 mu) along a crushed
// direction) is far softer than the invertible extension's (lambda + 2 mu below the floor),
// its stiffness at this F is about the extension's, for an implicit step that linearises it.
Matrix3 RaiseCrushedStretches(const Matrix3& F, double floor);

// Whether every principal stretch of F (C = F^T F) is at least `floor`, so that the
// invertible form equals plain StVK: Gershgorin's bound first, the eigenvalues of C only when
// it cannot tell.
bool StretchesAtLeast(const Matrix3& C, double floor);

// First Piola-Kirchhoff stress P of the law at F, plus the strain-rate damping stress when
// the rate Fdot is given (null: no damping). For St. Venant-Kirchhoff, also S into *pk2.
Matrix3 FirstPiolaKirchhoff(const Matrix3& F, const Matrix3* Fdot, const ElasticMaterial& material,
  MaterialLaw law, Matrix3* pk2 = nullptr);

using NodalForces = Eigen::Matrix<double, 3, 4>; // one column per vertex of a tet

// The Cauchy stress sigma (symmetrised) of a tet from P and F, and the force map G with
// P = sigma G: cof(F) for finite strain, the identity for the linear law. 1/J is kept finite
// for flat and inverted tets.
void CauchyStress(const Matrix3& P, const Matrix3& F, MaterialLaw law, Matrix3& sigma, Matrix3& G);

// The positive part of a symmetric matrix: its positive eigenvalues with their eigenvectors.
// When Gershgorin's discs show it semi-definite (all tension, all compression) it needs no
// eigen-decomposition.
Matrix3 PositivePart(const Matrix3& A);

// The nodal forces -V0 sigma G Dm^-T of a tet (vertex 0 gets minus the sum of the others),
// split into the tensile part (sigma's positive part in place of sigma) and the rest.
void SplitNodalForces(const Matrix3& sigma, const Matrix3& positivePart, const Matrix3& G,
  const Matrix3& DmInverse, double volume, NodalForces& tensile, NodalForces& compressive);

// Everything evaluated for one tet.
struct TetStress
{
  Matrix3 F; // deformation gradient
  Matrix3 GreenStrain;
  Matrix3 PK2; // S, damping included
  Matrix3 P;   // first Piola-Kirchhoff, damping included
  Matrix3 Cauchy;
  double J = 1.0;     // det F
  Vector3 Principal;  // Cauchy eigenvalues, descending
  Matrix3 Directions; // matching unit eigenvectors (columns)
  // Nodal forces of this tet on its 4 vertices (columns), split by the sign of the Cauchy
  // principal stresses: Tensile + Compressive is the elastic (+ damping) force.
  NodalForces Tensile, Compressive;
};

// Everything but the nodal forces from a deformation gradient F (and its rate Fdot, may be
// null) at a point: any cell's, e.g. at the centre of a hexahedron or a quadratic tet. G is
// the force map (P = sigma G).
void EvaluateStress(const Matrix3& F, const Matrix3* Fdot, const ElasticMaterial& material,
  MaterialLaw law, TetStress& out, Matrix3& G);

// Evaluate one tet from its reference shape and the world positions x (and velocities v,
// may be null) of its vertices. Inverted tets (J <= 0) stay finite.
void EvaluateTet(const Matrix3& DmInverse, double volume, const double* const x[4],
  const double* const v[4], const ElasticMaterial& material, MaterialLaw law, TetStress& out);

// Strain energy per unit reference volume of a deformation gradient.
double StrainEnergyDensity(const Matrix3& F, const ElasticMaterial& material, MaterialLaw law);

// Separation tensor at a node from the sums of its elements' tensile and compressive forces
// (`tensile`, `compressive`, 3 each) and of m(f+) - m(f-) over its elements (`mDifference`,
// 6): 1/2 (-m(sum f+) + sum m(f+) + m(sum f-) - sum m(f-)), m(a) = a a^T / |a|.
void SeparationTensor(
  const double* tensile, const double* compressive, const double* mDifference, double* out);

// Adds m(a) = a a^T / |a| (6 components) times `sign` to `sum`.
inline void AddOuterOverNorm(const double* a, double sign, double* sum)
{
  const double n2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
  if (n2 <= 0.0)
  {
    return;
  }
  const double s = sign / std::sqrt(n2);
  sum[0] += s * a[0] * a[0];
  sum[1] += s * a[1] * a[1];
  sum[2] += s * a[2] * a[2];
  sum[3] += s * a[0] * a[1];
  sum[4] += s * a[1] * a[2];
  sum[5] += s * a[0] * a[2];
}

inline void StoreSymmetric(const Matrix3& A, double* out)
{
  out[0] = A(0, 0);
  out[1] = A(1, 1);
  out[2] = A(2, 2);
  out[3] = A(0, 1);
  out[4] = A(1, 2);
  out[5] = A(0, 2);
}

inline Matrix3 LoadSymmetric(const double* s)
{
  Matrix3 A;
  A << s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2];
  return A;
}

}

#endif
