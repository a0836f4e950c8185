// Closed, open, misoriented, non-manifold and multi-shell triangle sets with known answers.
#include "KernelTest.h"
#include "SurfaceTopology.h"

#include <cstdint>
#include <vector>

using fracture::AnalyzeSurface;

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

  return FRACTURE_TEST_RESULT();
}
