// The invariants every sequence of splits must keep (DESIGN.md, "Splitting"), checked on a
// CrackRemesher: positive tets above a volume floor, material volume and surface area
// conserved (a hanging node would open a gap and change the area), no face in more than
// two tets, crack faces in coincident pairs of opposite orientation.
#ifndef fracture_RemesherInvariants_h
#define fracture_RemesherInvariants_h

#include "CrackRemesher.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

namespace fracture_test
{
struct MeshMeasures
{
  double Volume = 0.0;
  double MinVolume = 1e300;
  double SurfaceArea = 0.0; // boundary faces that are not crack faces
  double CrackArea = 0.0;   // both sides counted
  std::size_t CrackFaces = 0;
};

inline void Sub(const double* a, const double* b, double* r)
{
  r[0] = a[0] - b[0];
  r[1] = a[1] - b[1];
  r[2] = a[2] - b[2];
}

inline void Cross(const double* a, const double* b, double* r)
{
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}

// Measures the mesh and checks the face invariants; a non-empty string names a violation.
inline std::string Measure(const fracture::CrackRemesher& mesh, MeshMeasures& m)
{
  using Id = fracture::CrackRemesher::Id;
  const std::vector<double>& X = mesh.GetMaterialPoints();
  const std::vector<Id>& T = mesh.GetTets();
  m = MeshMeasures();
  std::map<std::array<Id, 3>, int> faceUses;
  for (Id t = 0; t < mesh.GetNumberOfTets(); ++t)
  {
    const Id* v = &T[4 * t];
    double e1[3], e2[3], e3[3], c[3];
    Sub(&X[3 * v[1]], &X[3 * v[0]], e1);
    Sub(&X[3 * v[2]], &X[3 * v[0]], e2);
    Sub(&X[3 * v[3]], &X[3 * v[0]], e3);
    Cross(e1, e2, c);
    const double volume = (c[0] * e3[0] + c[1] * e3[1] + c[2] * e3[2]) / 6.0;
    m.Volume += volume;
    m.MinVolume = std::min(m.MinVolume, volume);
    const int faces[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
    for (const auto& f : faces)
    {
      std::array<Id, 3> key = { v[f[0]], v[f[1]], v[f[2]] };
      std::sort(key.begin(), key.end());
      if (++faceUses[key] > 2)
      {
        return "a face belongs to three or more tets";
      }
    }
  }
  std::vector<Id> boundary;
  std::vector<char> isCrack;
  mesh.ComputeBoundary(boundary, isCrack);
  // Crack faces pair up: the same canonical points, opposite area vectors.
  std::map<std::array<Id, 3>, std::array<double, 3>> crackNormals;
  for (std::size_t i = 0; i < isCrack.size(); ++i)
  {
    const Id* f = &boundary[3 * i];
    double e1[3], e2[3], n[3];
    Sub(&X[3 * f[1]], &X[3 * f[0]], e1);
    Sub(&X[3 * f[2]], &X[3 * f[0]], e2);
    Cross(e1, e2, n);
    const double area = 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!isCrack[i])
    {
      m.SurfaceArea += area;
      continue;
    }
    m.CrackArea += area;
    ++m.CrackFaces;
    std::array<Id, 3> key = { mesh.GetCanonical(f[0]), mesh.GetCanonical(f[1]),
      mesh.GetCanonical(f[2]) };
    std::sort(key.begin(), key.end());
    auto [it, first] = crackNormals.emplace(key, std::array<double, 3>{ n[0], n[1], n[2] });
    if (!first)
    {
      const double s = std::abs(it->second[0] + n[0]) + std::abs(it->second[1] + n[1]) +
        std::abs(it->second[2] + n[2]);
      if (s > 1e-12 * (area + 1e-300))
      {
        return "two crack faces coincide but are not of opposite orientation";
      }
      crackNormals.erase(it);
    }
  }
  if (!crackNormals.empty())
  {
    return "a crack face has no twin";
  }
  return "";
}
}

#endif
