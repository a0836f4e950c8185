// The elasticity kernel against closed-form states, finite differences of the energy, and
// the eigen-solver on repeated and nearly repeated eigenvalues.
#include "Elasticity.h"
#include "KernelTest.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <utility>

using namespace fracture;

namespace
{
// A reference tet (not axis aligned) and its shape.
const double X[4][3] = { { 0.1, 0.0, 0.2 }, { 1.1, 0.1, 0.0 }, { 0.0, 0.9, 0.1 },
  { 0.2, 0.1, 1.3 } };

TetStress Evaluate(
  const Matrix3& F, const ElasticMaterial& m, MaterialLaw law, const Matrix3* Fdot = nullptr)
{
  Matrix3 DmInv;
  double V0;
  ReferenceShape(X[0], X[1], X[2], X[3], DmInv, V0);
  double x[4][3], v[4][3];
  const double* xp[4];
  const double* vp[4];
  for (int k = 0; k < 4; ++k)
  {
    const Vector3 y = F * Vector3(X[k][0], X[k][1], X[k][2]);
    const Vector3 w = Fdot ? Vector3(*Fdot * Vector3(X[k][0], X[k][1], X[k][2])) : Vector3::Zero();
    for (int i = 0; i < 3; ++i)
    {
      x[k][i] = y(i) + 0.3 * i; // plus a translation, which changes nothing
      v[k][i] = w(i) + 0.7;
    }
    xp[k] = x[k];
    vp[k] = v[k];
  }
  TetStress s;
  EvaluateTet(DmInv, V0, xp, Fdot ? vp : nullptr, m, law, s);
  return s;
}

double RelativeError(const Matrix3& got, const Matrix3& expected)
{
  return (got - expected).cwiseAbs().maxCoeff() / std::max(1.0, expected.cwiseAbs().maxCoeff());
}

// The nodal forces of a homogeneous stress sigma on the tet deformed by F, from the deformed
// faces alone: f_k = sigma a_k / 3, a_k the outward area vector of the face opposite vertex k
// (-v sigma grad N_k, grad N_k = -a_k / (3 v)).
Eigen::Matrix<double, 3, 4> FaceForces(const Matrix3& F, const Matrix3& sigma)
{
  Vector3 x[4];
  for (int k = 0; k < 4; ++k)
  {
    x[k] = F * Vector3(X[k][0], X[k][1], X[k][2]);
  }
  Eigen::Matrix<double, 3, 4> f;
  for (int k = 0; k < 4; ++k)
  {
    const Vector3& a = x[(k + 1) % 4];
    const Vector3& b = x[(k + 2) % 4];
    const Vector3& c = x[(k + 3) % 4];
    Vector3 area = 0.5 * (b - a).cross(c - a);
    if (area.dot(a - x[k]) < 0.0)
    {
      area = -area;
    }
    f.col(k) = sigma * area / 3.0;
  }
  return f;
}

// |a . b| for unit vectors: 1 when they are the same axis.
double SameAxis(const Vector3& a, const Vector3& b)
{
  return std::abs(a.dot(b));
}

void CheckPrincipal(const TetStress& s)
{
  // Descending, unit, orthogonal, and they rebuild the Cauchy stress.
  FRACTURE_CHECK(s.Principal(0) >= s.Principal(1) && s.Principal(1) >= s.Principal(2));
  FRACTURE_CHECK_NEAR(
    (s.Directions.transpose() * s.Directions - Matrix3::Identity()).cwiseAbs().maxCoeff(), 0.0,
    1e-12);
  const Matrix3 rebuilt = s.Directions * s.Principal.asDiagonal() * s.Directions.transpose();
  FRACTURE_CHECK_NEAR(RelativeError(rebuilt, s.Cauchy), 0.0, 1e-12);
}
}

int main()
{
  const ElasticMaterial m = MaterialFromYoungPoisson(70e9, 0.22);
  FRACTURE_CHECK_NEAR(m.Mu, 70e9 / 2.44, 1e-3);
  FRACTURE_CHECK_NEAR(m.Lambda, 70e9 * 0.22 / (1.22 * 0.56), 1e-3);
  const double lambda = m.Lambda, mu = m.Mu;
  const Matrix3 I = Matrix3::Identity();

  // The filters' shared material block: Lame parameters back to E and nu, and which E and nu
  // make no material.
  {
    double young = 0.0, poisson = 0.0;
    fracture::YoungPoissonFromLame(lambda, mu, young, poisson);
    FRACTURE_CHECK_NEAR(young, 70e9, 1e-6);
    FRACTURE_CHECK_NEAR(poisson, 0.22, 1e-15);
    fracture::YoungPoissonFromLame(1.04e8, 1.04e8, young, poisson); // Table 1's glass
    FRACTURE_CHECK_NEAR(young, 1.04e8 * 5.0 / 2.0, 1e-6);
    FRACTURE_CHECK_NEAR(poisson, 0.25, 1e-15);
    FRACTURE_CHECK(fracture::MaterialProblem(70e9, 0.22).empty());
    FRACTURE_CHECK(fracture::MaterialProblem(70e9, -0.99).empty());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::pair<double, double> bad[] = { { 0.0, 0.3 }, { -1.0, 0.3 }, { 1e9, 0.5 },
      { 1e9, -1.0 }, { nan, 0.3 }, { 1e9, nan } };
    for (const auto& material : bad)
    {
      const std::string problem = fracture::MaterialProblem(material.first, material.second);
      FRACTURE_CHECK(problem.find("Impossible material") == 0);
    }
  }

  // The invertible St. Venant-Kirchhoff extension: plain StVK wherever every stretch is at
  // least the floor (rotated and sheared states included); continuous across the floor; a
  // crushed or inverted tet is pushed back, where plain StVK pulls it further in.
  {
    const Matrix3 R = Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized()).toRotationMatrix();
    const Matrix3 Q = Eigen::AngleAxisd(-1.1, Vector3(-2, 1, 0.5).normalized()).toRotationMatrix();
    const Matrix3 F = R * Vector3(1.3, 0.95, 0.75).asDiagonal() * Q;
    FRACTURE_CHECK(fracture::StretchesAtLeast(F.transpose() * F, 0.7));
    FRACTURE_CHECK(!fracture::StretchesAtLeast(F.transpose() * F, 0.8));
    const Matrix3 plain = F * fracture::StVenantKirchhoffPK2(F, nullptr, m);
    FRACTURE_CHECK_NEAR(
      RelativeError(fracture::InvertibleStVenantKirchhoffP(F, m, 0.7), plain), 0.0, 1e-12);
    const double eps = 1e-7;
    const Matrix3 below = fracture::InvertibleStVenantKirchhoffP(
      R * Vector3(1.1, 0.9, 0.7 - eps).asDiagonal() * Q, m, 0.7);
    const Matrix3 above = fracture::InvertibleStVenantKirchhoffP(
      R * Vector3(1.1, 0.9, 0.7 + eps).asDiagonal() * Q, m, 0.7);
    FRACTURE_CHECK_NEAR(RelativeError(below, above), 0.0, 1e-6);
    // Uniaxial, crushed to 0.2 and inverted to -0.2: P_11 must resist (negative), with the
    // rest modulus lambda + 2 mu as its slope below the floor: StVK's own slope there,
    // (lambda / 2 + mu)(3 s^2 - 1) + lambda s^2 at s = 0.7 for a uniaxial state (trace term
    // (lambda / 2)(s^2 - 1)), is under a quarter of it.
    const double s0 = 0.7, trace = 0.5 * lambda * (s0 * s0 - 1.0);
    const double atFloor = s0 * (trace + mu * (s0 * s0 - 1.0));
    const double slope = lambda + 2.0 * mu;
    FRACTURE_CHECK(trace + lambda * s0 * s0 + mu * (3.0 * s0 * s0 - 1.0) < 0.25 * slope);
    for (const double stretch : { 0.2, -0.2 })
    {
      const Matrix3 crushed = Vector3(stretch, 1.0, 1.0).asDiagonal();
      const Matrix3 P = fracture::InvertibleStVenantKirchhoffP(crushed, m, 0.7);
      FRACTURE_CHECK_NEAR(P(0, 0), atFloor + slope * (stretch - s0), 1e-6 * std::abs(P(0, 0)));
      FRACTURE_CHECK(P(0, 0) < atFloor);
      const Matrix3 plainP = crushed * fracture::StVenantKirchhoffPK2(crushed, nullptr, m);
      FRACTURE_CHECK(stretch > 0.0 ? plainP(0, 0) > P(0, 0) : plainP(0, 0) > 0.0);
    }
  }

  // Uniaxial stretch F = diag(1 + a, 1, 1).
  {
    const double a = 0.01, e = ((1 + a) * (1 + a) - 1) / 2;
    const Matrix3 F = Vector3(1 + a, 1, 1).asDiagonal();
    const TetStress s = Evaluate(F, m, MaterialLaw::StVenantKirchhoff);
    Matrix3 E = Matrix3::Zero();
    E(0, 0) = e;
    const Matrix3 S = lambda * e * I + 2 * mu * E;
    const Matrix3 sigma = F * S * F.transpose() / (1 + a);
    FRACTURE_CHECK_NEAR(RelativeError(s.F, F), 0.0, 1e-13);
    FRACTURE_CHECK_NEAR(RelativeError(s.GreenStrain, E), 0.0, 1e-13);
    FRACTURE_CHECK_NEAR(RelativeError(s.PK2, S), 0.0, 1e-10);
    FRACTURE_CHECK_NEAR(RelativeError(s.P, F * S), 0.0, 1e-10);
    FRACTURE_CHECK_NEAR(RelativeError(s.Cauchy, sigma), 0.0, 1e-10);
    FRACTURE_CHECK_NEAR(s.J, 1 + a, 1e-14);
    FRACTURE_CHECK_NEAR(s.Principal(0) / sigma(0, 0), 1.0, 1e-10);
    FRACTURE_CHECK_NEAR(std::abs(s.Directions(0, 0)), 1.0, 1e-12);
    // Lateral stresses are equal: a repeated eigenvalue.
    FRACTURE_CHECK_NEAR(s.Principal(1) / sigma(1, 1), 1.0, 1e-10);
    FRACTURE_CHECK_NEAR(s.Principal(2) / sigma(2, 2), 1.0, 1e-10);
    CheckPrincipal(s);
    // Tension only: no compressive force, tensile forces are the whole force.
    FRACTURE_CHECK_NEAR(
      s.Compressive.cwiseAbs().maxCoeff(), 0.0, 1e-6 * s.Tensile.cwiseAbs().maxCoeff());
  }

  // Simple shear F = I + g e1 e2^T: E = [[0, g/2, 0], [g/2, g^2/2, 0], 0], tr E = g^2 / 2.
  {
    const double g = 0.02;
    Matrix3 F = I;
    F(0, 1) = g;
    Matrix3 E = Matrix3::Zero();
    E(0, 1) = E(1, 0) = g / 2;
    E(1, 1) = g * g / 2;
    const Matrix3 S = lambda * (g * g / 2) * I + 2 * mu * E;
    const TetStress s = Evaluate(F, m, MaterialLaw::StVenantKirchhoff);
    FRACTURE_CHECK_NEAR(RelativeError(s.GreenStrain, E), 0.0, 1e-13);
    FRACTURE_CHECK_NEAR(RelativeError(s.PK2, S), 0.0, 1e-12);
    FRACTURE_CHECK_NEAR(RelativeError(s.Cauchy, F * S * F.transpose()), 0.0, 1e-12); // J = 1
    FRACTURE_CHECK_NEAR(RelativeError(s.P, F * S), 0.0, 1e-12);
    FRACTURE_CHECK_NEAR(s.J, 1.0, 1e-14);
    CheckPrincipal(s);
    // sigma = F S F^T written out: XX = S_xx + 2 g S_xy + g^2 S_yy, XY = S_xy + g S_yy,
    // YY = S_yy, ZZ = S_zz = lambda g^2 / 2, no YZ or XZ; principal stresses: the xy block's
    // mean +- radius, and ZZ (between them).
    {
      const double sxx = S(0, 0) + 2 * g * S(0, 1) + g * g * S(1, 1), sxy = S(0, 1) + g * S(1, 1);
      const double syy = S(1, 1), szz = lambda * g * g / 2;
      double stored[6];
      StoreSymmetric(s.Cauchy, stored);
      const double expected[6] = { sxx, syy, szz, sxy, 0.0, 0.0 };
      for (int k = 0; k < 6; ++k)
      {
        FRACTURE_CHECK_NEAR(stored[k] / (mu * g), expected[k] / (mu * g), 1e-12);
      }
      const double mean = 0.5 * (sxx + syy), radius = std::hypot(0.5 * (sxx - syy), sxy);
      FRACTURE_CHECK_NEAR(s.Principal(0) / (mu * g), (mean + radius) / (mu * g), 1e-12);
      FRACTURE_CHECK_NEAR(s.Principal(1) / (mu * g), szz / (mu * g), 1e-12);
      FRACTURE_CHECK_NEAR(s.Principal(2) / (mu * g), (mean - radius) / (mu * g), 1e-12);
      FRACTURE_CHECK_NEAR(std::abs(s.Directions(2, 1)), 1.0, 1e-12); // ZZ along z
      Matrix3 sigma = Matrix3::Zero();
      sigma(0, 0) = sxx;
      sigma(1, 1) = syy;
      sigma(2, 2) = szz;
      sigma(0, 1) = sigma(1, 0) = sxy;
      const Eigen::Matrix<double, 3, 4> f = FaceForces(F, sigma);
      FRACTURE_CHECK_NEAR(
        (s.Tensile + s.Compressive - f).cwiseAbs().maxCoeff() / f.cwiseAbs().maxCoeff(), 0.0,
        1e-12);
    }
    // Linear law: sigma = 2 mu eps exactly, eps = [[0, g/2], [g/2, 0]].
    const TetStress l = Evaluate(F, m, MaterialLaw::Linear);
    Matrix3 eps = Matrix3::Zero();
    eps(0, 1) = eps(1, 0) = g / 2;
    FRACTURE_CHECK_NEAR(RelativeError(l.Cauchy, 2 * mu * eps), 0.0, 1e-12);
    // Principal stresses of pure shear: +mu g, 0, -mu g with directions at 45 degrees.
    FRACTURE_CHECK_NEAR(l.Principal(0) / (mu * g), 1.0, 1e-12);
    FRACTURE_CHECK_NEAR(l.Principal(1) / (mu * g), 0.0, 1e-12);
    FRACTURE_CHECK_NEAR(l.Principal(2) / (mu * g), -1.0, 1e-12);
    FRACTURE_CHECK_NEAR(std::abs(l.Directions(0, 0)), std::sqrt(0.5), 1e-10);
    CheckPrincipal(l);
  }

  // Simple shear under the corotated law, in closed form: F = V R with the left stretch
  // V = [[2 + g^2, g], [g, 2]] / w (w = sqrt(4 + g^2)) in the xy block and 1 along z, J = 1,
  // so P = 2 mu (F - R) and sigma = P F^T = 2 mu (F F^T - V), F F^T = [[1 + g^2, g], [g, 1]].
  {
    const double g = 0.02, w = std::sqrt(4.0 + g * g);
    Matrix3 F = I;
    F(0, 1) = g;
    Matrix3 sigma = Matrix3::Zero();
    sigma(0, 0) = 2 * mu * (1 + g * g - (2 + g * g) / w);
    sigma(1, 1) = 2 * mu * (1 - 2 / w);
    sigma(0, 1) = sigma(1, 0) = 2 * mu * (g - g / w);
    Matrix3 R = I; // the rotation V^-1 F: by -atan(g / 2) about z
    R(0, 0) = R(1, 1) = 2 / w;
    R(0, 1) = g / w;
    R(1, 0) = -g / w;
    const TetStress s = Evaluate(F, m, MaterialLaw::Corotated);
    FRACTURE_CHECK_NEAR(RelativeError(s.Cauchy, sigma), 0.0, 1e-12);
    FRACTURE_CHECK_NEAR(RelativeError(s.P, 2 * mu * (F - R)), 0.0, 1e-12);
    FRACTURE_CHECK_NEAR(s.J, 1.0, 1e-14);
    // Principal stresses of the xy block: mean +- radius, and 0 along z.
    const double mean = 0.5 * (sigma(0, 0) + sigma(1, 1));
    const double radius = std::hypot(0.5 * (sigma(0, 0) - sigma(1, 1)), sigma(0, 1));
    FRACTURE_CHECK_NEAR(s.Principal(0) / (mu * g), (mean + radius) / (mu * g), 1e-12);
    FRACTURE_CHECK_NEAR(s.Principal(1) / (mu * g), 0.0, 1e-12);
    FRACTURE_CHECK_NEAR(s.Principal(2) / (mu * g), (mean - radius) / (mu * g), 1e-12);
    CheckPrincipal(s);
    const Eigen::Matrix<double, 3, 4> f = FaceForces(F, sigma);
    FRACTURE_CHECK_NEAR(
      (s.Tensile + s.Compressive - f).cwiseAbs().maxCoeff() / f.cwiseAbs().maxCoeff(), 0.0, 1e-12);
  }

  // A rotation composed with a stretch, F = R U, U = diag(u): rotation-free measures are
  // diagonal, E = (U^2 - I) / 2, S = lambda tr(E) I + 2 mu E, J = u1 u2 u3, and the Cauchy
  // stress R D R^T with D = U S U / J: every component nonzero and distinct (the VTK order
  // XX YY ZZ XY YZ XZ written out), principal stresses D's entries along R's columns, one
  // tensile and two compressive or two and one (both ranks of the force split).
  // Corotated: P = R (2 mu (U - I) + lambda (J - 1) J U^-1), sigma = R D R^T with
  // D = 2 mu (U - I) U / J + lambda (J - 1).
  {
    const Matrix3 R = Eigen::AngleAxisd(0.9, Vector3(1, 2, 3).normalized()).toRotationMatrix();
    for (const Vector3& stretch : { Vector3(1.03, 0.99, 0.96), Vector3(1.04, 1.02, 0.97) })
    {
      for (MaterialLaw law : { MaterialLaw::StVenantKirchhoff, MaterialLaw::Corotated })
      {
        const double u[3] = { stretch(0), stretch(1), stretch(2) };
        const Matrix3 U = stretch.asDiagonal();
        const Matrix3 F = R * U;
        const double J = u[0] * u[1] * u[2];
        const bool twoTensile = u[1] > 1.0;
        const bool stvk = law == MaterialLaw::StVenantKirchhoff;
        const double trE = 0.5 * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2] - 3.0);
        double d[3], e[3], pk2[3];
        for (int i = 0; i < 3; ++i)
        {
          e[i] = 0.5 * (u[i] * u[i] - 1.0);
          pk2[i] = lambda * trE + 2 * mu * e[i];
          d[i] =
            stvk ? u[i] * u[i] * pk2[i] / J : 2 * mu * (u[i] - 1) * u[i] / J + lambda * (J - 1);
        }
        FRACTURE_CHECK(d[0] > d[1] && d[1] > d[2] && d[0] > 0 && d[2] < 0); // as assumed below
        FRACTURE_CHECK((d[1] > 0) == twoTensile);
        // sigma_ij = sum_k R_ik R_jk d_k, VTK's order.
        auto component = [&](int i, int j)
        { return R(i, 0) * R(j, 0) * d[0] + R(i, 1) * R(j, 1) * d[1] + R(i, 2) * R(j, 2) * d[2]; };
        const double expected[6] = { component(0, 0), component(1, 1), component(2, 2),
          component(0, 1), component(1, 2), component(0, 2) };
        const TetStress s = Evaluate(F, m, law);
        double stored[6];
        StoreSymmetric(s.Cauchy, stored);
        const double scale = std::abs(d[0]) + std::abs(d[1]) + std::abs(d[2]);
        for (int k = 0; k < 6; ++k)
        {
          FRACTURE_CHECK_NEAR(stored[k] / scale, expected[k] / scale, 1e-12);
        }
        FRACTURE_CHECK_NEAR(RelativeError(s.F, F), 0.0, 1e-13);
        FRACTURE_CHECK_NEAR(s.J, J, 1e-14);
        const Matrix3 E = Vector3(e[0], e[1], e[2]).asDiagonal();
        FRACTURE_CHECK_NEAR(RelativeError(s.GreenStrain, E), 0.0, 1e-13);
        if (stvk)
        {
          const Matrix3 S = Vector3(pk2[0], pk2[1], pk2[2]).asDiagonal();
          FRACTURE_CHECK_NEAR(RelativeError(s.PK2, S), 0.0, 1e-12);
          FRACTURE_CHECK_NEAR(RelativeError(s.P, R * U * S), 0.0, 1e-12);
        }
        else
        {
          Matrix3 P = Matrix3::Zero();
          for (int i = 0; i < 3; ++i)
          {
            P(i, i) = 2 * mu * (u[i] - 1) + lambda * (J - 1) * J / u[i];
          }
          FRACTURE_CHECK_NEAR(RelativeError(s.P, R * P), 0.0, 1e-12);
        }
        for (int i = 0; i < 3; ++i)
        {
          FRACTURE_CHECK_NEAR(s.Principal(i) / scale, d[i] / scale, 1e-12);
          FRACTURE_CHECK_NEAR(SameAxis(s.Directions.col(i), R.col(i)), 1.0, 1e-12);
        }
        CheckPrincipal(s);
        // Nodal forces from the deformed faces; the tensile part from sigma's positive part.
        const Matrix3 sigma = R * Vector3(d[0], d[1], d[2]).asDiagonal() * R.transpose();
        const Matrix3 positive =
          R * Vector3(d[0], twoTensile ? d[1] : 0.0, 0.0).asDiagonal() * R.transpose();
        const Eigen::Matrix<double, 3, 4> f = FaceForces(F, sigma), fp = FaceForces(F, positive);
        const double fscale = f.cwiseAbs().maxCoeff();
        FRACTURE_CHECK_NEAR(
          (s.Tensile + s.Compressive - f).cwiseAbs().maxCoeff() / fscale, 0.0, 1e-12);
        FRACTURE_CHECK_NEAR((s.Tensile - fp).cwiseAbs().maxCoeff() / fscale, 0.0, 1e-12);
        FRACTURE_CHECK_NEAR((s.Compressive - (f - fp)).cwiseAbs().maxCoeff() / fscale, 0.0, 1e-12);
      }
    }
  }

  // Hydrostatic compression F = s I: S = (3 lambda + 2 mu) (s^2 - 1) / 2 I, sigma = S / s.
  {
    const double c = 0.98;
    const TetStress s = Evaluate(c * I, m, MaterialLaw::StVenantKirchhoff);
    const double S = (3 * lambda + 2 * mu) * (c * c - 1) / 2;
    FRACTURE_CHECK_NEAR(RelativeError(s.PK2, S * I), 0.0, 1e-10);
    FRACTURE_CHECK_NEAR(RelativeError(s.Cauchy, (S / c) * I), 0.0, 1e-10);
    CheckPrincipal(s); // a triple eigenvalue
    FRACTURE_CHECK_NEAR(
      s.Tensile.cwiseAbs().maxCoeff(), 0.0, 1e-6 * s.Compressive.cwiseAbs().maxCoeff());
  }

  // Rigid rotation by 30 degrees: no StVK or corotated stress; the linear law's spurious one.
  {
    const double t = M_PI / 6;
    const Matrix3 R = Eigen::AngleAxisd(t, Vector3::UnitZ()).toRotationMatrix();
    for (MaterialLaw law : { MaterialLaw::StVenantKirchhoff, MaterialLaw::Corotated })
    {
      const TetStress s = Evaluate(R, m, law);
      FRACTURE_CHECK_NEAR(s.Cauchy.cwiseAbs().maxCoeff() / mu, 0.0, 1e-12);
      FRACTURE_CHECK_NEAR((s.Tensile + s.Compressive).cwiseAbs().maxCoeff() / mu, 0.0, 1e-12);
    }
    const TetStress l = Evaluate(R, m, MaterialLaw::Linear);
    const double e = std::cos(t) - 1;
    Matrix3 eps = Matrix3::Zero();
    eps(0, 0) = eps(1, 1) = e;
    FRACTURE_CHECK_NEAR(RelativeError(l.Cauchy, lambda * 2 * e * I + 2 * mu * eps), 0.0, 1e-10);
  }

  // Nodal forces are minus the gradient of V0 W by central differences, for every law, also
  // with a large and an inverting deformation; they sum to zero.
  {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    Matrix3 DmInv;
    double V0;
    ReferenceShape(X[0], X[1], X[2], X[3], DmInv, V0);
    for (MaterialLaw law :
      { MaterialLaw::StVenantKirchhoff, MaterialLaw::Linear, MaterialLaw::Corotated })
    {
      for (double size : { 0.05, 0.3, 1.5 })
      {
        double x[4][3];
        const double* xp[4];
        for (int k = 0; k < 4; ++k)
        {
          for (int i = 0; i < 3; ++i)
          {
            x[k][i] = X[k][i] + size * u(random);
          }
          xp[k] = x[k];
        }
        TetStress s;
        EvaluateTet(DmInv, V0, xp, nullptr, m, law, s);
        const Eigen::Matrix<double, 3, 4> f = s.Tensile + s.Compressive;
        auto energy = [&]()
        {
          Matrix3 Ds;
          for (int i = 0; i < 3; ++i)
          {
            for (int k = 0; k < 3; ++k)
            {
              Ds(i, k) = x[k + 1][i] - x[0][i];
            }
          }
          return V0 * StrainEnergyDensity(Ds * DmInv, m, law);
        };
        double worst = 0.0;
        for (int k = 0; k < 4; ++k)
        {
          for (int i = 0; i < 3; ++i)
          {
            const double h = 1e-6, keep = x[k][i];
            x[k][i] = keep + h;
            const double ep = energy();
            x[k][i] = keep - h;
            const double em = energy();
            x[k][i] = keep;
            worst = std::max(worst, std::abs(-(ep - em) / (2 * h) - f(i, k)));
          }
        }
        FRACTURE_CHECK_NEAR(worst / f.cwiseAbs().maxCoeff(), 0.0, 1e-6);
        FRACTURE_CHECK_NEAR(
          f.rowwise().sum().cwiseAbs().maxCoeff() / f.cwiseAbs().maxCoeff(), 0.0, 1e-12);
        FRACTURE_CHECK(std::isfinite(s.Cauchy.sum()) && std::isfinite(s.PK2.sum()));
      }
    }
  }

  // Damping: rigid spin gives no damping stress; a stretching rate gives phi tr + 2 psi.
  {
    ElasticMaterial d = m;
    d.Phi = 1e3;
    d.Psi = 2e3;
    Matrix3 spin;
    spin << 0, -1, 0, 1, 0, 0, 0, 0, 0;
    // At rest the elastic stress is round-off times the modulus: subtract it.
    const Matrix3 elastic = Evaluate(I, m, MaterialLaw::StVenantKirchhoff).Cauchy;
    const TetStress rigid = Evaluate(I, d, MaterialLaw::StVenantKirchhoff, &spin);
    FRACTURE_CHECK_NEAR((rigid.Cauchy - elastic).cwiseAbs().maxCoeff(), 0.0, 1e-9);
    const Matrix3 rate = Vector3(1.0, 0.0, 0.0).asDiagonal();
    const TetStress stretching = Evaluate(I, d, MaterialLaw::StVenantKirchhoff, &rate);
    FRACTURE_CHECK_NEAR(stretching.Cauchy(0, 0) - elastic(0, 0), 1e3 + 2 * 2e3, 1e-9);
    FRACTURE_CHECK_NEAR(stretching.Cauchy(1, 1) - elastic(1, 1), 1e3, 1e-9);
  }

  // Eigen-solver: exactly and nearly repeated eigenvalues under random rotations.
  {
    std::mt19937 random(11);
    std::normal_distribution<double> n(0.0, 1.0);
    for (const Vector3& d : { Vector3(2, 1, 1), Vector3(1, 1, 1), Vector3(1 + 1e-9, 1, -3),
           Vector3(5, 5 - 1e-12, 5 + 1e-12), Vector3(1e6, 1e6 * (1 + 1e-10), -2e5) })
    {
      for (int trial = 0; trial < 50; ++trial)
      {
        const Matrix3 Q = Eigen::Quaterniond(n(random), n(random), n(random), n(random))
                            .normalized()
                            .toRotationMatrix();
        const Matrix3 A = Q * d.asDiagonal() * Q.transpose();
        Vector3 values;
        Matrix3 vectors;
        SymmetricEigen(A, values, vectors);
        Vector3 sorted = d;
        std::sort(sorted.data(), sorted.data() + 3, std::greater<double>());
        FRACTURE_CHECK_NEAR(
          (values - sorted).cwiseAbs().maxCoeff() / d.cwiseAbs().maxCoeff(), 0.0, 1e-13);
        FRACTURE_CHECK_NEAR((vectors.transpose() * vectors - I).cwiseAbs().maxCoeff(), 0.0, 1e-12);
        FRACTURE_CHECK_NEAR((A * vectors - vectors * values.asDiagonal()).cwiseAbs().maxCoeff() /
            d.cwiseAbs().maxCoeff(),
          0.0, 1e-12);
        FRACTURE_CHECK_NEAR(vectors.determinant(), 1.0, 1e-12);
      }
    }
  }

  // The positive part: definite matrices (Gershgorin's shortcut: the matrix itself, or zero)
  // and indefinite ones (through the eigen-decomposition) against Q max(D, 0) Q^T.
  {
    const Matrix3 Q = Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized()).toRotationMatrix();
    for (const Vector3& d : { Vector3(3, 2, 1), Vector3(-1, -2, -5), Vector3(4, -1, -2),
           Vector3(4, 1, -2), Vector3(2, 0, -3), Vector3(0, 0, 0) })
    {
      const Matrix3 expected = Q * d.cwiseMax(0.0).asDiagonal() * Q.transpose();
      FRACTURE_CHECK_NEAR(
        RelativeError(PositivePart(Q * d.asDiagonal() * Q.transpose()), expected), 0.0, 1e-12);
    }
    // Diagonally dominant: decided by the discs alone, exactly.
    Matrix3 A;
    A << 5, 1, -1, 1, 4, 2, -1, 2, 6;
    FRACTURE_CHECK(PositivePart(A) == A);
    FRACTURE_CHECK(PositivePart(-A) == Matrix3::Zero());
  }

  // Separation tensor: a node pulled by one element only (an unbalanced load) gets nothing;
  // two opposite tensile forces give their magnitude along their axis.
  {
    const double f[3] = { 3, 0, 4 }, zero[3] = { 0, 0, 0 };
    double sum[6] = { 0, 0, 0, 0, 0, 0 }, out[6];
    AddOuterOverNorm(f, 1.0, sum);
    SeparationTensor(f, zero, sum, out);
    for (double c : out)
    {
      FRACTURE_CHECK_NEAR(c, 0.0, 1e-15);
    }
    const double a[3] = { 2, 0, 0 }, b[3] = { -2, 0, 0 };
    double pair[6] = { 0, 0, 0, 0, 0, 0 };
    AddOuterOverNorm(a, 1.0, pair);
    AddOuterOverNorm(b, 1.0, pair);
    SeparationTensor(zero, zero, pair, out);
    FRACTURE_CHECK_NEAR(out[0], 2.0, 1e-15);
    FRACTURE_CHECK_NEAR(out[1] + out[2] + out[3] + out[4] + out[5], 0.0, 1e-15);

    // Two opposite compressive forces (0, 0, +-3): m(sum f-) = 0, sum m(f-) = 6 zz, so
    // varsigma = -3 zz: its largest eigenvalue is 0, compression opens nothing.
    const double up[3] = { 0, 0, 3 }, down[3] = { 0, 0, -3 };
    double squeeze[6] = { 0, 0, 0, 0, 0, 0 };
    AddOuterOverNorm(up, -1.0, squeeze);
    AddOuterOverNorm(down, -1.0, squeeze);
    SeparationTensor(zero, zero, squeeze, out);
    const double pinched[6] = { 0, 0, -3, 0, 0, 0 };
    for (int k = 0; k < 6; ++k)
    {
      FRACTURE_CHECK_NEAR(out[k], pinched[k], 1e-15);
    }

    // A mixed node, by hand: tensile (+-1, 0, 0) from two elements, compressive (0, 2, 0) and
    // (0, 1, 1). sum m(f+) = 2 xx, m(sum f+) = 0; m(sum f-) = [0 0 0; 0 9 3; 0 3 1] / sqrt 10,
    // sum m(f-) = diag(0, 2, 0) + [0 0 0; 0 1 1; 0 1 1] / sqrt 2; varsigma is half of
    // sum m(f+) - m(sum f+) + m(sum f-) - sum m(f-).
    const double t1[3] = { 1, 0, 0 }, t2[3] = { -1, 0, 0 }, c1[3] = { 0, 2, 0 },
                 c2[3] = { 0, 1, 1 };
    double mixed[6] = { 0, 0, 0, 0, 0, 0 };
    AddOuterOverNorm(t1, 1.0, mixed);
    AddOuterOverNorm(t2, 1.0, mixed);
    AddOuterOverNorm(c1, -1.0, mixed);
    AddOuterOverNorm(c2, -1.0, mixed);
    const double tensileSum[3] = { 0, 0, 0 }, compressiveSum[3] = { 0, 3, 1 };
    SeparationTensor(tensileSum, compressiveSum, mixed, out);
    const double r10 = std::sqrt(10.0), r2 = std::sqrt(2.0);
    const double expected[6] = { 1.0, 0.5 * (9.0 / r10 - 2.0 - 1.0 / r2),
      0.5 * (1.0 / r10 - 1.0 / r2), 0.0, 0.5 * (3.0 / r10 - 1.0 / r2), 0.0 }; // XX YY ZZ XY YZ XZ
    for (int k = 0; k < 6; ++k)
    {
      FRACTURE_CHECK_NEAR(out[k], expected[k], 1e-14);
    }
  }
  return FRACTURE_TEST_RESULT();
}
