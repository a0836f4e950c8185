#include "FractureCriterion.h"

#include "Elasticity.h"
#include "ElasticityBatch.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>

namespace fracture
{

namespace
{
// The criterion's value and plane normal from the eigenvalues s (descending) and the unit
// eigenvectors v1 of the largest and v3 of the smallest.
double FromEigen(const Vector3& s, const Vector3& v1, const Vector3& v3,
  const CriterionParameters& p, double normal[3])
{
  Vector3 n = v1;
  double value = s(0);
  switch (p.Kind)
  {
    case Criterion::VonMises:
      value = std::sqrt(0.5 *
        ((s(0) - s(1)) * (s(0) - s(1)) + (s(1) - s(2)) * (s(1) - s(2)) +
          (s(2) - s(0)) * (s(2) - s(0))));
      n = (v1 + v3) / std::sqrt(2.0);
      break;
    case Criterion::Tresca:
      value = s(0) - s(2);
      n = (v1 + v3) / std::sqrt(2.0);
      break;
    case Criterion::MohrCoulomb:
    {
      const double r = p.TensileToCompressive; // St / Sc in (0, 1] for brittle materials
      value = s(0) - r * s(2);
      const double sinPhi = (1.0 - r) / (1.0 + r);
      const double angle = 0.25 * M_PI + 0.5 * std::asin(sinPhi);
      n = std::cos(angle) * v3 + std::sin(angle) * v1;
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

bool Finite(const double* t)
{
  for (int k = 0; k < 6; ++k)
  {
    if (!std::isfinite(t[k]))
    {
      return false;
    }
  }
  return true;
}
}

double EvaluateCriterion(const double* t, const CriterionParameters& p, double normal[3])
{
  if (!Finite(t))
  {
    normal[0] = normal[1] = normal[2] = 0.0;
    return std::numeric_limits<double>::quiet_NaN();
  }
  Vector3 s;
  Matrix3 v;
  SymmetricEigen(LoadSymmetric(t), s, v);
  return FromEigen(s, v.col(0), v.col(2), p, normal);
}

void EvaluateCriteria(const double* tensors, std::ptrdiff_t count, const CriterionParameters& p,
  double* values, double* normals)
{
  constexpr int W = TetBatchWidth;
  EigenBatch b;
  for (std::ptrdiff_t i0 = 0; i0 < count; i0 += W)
  {
    const int n = static_cast<int>(std::min<std::ptrdiff_t>(W, count - i0));
    int lanes = 0;
    std::ptrdiff_t entity[W];
    for (int l = 0; l < n; ++l)
    {
      const double* t = tensors + 6 * (i0 + l);
      if (!Finite(t))
      {
        values[i0 + l] = EvaluateCriterion(t, p, normals + 3 * (i0 + l));
        continue;
      }
      entity[lanes] = i0 + l;
      for (int k = 0; k < 6; ++k)
      {
        b.Tensor[k][lanes] = t[k];
      }
      ++lanes;
    }
    SymmetricEigenBatch(b, lanes);
    for (int l = 0; l < lanes; ++l)
    {
      const Vector3 s(b.Values[0][l], b.Values[1][l], b.Values[2][l]);
      const Vector3 v1(b.Largest[0][l], b.Largest[1][l], b.Largest[2][l]);
      const Vector3 v3(b.Smallest[0][l], b.Smallest[1][l], b.Smallest[2][l]);
      values[entity[l]] = FromEigen(s, v1, v3, p, normals + 3 * entity[l]);
    }
  }
}

void SymmetricTensorOrder(TensorLayout layout, int order[6])
{
  static const int orders[3][6] = { { 0, 1, 2, 3, 4, 5 }, { 0, 1, 2, 3, 5, 4 },
    { 0, 1, 2, 5, 3, 4 } };
  const int* o = orders[static_cast<int>(layout)];
  std::copy(o, o + 6, order);
}

bool SymmetricTensorOrderFromNames(const char* const names[6], int order[6])
{
  int found[6];
  bool seen[6] = { false, false, false, false, false, false };
  for (int c = 0; c < 6; ++c)
  {
    // The last two characters that are letters or digits.
    const char* name = names[c] ? names[c] : "";
    int axes[2] = { -1, -1 }, count = 0;
    for (std::size_t i = std::strlen(name); i-- > 0 && count < 2;)
    {
      if (!std::isalnum(static_cast<unsigned char>(name[i])))
      {
        continue;
      }
      const char* axis = std::strchr("xyz123", std::tolower(static_cast<unsigned char>(name[i])));
      if (!axis)
      {
        return false;
      }
      axes[1 - count++] = static_cast<int>(axis - "xyz123") % 3;
    }
    if (count < 2)
    {
      return false;
    }
    // VTK's index of the pair: the diagonal 0-2, then XY 3, YZ 4, XZ 5.
    const int a = std::min(axes[0], axes[1]), b = std::max(axes[0], axes[1]);
    const int k = a == b ? a : (a == 0 && b == 1) ? 3 : (a == 1 && b == 2) ? 4 : 5;
    if (seen[k])
    {
      return false;
    }
    seen[k] = true;
    found[k] = c;
  }
  std::copy(found, found + 6, order);
  return true;
}

}
