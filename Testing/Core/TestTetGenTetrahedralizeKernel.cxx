// Closed, open, misoriented, non-manifold and multi-shell triangle sets with known answers,
// and how shells nest: cubes in cubes, cubes apart.
#include "KernelTest.h"
#include "TetGenTetrahedralize.h"

#include <cstdint>
#include <vector>

using fracture::AnalyzeSurface;

namespace
{
// Axis-aligned cubes as one surface: 8 points and 12 outward triangles each (`inward` flips
// them).
struct Cubes
{
  std::vector<double> Points;
  std::vector<std::int64_t> Triangles;

  void Add(double x, double y, double z, double side, bool inward = false)
  {
    const std::int64_t first = static_cast<std::int64_t>(this->Points.size() / 3);
    for (int v = 0; v < 8; ++v) // v = i + 2 j + 4 k
    {
      this->Points.insert(this->Points.end(),
        { x + side * (v & 1), y + side * ((v >> 1) & 1), z + side * ((v >> 2) & 1) });
    }
    const int outward[12][3] = { { 0, 2, 3 }, { 0, 3, 1 }, { 4, 5, 7 }, { 4, 7, 6 }, { 0, 1, 5 },
      { 0, 5, 4 }, { 2, 6, 7 }, { 2, 7, 3 }, { 0, 4, 6 }, { 0, 6, 2 }, { 1, 3, 7 }, { 1, 7, 5 } };
    for (const auto& t : outward)
    {
      this->Triangles.insert(this->Triangles.end(),
        { first + t[0], first + (inward ? t[2] : t[1]), first + (inward ? t[1] : t[2]) });
    }
  }
  std::size_t NumberOfTriangles() const { return this->Triangles.size() / 3; }
};

// The shells' nesting depths (and the whole nesting when asked for).
std::vector<int> Depths(const Cubes& cubes, fracture::ShellNesting* nesting = nullptr)
{
  const std::size_t n = cubes.NumberOfTriangles();
  const fracture::SurfaceAnalysis topology = AnalyzeSurface(cubes.Triangles.data(), n);
  const fracture::ShellNesting result =
    fracture::NestShells(cubes.Points.data(), cubes.Triangles.data(), n, topology);
  if (nesting)
  {
    *nesting = result;
  }
  return result.Depth;
}
}

int main()
{
  // A unit right tetrahedron, outward oriented: volume 1/6.
  const std::vector<double> points = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1,
    /* a second tet shifted by 5 in x */ 5, 0, 0, 6, 0, 0, 5, 1, 0, 5, 0, 1 };
  const std::vector<std::int64_t> tet = { 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3 };

  auto closed = AnalyzeSurface(tet.data(), 4);
  FRACTURE_CHECK(closed.IsClosedManifold());
  FRACTURE_CHECK(closed.MisorientedEdges == 0);
  FRACTURE_CHECK(closed.NumberOfShells == 1);
  auto volumes = fracture::ShellVolumes(points.data(), tet.data(), 4, closed);
  FRACTURE_CHECK_NEAR(volumes[0], 1.0 / 6.0, 1e-15);

  // Drop one face: its three edges become boundary edges.
  auto open = AnalyzeSurface(tet.data(), 3);
  FRACTURE_CHECK(open.BoundaryEdges == 3);
  FRACTURE_CHECK(!open.IsClosedManifold());

  // Flip one face: its three edges are traversed twice the same way.
  std::vector<std::int64_t> flipped = tet;
  std::swap(flipped[0], flipped[1]);
  auto misoriented = AnalyzeSurface(flipped.data(), 4);
  FRACTURE_CHECK(misoriented.MisorientedEdges == 3);
  FRACTURE_CHECK(misoriented.IsClosedManifold());

  // Inward orientation gives a negative volume.
  std::vector<std::int64_t> inward = tet;
  for (int t = 0; t < 4; ++t)
  {
    std::swap(inward[3 * t], inward[3 * t + 1]);
  }
  auto in = AnalyzeSurface(inward.data(), 4);
  FRACTURE_CHECK_NEAR(
    fracture::ShellVolumes(points.data(), inward.data(), 4, in)[0], -1.0 / 6.0, 1e-15);

  // Two tets: two shells, each with its own volume.
  std::vector<std::int64_t> two = tet;
  for (std::int64_t v : tet)
  {
    two.push_back(v + 4);
  }
  auto shells = AnalyzeSurface(two.data(), 8);
  FRACTURE_CHECK(shells.NumberOfShells == 2);
  FRACTURE_CHECK(shells.ShellOfTriangle[0] == 0 && shells.ShellOfTriangle[7] == 1);
  auto twoVolumes = fracture::ShellVolumes(points.data(), two.data(), 8, shells);
  FRACTURE_CHECK_NEAR(twoVolumes[1], 1.0 / 6.0, 1e-15);

  // A fin: a third triangle on edge (0, 1) makes it non-manifold.
  std::vector<std::int64_t> fin = tet;
  fin.insert(fin.end(), { 0, 1, 4 });
  auto nonManifold = AnalyzeSurface(fin.data(), 5);
  FRACTURE_CHECK(nonManifold.NonManifoldEdges == 1);
  FRACTURE_CHECK(nonManifold.BoundaryEdges == 2);

  // A repeated vertex.
  std::vector<std::int64_t> degenerate = tet;
  degenerate.insert(degenerate.end(), { 1, 1, 2 });
  FRACTURE_CHECK(AnalyzeSurface(degenerate.data(), 5).DegenerateTriangles == 1);

  // Inside a closed shell, either way oriented; outside it, near or far.
  for (bool inward : { false, true })
  {
    Cubes cube;
    cube.Add(0, 0, 0, 2.0, inward);
    const std::size_t n = cube.NumberOfTriangles();
    const auto topology = AnalyzeSurface(cube.Triangles.data(), n);
    FRACTURE_CHECK(topology.IsClosedManifold() && topology.MisorientedEdges == 0);
    FRACTURE_CHECK_NEAR(
      fracture::ShellVolumes(cube.Points.data(), cube.Triangles.data(), n, topology)[0],
      inward ? -8.0 : 8.0, 1e-12);
    auto inside = [&](double x, double y, double z)
    {
      const double p[3] = { x, y, z };
      return fracture::IsInsideShell(cube.Points.data(), cube.Triangles.data(), n, topology, 0, p);
    };
    FRACTURE_CHECK(inside(1, 1, 1) && inside(0.01, 1.99, 0.5) && inside(1e-6, 1, 1));
    FRACTURE_CHECK(!inside(-1e-6, 1, 1) && !inside(3, 1, 1) && !inside(2.5, 2.5, 2.5));
    FRACTURE_CHECK(!inside(100, -50, 7));
  }

  // A cube inside a cube: depths 0 and 1 (the inner one a cavity), whichever way the inner
  // one is oriented; each interior point inside its own shell and, for the outer cube, not
  // in the cavity.
  for (bool inward : { false, true })
  {
    Cubes nested;
    nested.Add(0, 0, 0, 3.0);
    nested.Add(1, 1, 1, 1.0, inward);
    fracture::ShellNesting nesting;
    FRACTURE_CHECK(Depths(nested, &nesting) == std::vector<int>({ 0, 1 }));
    FRACTURE_CHECK(nesting.EmptyShell == -1 && nesting.InteriorPoints.size() == 6);
    const auto topology = AnalyzeSurface(nested.Triangles.data(), nested.NumberOfTriangles());
    for (int s = 0; s < 2; ++s)
    {
      const double* x = &nesting.InteriorPoints[3 * s];
      FRACTURE_CHECK(fracture::IsInsideShell(
        nested.Points.data(), nested.Triangles.data(), nested.NumberOfTriangles(), topology, s, x));
    }
    const double* outer = nesting.InteriorPoints.data();
    FRACTURE_CHECK(!(outer[0] > 1 && outer[0] < 2 && outer[1] > 1 && outer[1] < 2 && outer[2] > 1 &&
      outer[2] < 2));
  }

  // Two cubes apart: both outer boundaries. An island in a cavity, and a cube beside: 0, 1,
  // 2, 0.
  {
    Cubes apart;
    apart.Add(0, 0, 0, 1.0);
    apart.Add(3, 0, 0, 2.0);
    FRACTURE_CHECK(Depths(apart) == std::vector<int>({ 0, 0 }));
    Cubes island;
    island.Add(0, 0, 0, 5.0);
    island.Add(1, 1, 1, 3.0, true);
    island.Add(2, 2, 2, 1.0);
    island.Add(7, 0, 0, 1.0);
    FRACTURE_CHECK(Depths(island) == std::vector<int>({ 0, 1, 2, 0 }));
  }

  // A shell of zero area encloses nothing: NestShells names it.
  {
    Cubes flat;
    flat.Add(0, 0, 0, 1.0);
    flat.Add(3, 0, 0, 0.0);
    fracture::ShellNesting nesting;
    Depths(flat, &nesting);
    FRACTURE_CHECK(nesting.EmptyShell == 1 && nesting.Depth.empty());
  }

  return FRACTURE_TEST_RESULT();
}
