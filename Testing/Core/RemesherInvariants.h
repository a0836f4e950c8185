// The invariants every sequence of splits must keep (DESIGN.md, "Splitting"), checked on a
// CrackRemesher: positive tets above a volume floor, material volume and surface area
// conserved (a hanging node, or a crack face without its twin, would add surface area), no
// face in more than two tets, crack faces in coincident pairs of opposite orientation.
#ifndef fracture_RemesherInvariants_h
#define fracture_RemesherInvariants_h

#include "CrackRemesher.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <unordered_map>
#include <string>

namespace fracture_test
{
struct TripleHash
{
  std::size_t operator()(const std::array<fracture::CrackRemesher::Id, 3>& k) const
  {
    std::size_t h = 1469598103934665603ull;
    for (auto v : k)
    {
      h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull;
    }
    return h;
  }
};
template <typename T>
using TripleMap = std::unordered_map<std::array<fracture::CrackRemesher::Id, 3>, T, TripleHash>;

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
// Independent of the remesher's own ComputeBoundary.
inline std::string Measure(const fracture::CrackRemesher& mesh, MeshMeasures& m)
{
  using Id = fracture::CrackRemesher::Id;
  const std::vector<double>& X = mesh.GetMaterialPoints();
  const std::vector<Id>& T = mesh.GetTets();
  m = MeshMeasures();
  struct FaceUse
  {
    int Count = 0;
    std::array<Id, 3> Oriented;
  };
  TripleMap<FaceUse> faceUses;
  faceUses.reserve(4 * mesh.GetNumberOfTets());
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
      const std::array<Id, 3> oriented = { v[f[0]], v[f[1]], v[f[2]] };
      std::array<Id, 3> key = oriented;
      std::sort(key.begin(), key.end());
      FaceUse& use = faceUses[key];
      use.Oriented = oriented;
      if (++use.Count > 2)
      {
        return "a face belongs to three or more tets";
      }
    }
  }
  // Boundary faces: crack faces pair up (the same canonical points, opposite area vectors),
  // the others are the body's surface.
  TripleMap<std::array<double, 4>> crackNormals; // area vector and area of the first side
  for (const auto& entry : faceUses)
  {
    if (entry.second.Count != 1)
    {
      continue;
    }
    const std::array<Id, 3>& f = entry.second.Oriented;
    double e1[3], e2[3], n[3];
    Sub(&X[3 * f[1]], &X[3 * f[0]], e1);
    Sub(&X[3 * f[2]], &X[3 * f[0]], e2);
    Cross(e1, e2, n);
    const double area = 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    // Round-off of the cross product scales with the edges, not with the (maybe tiny) area,
    // and the edges carry the round-off of the coordinates they are differences of (points
    // interpolated from interpolated points, many generations deep after heavy
    // fragmentation: up to 1e-11 of l1 l2 was measured). Twins of the same orientation
    // would give |n1 + n2| = 4 area.
    const double l1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
    const double l2 = std::sqrt(e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2]);
    double coordinate = 0.0;
    for (Id p : f)
    {
      for (int i = 0; i < 3; ++i)
      {
        coordinate = std::max(coordinate, std::abs(X[3 * p + i]));
      }
    }
    const double tolerance = 1e-10 * l1 * l2 + 1e-14 * coordinate * (l1 + l2);
    std::array<Id, 3> key = { mesh.GetCanonical(f[0]), mesh.GetCanonical(f[1]),
      mesh.GetCanonical(f[2]) };
    std::sort(key.begin(), key.end());
    auto [it, first] = crackNormals.emplace(key, std::array<double, 4>{ n[0], n[1], n[2], area });
    if (!first)
    {
      const double s = std::abs(it->second[0] + n[0]) + std::abs(it->second[1] + n[1]) +
        std::abs(it->second[2] + n[2]);
      if (s > tolerance)
      {
        return "two crack faces coincide but are not of opposite orientation: " + [&] {
          char numbers[128];
          std::snprintf(numbers, sizeof numbers, "|n1 + n2| = %g, tolerance %g, area %g", s,
            tolerance, area);
          return std::string(numbers);
        }();
      }
      m.CrackArea += area + it->second[3];
      m.CrackFaces += 2;
      crackNormals.erase(it);
    }
  }
  // Faces without a twin are the body's surface (a crack face without its twin would show
  // as surface area that was not there before).
  for (const auto& entry : crackNormals)
  {
    m.SurfaceArea += entry.second[3];
  }
  return "";
}
}

#endif
