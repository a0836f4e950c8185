// Topology checks of a triangle surface given as flat index triples: is it a closed,
// manifold, consistently oriented set of shells, and which triangles form which shell.
#ifndef fracture_SurfaceTopology_h
#define fracture_SurfaceTopology_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fracture
{

struct SurfaceTopology
{
  std::size_t BoundaryEdges = 0;       // edges of exactly one triangle (holes)
  std::size_t NonManifoldEdges = 0;    // edges of three or more triangles
  std::size_t MisorientedEdges = 0;    // manifold edges both triangles traverse the same way
  std::size_t DegenerateTriangles = 0; // a vertex repeated
  int NumberOfShells = 0;              // connected components through shared edges
  std::vector<int> ShellOfTriangle;    // shell id per triangle, 0 .. NumberOfShells-1

  bool IsClosedManifold() const
  {
    return this->BoundaryEdges == 0 && this->NonManifoldEdges == 0 &&
      this->DegenerateTriangles == 0;
  }
};

// Analyse `numberOfTriangles` triangles stored as 3 point ids each. Cost O(n log n).
SurfaceTopology AnalyzeSurface(const std::int64_t* triangles, std::size_t numberOfTriangles);

// Signed volume enclosed by each shell (divergence theorem); positive when the shell's
// triangles are oriented outward. `points` holds xyz triples.
std::vector<double> ShellVolumes(const double* points, const std::int64_t* triangles,
  std::size_t numberOfTriangles, const SurfaceTopology& topology);

}

#endif
