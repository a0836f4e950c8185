#include "FractureCriteria.h"

#include "Elasticity.h"

#include <cmath>
#include <limits>

namespace fracture
{

double EvaluateCriterion(const double* t, const CriterionParameters& p, double normal[3])
{
  for (int k = 0; k < 6; ++k)
  {
    if (!std::isfinite(t[k]))
    {
      normal[0] = normal[1] = normal[2] = 0.0;
      return std::numeric_limits<double>::quiet_NaN();
    }
  }
  Vector3 s;
  Matrix3 v;
  SymmetricEigen(LoadSymmetric(t), s, v);
  Vector3 n = v.col(0);
  double value = s(0);
  switch (p.Kind)
  {
    case Criterion::VonMises:
      value = std::sqrt(
        0.5 * ((s(0) - s(1)) * (s(0) - s(1)) + (s(1) - s(2)) * (s(1) - s(2)) + (s(2) - s(0)) * (s(2) - s(0))));
      n = (v.col(0) + v.col(2)) / std::sqrt(2.0);
      break;
    case Criterion::Tresca:
      value = s(0) - s(2);
      n = (v.col(0) + v.col(2)) / std::sqrt(2.0);
      break;
    case Criterion::MohrCoulomb:
    {
      const double r = p.TensileToCompressive; // St / Sc in (0, 1] for brittle materials
      value = s(0) - r * s(2);
      const double sinPhi = (1.0 - r) / (1.0 + r);
      const double angle = 0.25 * M_PI + 0.5 * std::asin(sinPhi);
      n = std::cos(angle) * v.col(2) + std::sin(angle) * v.col(0);
      break;
    }
    case Criterion::SeparationTensor:
    case Criterion::MaxPrincipalStress:
    default:
      break;
  }
  normal[0] = n(0);
  normal[1] = n(1);
  normal[2] = n(2);
  return value;
}

}
