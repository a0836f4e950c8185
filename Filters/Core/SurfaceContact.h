// Penalty contact on the surface of a fractured tet mesh: between fragments (a surface vertex
// of one piece inside a surface triangle of another), between the two faces of a crack, and
// with rigid spheres, which act on the surface's vertices, edges and triangles so that no
// face sinks into a ball between its vertices. Plain C++ on flat arrays; no VTK.
//
// Forces are penalty springs with dampers, k per unit (effective) mass as the ground's, and
// Coulomb friction on the tangential relative velocity. Every force between two pieces is
// applied with its opposite, spread by barycentric weights, so momentum is exact.
//
// Broad phase: a uniform grid (cell = the mean surface edge) of the triangles' bounding boxes
// grown by the largest penetration tracked, rebuilt every step at O(surface) cost; each
// surface vertex tests the triangles of its own cell only.
#ifndef fracture_SurfaceContact_h
#define fracture_SurfaceContact_h

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace fracture
{
struct RigidSphere;

class SurfaceContact
{
public:
  using Id = std::int64_t;

  struct Parameters
  {
    double Stiffness = 0.0; // penalty spring per unit mass (1/s^2)
    double Damping = 0.0;   // damper per unit mass (1/s)
    double Friction = 0.5;  // Coulomb coefficient
    double TimeStep = 0.0;  // friction takes at most the relative tangential speed
  };

  // The surface: boundary triangles (3 ids each, outward), whether each is a crack face, the
  // fragment of each, and the canonical point of every point (the two sides of a crack share
  // theirs: a vertex never pushes a triangle that holds its own canonical point).
  void SetSurface(std::vector<Id> faces, std::vector<char> isCrack, std::vector<Id> faceFragment,
    const std::vector<Id>& canonical, const std::vector<double>& x);

  // Adds the contact forces to force (3 per point) and, per sphere, the force on it to
  // sphereForce (3 each). Points that are fixed or massless take no force themselves.
  void AddForces(const std::vector<double>& x, const std::vector<double>& v,
    const std::vector<double>& mass, const std::vector<char>& fixed,
    const std::vector<RigidSphere>& spheres, const Parameters& p, std::vector<double>& force,
    std::vector<double>& sphereForce);

  // The deepest penetration of a surface vertex into another fragment's triangle right now
  // (0 if none; within the tracked depth), for the frames' checks.
  double DeepestPenetration(const std::vector<double>& x);
  double GetMeanEdge() const { return this->MeanEdge; }
  Id GetNumberOfContacts() const { return this->Contacts; }

private:
  void BuildGrid(const std::vector<double>& x);
  template <typename F>
  void ForEachPenetration(const std::vector<double>& x, F&& f);

  std::vector<Id> Faces, FaceFragment, Points, Canonical, Edges;
  std::vector<char> IsCrack, PointOnCrack;
  std::vector<Id> PointFragment; // per point (-1: not on the surface)
  double MeanEdge = 0.0, MaxDepth = 0.0;
  std::unordered_map<std::int64_t, std::vector<Id>> Grid;
  Id Contacts = 0;
};

}

#endif
