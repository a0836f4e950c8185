// The kernel of vtkTetGenTetrahedralize: the checks that prepare TetGen's input. Topology of
// a triangle surface given as flat index triples (AnalyzeSurface): is it a closed, manifold,
// consistently oriented set of shells, which triangles form which shell; and how the shells
// nest (NestShells: outer boundaries, cavities, islands in cavities).
#ifndef fracture_TetGenTetrahedralize_h
#define fracture_TetGenTetrahedralize_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fracture
{

struct SurfaceAnalysis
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
SurfaceAnalysis AnalyzeSurface(const std::int64_t* triangles, std::size_t numberOfTriangles);

// Signed volume enclosed by each shell (divergence theorem); positive when the shell's
// triangles are oriented outward. `points` holds xyz triples.
std::vector<double> ShellVolumes(const double* points, const std::int64_t* triangles,
  std::size_t numberOfTriangles, const SurfaceAnalysis& topology);

// Whether x lies inside closed shell `shell`: the shell's winding number around x (its
// triangles' solid angles summed, over 4 pi) is +-1 inside and 0 outside, whichever way the
// shell is oriented; deterministic, unlike a random ray. Not meant for points on the shell.
// Cost O(triangles).
bool IsInsideShell(const double* points, const std::int64_t* triangles,
  std::size_t numberOfTriangles, const SurfaceAnalysis& topology, int shell, const double x[3]);

struct ShellNesting
{
  std::vector<double> InteriorPoints; // xyz per shell: a point just inside it
  std::vector<int> Depth;             // per shell: how many other shells enclose it
  int EmptyShell = -1; // the first shell found to enclose no volume (then the rest is empty)
};

// How the closed shells of a surface nest, for TetGen's hole and region lists: a point just
// inside each shell (next to the centre of its largest triangle, a tenth of that triangle's
// inradius off it, on the side IsInsideShell accepts, the -normal side tried first), and how
// many other shells enclose that point. An odd depth makes a shell a cavity, an even one an
// outer boundary. Cost O(shells * triangles).
ShellNesting NestShells(const double* points, const std::int64_t* triangles,
  std::size_t numberOfTriangles, const SurfaceAnalysis& topology);

}

#endif
