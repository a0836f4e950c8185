#include "SurfaceTopology.h"

#include <algorithm>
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
}

SurfaceTopology AnalyzeSurface(const std::int64_t* triangles, std::size_t numberOfTriangles)
{
  SurfaceTopology result;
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
  std::size_t numberOfTriangles, const SurfaceTopology& topology)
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

}
