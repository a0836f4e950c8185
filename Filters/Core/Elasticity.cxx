#include "Elasticity.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fracture
{

ElasticMaterial MaterialFromYoungPoisson(double youngsModulus, double poissonRatio)
{
  ElasticMaterial m;
  m.Lambda = youngsModulus * poissonRatio / ((1.0 + poissonRatio) * (1.0 - 2.0 * poissonRatio));
  m.Mu = youngsModulus / (2.0 * (1.0 + poissonRatio));
  return m;
}

void YoungPoissonFromLame(double lambda, double mu, double& youngsModulus, double& poissonRatio)
{
  youngsModulus = mu * (3.0 * lambda + 2.0 * mu) / (lambda + mu);
  poissonRatio = lambda / (2.0 * (lambda + mu));
}

std::string MaterialProblem(double youngsModulus, double poissonRatio)
{
  if (IsMaterial(youngsModulus, poissonRatio))
  {
    return std::string();
  }
  std::ostringstream text;
  text << "Impossible material: Young's modulus " << youngsModulus
       << " must be > 0 and Poisson's ratio " << poissonRatio << " must lie in (-1, 0.5).";
  return text.str();
}

bool ReferenceShape(const double* X0, const double* X1, const double* X2, const double* X3,
  Matrix3& DmInverse, double& volume)
{
  Matrix3 Dm;
  for (int i = 0; i < 3; ++i)
  {
    Dm(i, 0) = X1[i] - X0[i];
    Dm(i, 1) = X2[i] - X0[i];
    Dm(i, 2) = X3[i] - X0[i];
  }
  const double det = Dm.determinant();
  volume = det / 6.0;
  if (det == 0.0 || !std::isfinite(det))
  {
    DmInverse.setZero();
    return false;
  }
  DmInverse = Dm.inverse();
  return true;
}

namespace
{
// Unit eigenvector of symmetric A for the simple eigenvalue e: the longest cross product
// of two rows of A - e I (they span the plane normal to it).
Vector3 EigenvectorOf(const Matrix3& A, double e)
{
  const Vector3 r0(A(0, 0) - e, A(0, 1), A(0, 2));
  const Vector3 r1(A(1, 0), A(1, 1) - e, A(1, 2));
  const Vector3 r2(A(2, 0), A(2, 1), A(2, 2) - e);
  const Vector3 c0 = r0.cross(r1), c1 = r0.cross(r2), c2 = r1.cross(r2);
  const double n0 = c0.squaredNorm(), n1 = c1.squaredNorm(), n2 = c2.squaredNorm();
  if (n0 >= n1 && n0 >= n2)
  {
    return c0 / std::sqrt(n0);
  }
  return n1 >= n2 ? Vector3(c1 / std::sqrt(n1)) : Vector3(c2 / std::sqrt(n2));
}
}

namespace
{
// The eigenvalues of symmetric A, descending, in closed form (trigonometric solution of the
// characteristic cubic: one acos and one sincos). Returns false when two lie within 1e-6 of
// the spread (or all coincide): their eigenvectors are then ill-conditioned in closed form.
bool ClosedFormEigenvalues(const Matrix3& A, Vector3& values)
{
  const double offDiagonal = A(0, 1) * A(0, 1) + A(0, 2) * A(0, 2) + A(1, 2) * A(1, 2);
  const double q = A.trace() / 3.0;
  const double b00 = A(0, 0) - q, b11 = A(1, 1) - q, b22 = A(2, 2) - q;
  const double p2 = b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * offDiagonal;
  if (p2 == 0.0)
  {
    values.setConstant(q);
    return false;
  }
  const double p = std::sqrt(p2 / 6.0);
  // det((A - q I) / p) / 2, in [-1, 1] up to round-off.
  const double det = b00 * (b11 * b22 - A(1, 2) * A(1, 2)) -
    A(0, 1) * (A(0, 1) * b22 - A(1, 2) * A(0, 2)) + A(0, 2) * (A(0, 1) * A(1, 2) - b11 * A(0, 2));
  const double r = std::min(1.0, std::max(-1.0, det / (2.0 * p * p * p)));
  const double phi = std::acos(r) / 3.0;
  const double c = std::cos(phi), s = std::sin(phi);
  const double e0 = q + 2.0 * p * c;                                   // largest
  const double e2 = q + 2.0 * p * (-0.5 * c - 0.8660254037844386 * s); // smallest
  const double e1 = 3.0 * q - e0 - e2;
  values << e0, e1, e2;
  return std::min(e0 - e1, e1 - e2) > 1e-6 * std::max(std::abs(e0), std::abs(e2));
}
}

void SymmetricEigen(const Matrix3& A, Vector3& values, Matrix3& vectors)
{
  // Eigenvectors from cross products; where two eigenvalues (nearly) coincide, Eigen's
  // iterative solver takes over (exactly repeated states are common in tests, rare in real
  // fields).
  if (!ClosedFormEigenvalues(A, values))
  {
    Eigen::SelfAdjointEigenSolver<Matrix3> solver(A);
    const Matrix3& W = solver.eigenvectors();
    const Vector3& e = solver.eigenvalues(); // ascending
    values << e(2), e(1), e(0);
    vectors.col(0) = W.col(2);
    vectors.col(1) = W.col(1);
    vectors.col(2) = W.col(2).cross(W.col(1));
    return;
  }
  vectors.col(0) = EigenvectorOf(A, values(0));
  vectors.col(2) = EigenvectorOf(A, values(2));
  // Re-orthogonalise the smallest against the largest, then complete right-handed.
  vectors.col(2) =
    (vectors.col(2) - vectors.col(2).dot(vectors.col(0)) * vectors.col(0)).normalized();
  vectors.col(1) = vectors.col(2).cross(vectors.col(0));
}

Matrix3 PolarRotation(const Matrix3& F)
{
  Eigen::JacobiSVD<Matrix3> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Matrix3 U = svd.matrixU();
  const Matrix3 V = svd.matrixV();
  if ((U * V.transpose()).determinant() < 0.0)
  {
    U.col(2) = -U.col(2);
  }
  return U * V.transpose();
}

bool StretchesAtLeast(const Matrix3& C, double floor)
{
  const double f2 = floor * floor;
  bool gershgorin = true;
  for (int i = 0; i < 3; ++i)
  {
    gershgorin &= C(i, i) - std::abs(C(i, (i + 1) % 3)) - std::abs(C(i, (i + 2) % 3)) >= f2;
  }
  if (gershgorin)
  {
    return true;
  }
  Eigen::SelfAdjointEigenSolver<Matrix3> eigen;
  eigen.computeDirect(C, Eigen::EigenvaluesOnly);
  return eigen.eigenvalues().minCoeff() >= f2;
}

namespace
{
// F = U diag(sigma) V^T with U, V rotations: a reflection goes into the smallest singular
// value's sign (negative when F is inverted).
void RotationSVD(const Matrix3& F, Matrix3& U, Vector3& sigma, Matrix3& V)
{
  Eigen::JacobiSVD<Matrix3> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  U = svd.matrixU();
  V = svd.matrixV();
  sigma = svd.singularValues(); // descending, >= 0
  if (U.determinant() < 0.0)
  {
    U.col(2) = -U.col(2);
    sigma(2) = -sigma(2);
  }
  if (V.determinant() < 0.0)
  {
    V.col(2) = -V.col(2);
    sigma(2) = -sigma(2);
  }
}
}

Matrix3 RaiseCrushedStretches(const Matrix3& F, double floor)
{
  Matrix3 U, V;
  Vector3 sigma;
  RotationSVD(F, U, sigma, V);
  for (int i = 0; i < 3; ++i)
  {
    sigma(i) = sigma(i) < floor ? 1.0 : sigma(i);
  }
  return U * sigma.asDiagonal() * V.transpose();
}

Matrix3 InvertibleStVenantKirchhoffP(const Matrix3& F, const ElasticMaterial& m, double floor)
{
  Matrix3 U, V;
  Vector3 sigma;
  RotationSVD(F, U, sigma, V);
  const Vector3 clamped = sigma.cwiseMax(floor);
  const double trace = 0.5 * m.Lambda * (clamped.squaredNorm() - 3.0);
  Vector3 diagonal;
  for (int i = 0; i < 3; ++i)
  {
    const double s = clamped(i);
    // StVK in principal stretches: P_i = s (lambda (sum s_j^2 - 3) / 2 + mu (s^2 - 1)); below
    // the floor its slope dP_i / ds_i there, or the rest modulus where that is stiffer.
    const double stress = s * (trace + m.Mu * (s * s - 1.0));
    const double slope = trace + m.Lambda * s * s + m.Mu * (3.0 * s * s - 1.0);
    diagonal(i) = stress + std::max(slope, m.Lambda + 2.0 * m.Mu) * (sigma(i) - s);
  }
  return U * diagonal.asDiagonal() * V.transpose();
}

namespace
{
// sum of lambda_k v_k v_k^T over the positive eigenvalues (descending).
Matrix3 PositivePart(const Vector3& values, const Matrix3& vectors)
{
  Matrix3 positive = Matrix3::Zero();
  for (int k = 0; k < 3 && values(k) > 0.0; ++k)
  {
    positive += values(k) * vectors.col(k) * vectors.col(k).transpose();
  }
  return positive;
}

// The forces of vertices 1..3 are H's columns; vertex 0 gets minus their sum.
void SetNodalForces(const Matrix3& H, NodalForces& forces)
{
  forces.rightCols<3>() = H;
  forces.col(0) = -H.rowwise().sum();
}

// Keeps 1/J finite for flat or nearly flat tets.
double SafeJ(double J)
{
  const double floor = 1e-12;
  return std::abs(J) >= floor ? J : (J < 0.0 ? -floor : floor);
}
}

Matrix3 FirstPiolaKirchhoff(
  const Matrix3& F, const Matrix3* Fdot, const ElasticMaterial& m, MaterialLaw law, Matrix3* pk2)
{
  const Matrix3 I = Matrix3::Identity();
  Matrix3 P;
  switch (law)
  {
    case MaterialLaw::Linear:
    {
      const Matrix3 eps = 0.5 * (F + F.transpose()) - I;
      P = m.Lambda * eps.trace() * I + 2.0 * m.Mu * eps;
      break;
    }
    case MaterialLaw::Corotated:
      P = 2.0 * m.Mu * (F - PolarRotation(F)) + m.Lambda * (F.determinant() - 1.0) * Cofactor(F);
      break;
    case MaterialLaw::StVenantKirchhoff:
    default:
    {
      const bool damped = Fdot && (m.Phi != 0.0 || m.Psi != 0.0);
      const Matrix3 S = StVenantKirchhoffPK2(F, damped ? Fdot : nullptr, m);
      if (pk2)
      {
        *pk2 = S;
      }
      return F * S;
    }
  }

  // Damping by the strain rate: zero for rigid motion (F^T dF/dt is then skew).
  if (Fdot && (m.Phi != 0.0 || m.Psi != 0.0))
  {
    if (law == MaterialLaw::Linear)
    {
      const Matrix3 rate = 0.5 * (*Fdot + Fdot->transpose());
      P += m.Phi * rate.trace() * I + 2.0 * m.Psi * rate;
    }
    else
    {
      const Matrix3 rate = 0.5 * (F.transpose() * *Fdot + Fdot->transpose() * F);
      P += F * (m.Phi * rate.trace() * I + 2.0 * m.Psi * rate);
    }
  }
  return P;
}

void EvaluateStress(const Matrix3& F, const Matrix3* Fdot, const ElasticMaterial& m,
  MaterialLaw law, TetStress& out, Matrix3& G)
{
  const Matrix3 I = Matrix3::Identity();
  const bool damped = Fdot && (m.Phi != 0.0 || m.Psi != 0.0);
  const Matrix3 C = F.transpose() * F;
  out.F = F;
  out.GreenStrain = 0.5 * (C - I);
  G = Cofactor(F); // the force map: P = sigma G
  out.J = F.col(0).dot(G.col(0));
  switch (law)
  {
    case MaterialLaw::StVenantKirchhoff:
    {
      out.PK2 = StVenantKirchhoffPK2(F, C, damped ? Fdot : nullptr, m);
      out.P = F * out.PK2;
      const Matrix3 sigma = out.P * F.transpose() / SafeJ(out.J);
      out.Cauchy = 0.5 * (sigma + sigma.transpose());
      break;
    }
    case MaterialLaw::Linear:
      out.P = FirstPiolaKirchhoff(F, Fdot, m, law);
      out.Cauchy = 0.5 * (out.P + out.P.transpose());
      out.PK2 = out.Cauchy;
      G = I;
      break;
    default:
    {
      out.P = FirstPiolaKirchhoff(F, Fdot, m, law);
      const double Jsafe = SafeJ(out.J);
      const Matrix3 sigma = out.P * F.transpose() / Jsafe;
      out.Cauchy = 0.5 * (sigma + sigma.transpose());
      const Matrix3 S = G.transpose() * out.P / Jsafe; // F^-1 P
      out.PK2 = 0.5 * (S + S.transpose());
    }
  }

  SymmetricEigen(out.Cauchy, out.Principal, out.Directions);
}

void EvaluateTet(const Matrix3& DmInverse, double volume, const double* const x[4],
  const double* const v[4], const ElasticMaterial& m, MaterialLaw law, TetStress& out)
{
  Matrix3 Ds, Dv;
  for (int i = 0; i < 3; ++i)
  {
    Ds(i, 0) = x[1][i] - x[0][i];
    Ds(i, 1) = x[2][i] - x[0][i];
    Ds(i, 2) = x[3][i] - x[0][i];
    if (v)
    {
      Dv(i, 0) = v[1][i] - v[0][i];
      Dv(i, 1) = v[2][i] - v[0][i];
      Dv(i, 2) = v[3][i] - v[0][i];
    }
  }
  const Matrix3 F = Ds * DmInverse;
  const Matrix3 Fdot = v ? Matrix3(Dv * DmInverse) : Matrix3::Zero();
  Matrix3 G;
  EvaluateStress(F, v ? &Fdot : nullptr, m, law, out, G);
  // The tensile part sum over positive lambda_k of lambda_k v_k v_k^T, as a rank-one update
  // when one eigenvalue is of the other sign than the rest.
  const Matrix3 B = -volume * G * DmInverse.transpose();
  const Matrix3 H = out.Cauchy * B; // the elastic (+ damping) nodal forces of vertices 1..3
  const int positive = (out.Principal.array() > 0.0).count();
  Matrix3 Hp;
  if (positive == 0 || positive == 3)
  {
    Hp = positive == 3 ? H : Matrix3::Zero();
  }
  else
  {
    const int k = positive == 1 ? 0 : 2; // the lone eigenvalue of its sign
    const Vector3 d = out.Directions.col(k);
    const Matrix3 lone = (out.Principal(k) * d) * (d.transpose() * B);
    Hp = positive == 1 ? lone : Matrix3(H - lone);
  }
  SetNodalForces(Hp, out.Tensile);
  SetNodalForces(H - Hp, out.Compressive);
}

void CauchyStress(const Matrix3& P, const Matrix3& F, MaterialLaw law, Matrix3& sigma, Matrix3& G)
{
  if (law == MaterialLaw::Linear)
  {
    sigma = 0.5 * (P + P.transpose());
    G.setIdentity();
    return;
  }
  const Matrix3 s = P * F.transpose() / SafeJ(F.determinant());
  sigma = 0.5 * (s + s.transpose());
  G = Cofactor(F);
}

Matrix3 PositivePart(const Matrix3& A)
{
  // Gershgorin: every eigenvalue lies within A_ii +- sum_j!=i |A_ij| for some i.
  const Eigen::Array3d radius =
    A.cwiseAbs().rowwise().sum().array() - A.diagonal().cwiseAbs().array();
  const Eigen::Array3d diagonal = A.diagonal().array();
  if ((diagonal + radius).maxCoeff() <= 0.0)
  {
    return Matrix3::Zero();
  }
  if ((diagonal - radius).minCoeff() >= 0.0)
  {
    return A;
  }
  // Indefinite: one eigenvalue differs in sign from the other two, so one eigenvector says it
  // all (lambda_0 v_0 v_0^T with one positive, A - lambda_2 v_2 v_2^T with two).
  Vector3 values;
  if (ClosedFormEigenvalues(A, values))
  {
    const int positive = (values.array() > 0.0).count();
    if (positive == 0 || positive == 3)
    {
      return positive == 3 ? A : Matrix3::Zero();
    }
    const int k = positive == 1 ? 0 : 2;
    const Vector3 v = EigenvectorOf(A, values(k));
    const Matrix3 lone = values(k) * v * v.transpose();
    return positive == 1 ? lone : Matrix3(A - lone);
  }
  Matrix3 vectors;
  SymmetricEigen(A, values, vectors);
  return PositivePart(values, vectors);
}

void SplitNodalForces(const Matrix3& sigma, const Matrix3& positivePart, const Matrix3& G,
  const Matrix3& DmInverse, double volume, NodalForces& tensile, NodalForces& compressive)
{
  const Matrix3 B = -volume * G * DmInverse.transpose();
  const Matrix3 Hp = positivePart * B;
  SetNodalForces(Hp, tensile);
  SetNodalForces(sigma * B - Hp, compressive);
}

double StrainEnergyDensity(const Matrix3& F, const ElasticMaterial& m, MaterialLaw law)
{
  const Matrix3 I = Matrix3::Identity();
  switch (law)
  {
    case MaterialLaw::Linear:
    {
      const Matrix3 eps = 0.5 * (F + F.transpose()) - I;
      return m.Mu * eps.squaredNorm() + 0.5 * m.Lambda * eps.trace() * eps.trace();
    }
    case MaterialLaw::Corotated:
    {
      const double J = F.determinant();
      return m.Mu * (F - PolarRotation(F)).squaredNorm() + 0.5 * m.Lambda * (J - 1.0) * (J - 1.0);
    }
    case MaterialLaw::StVenantKirchhoff:
    default:
    {
      const Matrix3 E = 0.5 * (F.transpose() * F - I);
      return m.Mu * E.squaredNorm() + 0.5 * m.Lambda * E.trace() * E.trace();
    }
  }
}

void SeparationTensor(
  const double* tensile, const double* compressive, const double* mDifference, double* out)
{
  for (int k = 0; k < 6; ++k)
  {
    out[k] = mDifference[k];
  }
  AddOuterOverNorm(tensile, -1.0, out);
  AddOuterOverNorm(compressive, 1.0, out);
  for (int k = 0; k < 6; ++k)
  {
    out[k] *= 0.5;
  }
}

}
