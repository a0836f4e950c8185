#include "TetGenTetrahedralize.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fracture
{
namespace
{
struct EdgeUse
{
  std::int64_t Low, High; // sorted end points
  std::int64_t Triangle;
  bool Forward; // traversed from Low to High
  bool operator<(const EdgeUse& o) const
  {
    return Low != o.Low ? Low < o.Low : (High != o.High ? High < o.High : Triangle < o.Triangle);
  }
};

int FindRoot(std::vector<int>& parent, int i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

// Each shell's triangles, in order.
std::vector<std::vector<std::size_t>> TrianglesOfShells(
  std::size_t numberOfTriangles, const SurfaceAnalysis& topology)
{
  std::vector<std::vector<std::size_t>> trianglesOfShell(topology.NumberOfShells);
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    trianglesOfShell[topology.ShellOfTriangle[t]].push_back(t);
  }
  return trianglesOfShell;
}

// Whether the closed shell of these triangles winds around x: its winding number (the
// triangles' solid angles seen from x, summed, over 4 pi) is +-1 inside and 0 outside.
bool Encloses(const double* points, const std::int64_t* triangles,
  const std::vector<std::size_t>& shellTriangles, const double x[3])
{
  using Vec = Eigen::Vector3d;
  const Vec p = Vec::Map(x);
  double solidAngles = 0.0;
  for (const std::size_t t : shellTriangles)
  {
    const Vec a = Vec::Map(points + 3 * triangles[3 * t]) - p;
    const Vec b = Vec::Map(points + 3 * triangles[3 * t + 1]) - p;
    const Vec c = Vec::Map(points + 3 * triangles[3 * t + 2]) - p;
    // Van Oosterom and Strackee's formula for the solid angle of a triangle.
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    solidAngles += 2.0 *
      std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
  }
  return std::abs(solidAngles) > 2.0 * std::acos(-1.0); // |winding number| > 1/2
}

// The two candidates for a point just inside a shell, -normal side first: next to the centre
// of its largest triangle, a tenth of its inradius off it. False when no triangle of the
// shell has a positive area.
bool InteriorCandidates(const double* points, const std::int64_t* triangles,
  const std::vector<std::size_t>& shellTriangles, double candidates[6])
{
  using Vec = Eigen::Vector3d;
  double bestArea = -1.0;
  Vec centre = Vec::Zero(), normal = Vec::Zero();
  double inradius = 0.0;
  for (const std::size_t t : shellTriangles)
  {
    const Vec a = Vec::Map(points + 3 * triangles[3 * t]);
    const Vec b = Vec::Map(points + 3 * triangles[3 * t + 1]);
    const Vec c = Vec::Map(points + 3 * triangles[3 * t + 2]);
    const Vec n = (b - a).cross(c - a);
    const double area = 0.5 * n.norm();
    if (area > bestArea)
    {
      bestArea = area;
      centre = (a + b + c) / 3.0;
      normal = n.normalized();
      inradius = 2.0 * area / ((b - a).norm() + (c - b).norm() + (a - c).norm());
    }
  }
  if (bestArea <= 0.0)
  {
    return false;
  }
  int k = 0;
  for (const double side : { -1.0, 1.0 })
  {
    Vec::Map(candidates + 3 * k++) = centre + side * 0.1 * inradius * normal;
  }
  return true;
}
}

SurfaceAnalysis AnalyzeSurface(const std::int64_t* triangles, std::size_t numberOfTriangles)
{
  SurfaceAnalysis result;
  std::vector<EdgeUse> uses;
  uses.reserve(3 * numberOfTriangles);
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    const std::int64_t* v = triangles + 3 * t;
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2])
    {
      ++result.DegenerateTriangles;
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const std::int64_t a = v[k], b = v[(k + 1) % 3];
      uses.push_back({ std::min(a, b), std::max(a, b), static_cast<std::int64_t>(t), a < b });
    }
  }
  std::sort(uses.begin(), uses.end());

  std::vector<int> parent(numberOfTriangles);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0; i < uses.size();)
  {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].Low == uses[i].Low && uses[j].High == uses[i].High)
    {
      ++j;
    }
    const std::size_t count = j - i;
    if (count == 1)
    {
      ++result.BoundaryEdges;
    }
    else if (count > 2)
    {
      ++result.NonManifoldEdges;
    }
    else if (uses[i].Forward == uses[i + 1].Forward)
    {
      ++result.MisorientedEdges;
    }
    for (std::size_t k = i + 1; k < j; ++k)
    {
      const int a = FindRoot(parent, static_cast<int>(uses[i].Triangle));
      const int b = FindRoot(parent, static_cast<int>(uses[k].Triangle));
      parent[std::max(a, b)] = std::min(a, b);
    }
    i = j;
  }

  // Number the shells in order of their first triangle.
  result.ShellOfTriangle.assign(numberOfTriangles, -1);
  std::vector<int> shellOfRoot(numberOfTriangles, -1);
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    const int root = FindRoot(parent, static_cast<int>(t));
    if (shellOfRoot[root] < 0)
    {
      shellOfRoot[root] = result.NumberOfShells++;
    }
    result.ShellOfTriangle[t] = shellOfRoot[root];
  }
  return result;
}

std::vector<double> ShellVolumes(const double* points, const std::int64_t* triangles,
  std::size_t numberOfTriangles, const SurfaceAnalysis& topology)
{
  std::vector<double> volume(topology.NumberOfShells, 0.0);
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    const double* a = points + 3 * triangles[3 * t];
    const double* b = points + 3 * triangles[3 * t + 1];
    const double* c = points + 3 * triangles[3 * t + 2];
    // a . (b x c) / 6 is the signed volume of the tet (origin, a, b, c).
    volume[topology.ShellOfTriangle[t]] +=
      (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
        a[2] * (b[0] * c[1] - b[1] * c[0])) /
      6.0;
  }
  return volume;
}

bool IsInsideShell(const double* points, const std::int64_t* triangles,
  std::size_t numberOfTriangles, const SurfaceAnalysis& topology, int shell, const double x[3])
{
  return Encloses(points, triangles, TrianglesOfShells(numberOfTriangles, topology)[shell], x);
}

ShellNesting NestShells(const double* points, const std::int64_t* triangles,
  std::size_t numberOfTriangles, const SurfaceAnalysis& topology)
{
  const std::vector<std::vector<std::size_t>> trianglesOfShell =
    TrianglesOfShells(numberOfTriangles, topology);
  auto isInside = [&](int shell, const double x[3])
  { return Encloses(points, triangles, trianglesOfShell[shell], x); };
  const int n = topology.NumberOfShells;
  ShellNesting nesting;
  nesting.InteriorPoints.resize(3 * static_cast<std::size_t>(n));
  for (int s = 0; s < n; ++s)
  {
    double candidates[6];
    const double* chosen = nullptr;
    if (InteriorCandidates(points, triangles, trianglesOfShell[s], candidates))
    {
      for (const double* candidate : { candidates, candidates + 3 })
      {
        if (!chosen && isInside(s, candidate))
        {
          chosen = candidate;
        }
      }
    }
    if (!chosen)
    {
      nesting.EmptyShell = s;
      nesting.InteriorPoints.clear();
      return nesting;
    }
    std::copy(chosen, chosen + 3, &nesting.InteriorPoints[3 * s]);
  }
  nesting.Depth.assign(n, 0);
  for (int s = 0; s < n; ++s)
  {
    for (int o = 0; o < n; ++o)
    {
      nesting.Depth[s] += (o != s && isInside(o, &nesting.InteriorPoints[3 * s])) ? 1 : 0;
    }
  }
  return nesting;
}

}
