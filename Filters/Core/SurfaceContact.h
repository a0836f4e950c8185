// Penalty contact on the surface of a fractured tet mesh: between fragments, between the two
// faces of a crack, and with rigid spheres, which act on the surface's vertices, edges and
// triangles so that no face sinks into a ball between its vertices. Plain C++ on flat arrays; no
// VTK.
//
// A vertex penetrates another piece when it lies inside the tet behind one of that piece's
// surface triangles, or in a tet around one of their corners (a tet that touches the surface
// only at a corner or an edge); exact inside tests, so concave corners give no false contacts.
// A vertex ignores only its own tets: it meets its twin's across a crack, within one piece as
// across two. It is then pushed out through the nearest point of that piece's surface (a
// triangle's inside, edge or corner; depth: the distance to it), so that a vertex beside its
// twin is as deep as its distance to the twin's faces; across a crack within one piece,
// through the nearest point of the surface around the tet that holds it (elsewhere the nearest
// may be on the vertex's own side).
//
// The middle of every ridge (a convex surface edge bent by at least 45 degrees) meets the other
// pieces as vertices do, and takes its force on the ridge's two nodes by halves: an edge may
// pass through another piece with both its ends outside (a glass chip's edge sank 7 mm into the
// notch it broke from, a wall chip's ran 47 mm through a piece), which no vertex sees. Such a point
// is pushed out across its edge (moving an edge along itself parts nothing), as deep as the nearest
// surface's plane is along that way.
//
// Forces are penalty springs with dampers, k per unit (effective) mass as the ground's, and
// Coulomb friction on the tangential relative velocity. With a separation speed the contact
// also acts on velocities: the push at least stops the two sides closing within the step and
// parts them no faster than that speed, counting the other forces on their nodes, and once the
// step's velocities are solved (the implicit damping spreads a push over the piece)
// StopClosing stops them again. Every force between two pieces is applied with its opposite,
// spread by barycentric weights, so momentum is exact.
//
// Broad phase: a bounding-volume hierarchy of the triangles' boxes grown by the deepest
// penetration tracked (TrackedDepth) plus a slack. It lists, per surface vertex, the triangles
// within reach of it (in triangle order); every step tests only those. A new surface (after
// splits), or a surface point that has moved by more than the slack since its pairs were
// listed, updates the lists: the triangles are matched to the last listing's by their points,
// and only the new triangles, the points new to the surface, the points that moved by more than
// half the slack (and their triangles) and the parts of pieces that broke are searched, so
// that a split or a flying chip costs about what it changed. The pairs are those a whole
// search (O(surface log surface), done first and when the median edge grows by more than a
// quarter) would test, and so are the forces, to the bit (edge points are matched to the last
// listing's by their edge). Both the search and each step's
// test run over ranges of points (SetParallelFor); the forces are then applied in point order,
// so threads change no bit.
#ifndef fracture_SurfaceContact_h
#define fracture_SurfaceContact_h

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

namespace fracture
{
struct RigidSphere;

class SurfaceContact
{
public:
  using Id = std::int64_t;
  // Runs body(begin, end) over [0, count), possibly in parallel; the default is a plain loop.
  using ParallelForFunction =
    std::function<void(Id count, const std::function<void(Id begin, Id end)>& body)>;
  // The pair search of every build runs through it (each point's own list: the same pairs,
  // in the same order, whatever the threads).
  void SetParallelFor(ParallelForFunction parallelFor)
  {
    this->ParallelFor = std::move(parallelFor);
  }

  struct Parameters
  {
    double Stiffness = 0.0;    // penalty spring per unit mass (1/s^2)
    double Damping = 0.0;      // damper per unit mass (1/s)
    double Friction = 0.5;     // Coulomb coefficient
    double TimeStep = 0.0;     // friction takes at most the relative tangential speed
    bool BetweenPieces = true; // off: the spheres only
    // Between pieces: the push never makes two sides part faster than this (0: no limit),
    // with the other forces on their nodes.
    double SeparationSpeed = 0.0;
  };

  // The surface: boundary triangles (3 ids each, outward), the fourth vertex of the tet behind
  // each, and the canonical point of every point (the two sides of a crack share theirs).
  // faceFragment: the fragment of each triangle's tet; pointFragment: of each point; isCrack:
  // whether a triangle is a crack face. A piece's vertices meet no triangle of their own piece
  // but a crack face whose other side is that piece too (a crack not yet through). tets: the
  // mesh's tets (4 ids each), whose stars around the surface points tell whether a vertex has
  // entered another piece where no triangle has the tet it is in behind it.
  void SetSurface(std::vector<Id> faces, std::vector<Id> opposite, std::vector<Id> faceFragment,
    const std::vector<char>& isCrack, std::vector<Id> pointFragment,
    const std::vector<Id>& canonical, const std::vector<Id>& tets, const std::vector<double>& x);

  // Adds the contact forces to force (3 per point) and, per sphere, the force on it to
  // sphereForce (3 each). Points that are fixed or massless take no force themselves.
  // otherForce: the other forces on the points this step (elastic; 3 per point), which the
  // limit on the parting speed takes into account.
  void AddForces(const std::vector<double>& x, const std::vector<double>& v,
    const std::vector<double>& mass, const std::vector<char>& fixed,
    const std::vector<double>& otherForce, const std::vector<RigidSphere>& spheres,
    const Parameters& p, std::vector<double>& force, std::vector<double>& sphereForce);

  // Once the step's new velocities are solved, stops each contact between pieces of the last
  // AddForces from closing: impulses along its normal, in point order and passes until none
  // closes, that bring the two sides' normal speed there to zero if they approach, momentum
  // exact (fixed or massless points take none). The implicit damping spreads a contact's push over
  // the vertex's whole piece, which then carried the vertex on into the other (the glass's sectors
  // sank 1 cm in 7 ms, held at each step by a push the solve undid).
  void StopClosing(
    std::vector<double>& v, const std::vector<double>& mass, const std::vector<char>& fixed) const;

  // Once the points have moved (to x, at velocities v), moves the two sides of each of those
  // contacts that is still deeper than a tenth of its tracked depth (3 % of its triangle's
  // edge) apart along its normal, as far as parting at the separation speed (less their own
  // parting speed) would take them in the step dt, and by a thirtieth of the tracked depth at
  // most, weighted by their inverse masses (the centre of mass stays; velocities are kept).
  // The forces and StopClosing keep the sides from closing, not from staying where they are:
  // a glass vertex that had slid in along a crack of the other piece stayed 8 mm (a fifth of
  // an edge) deep, pushed out at the 0.3 m/s that the damping left of its push.
  void PushOut(std::vector<double>& x, const std::vector<double>& v,
    const std::vector<double>& mass, const std::vector<char>& fixed, double separationSpeed,
    double dt);

  // The deepest penetration of a surface vertex into another fragment's triangle right now
  // (0 if none; within the tracked depth), for the frames' checks.
  double DeepestPenetration(const std::vector<double>& x);
  double GetMedianEdge() const { return this->MedianEdge; }

  // On (the default), a new surface or moved points update the pairs listed before where they
  // still hold; off, they are searched whole. Both give the same forces, to the bit.
  void SetIncrementalPairs(bool incremental) { this->IncrementalPairs = incremental; }
  // How often the pairs were searched whole, and updated.
  long GetNumberOfPairSearches() const { return this->PairSearches; }
  long GetNumberOfPairUpdates() const { return this->PairUpdates; }

private:
  void BuildPairs(const std::vector<double>& x);
  // How far a point may move from where its pairs were listed: a tenth of a small surface
  // edge (the tenth percentile: the cracks' small faces).
  double ListingSlack() const { return 0.1 * this->SmallEdge; }
  // How deep behind a triangle (longest edge squared given) a vertex is still pushed out: 30 %
  // of its longest edge, but of the median edge at most, so that the large faces of an
  // unbroken part do not list every small chip near them as a candidate.
  double TrackedDepth(double longestSquared) const
  {
    return 0.3 * std::min(std::sqrt(longestSquared), this->MedianEdge);
  }
  template <typename F>
  void ForEachPenetration(const std::vector<double>& x, F&& f);
  // Whether point p skips the tet (4 ids): one of its own (an edge point's: one around its edge).
  bool Skips(Id p, const Id* tet) const
  {
    const auto has = [tet](Id q)
    { return tet[0] == q || tet[1] == q || tet[2] == q || tet[3] == q; };
    if (p < this->RealPoints)
    {
      return has(p);
    }
    const Id* ends = &this->EdgePointEnds[2 * (p - this->RealPoints)];
    return has(ends[0]) && has(ends[1]);
  }
  // x followed by the edge points' positions (ids from RealPoints on), in Extended.
  const std::vector<double>& WithEdgePoints(const std::vector<double>& x);
  // An edge point whose way out is nearer than this (a sine) to its edge's direction enters
  // the face end on, where the edge's corner is the one to push.
  static constexpr double MinimumEdgePointSine = 0.3;

  std::vector<Id> Faces, Opposite, FaceFragment, PointFragment, Points, Canonical, Edges;
  std::vector<Id> Tets, StarStart, StarTets; // the mesh's tets; per surface point, its tets
  // The edge points (surface points RealPoints on, after the vertices): each the middle of a
  // ridge, given by its two nodes (points at the quarters too made the walls' contact three to
  // four times as slow, their rubble of one-tet chips having 18 points each); the mesh's
  // points; the surface's vertices.
  std::vector<Id> EdgePointEnds;
  std::vector<double> Extended;
  Id RealPoints = 0;
  std::size_t RealSurfacePoints = 0;
  std::vector<Id> SkippedBy;    // per triangle: the fragment whose points skip it, or -1
  std::vector<double> NodeLoad; // AddForces' loads, kept to spare the allocation
  // AddForces' contacts between pieces: side A (a vertex, or an edge's middle) inside the
  // piece of side B (the point of its triangle nearest A), each a point with weights over up to
  // 3 nodes; the depth, the tracked depth (PushOut's unit) and the unit normal along which A
  // leaves B.
  struct Hit
  {
    Id A[3], B[3];
    double WA[3], WB[3];
    int CountA, CountB;
    double Depth, Tracked, Normal[3];
  };
  std::vector<Hit> Hits;
  // How far the hit's two sides approach each other in u (velocities: the closing speed;
  // positions: the depth) along its normal, and a change of u that lowers that by `amount`,
  // spread over both sides by their inverse masses (fixed or massless points take none).
  double Approach(const Hit& h, const std::vector<double>& u) const;
  void Part(const Hit& h, double amount, std::vector<double>& u, const std::vector<double>& mass,
    const std::vector<char>& fixed) const;
  // StopClosing's passes at most, and the closing speed (m/s) it leaves; PushOut's depth left
  // and its largest move per step, in tracked depths.
  static constexpr int MaximumStopPasses = 20;
  static constexpr double StopTolerance = 1e-6;
  static constexpr double PushOutFrom = 0.1, PushOutPerStep = 1.0 / 30.0;
  // Per triangle, per pass: unit normal, offset, tracked depth and the frame its barycentric
  // weights need (corner, two edges, their dot products and Gram determinant).
  static constexpr std::size_t PlaneSize = 18;
  std::vector<double> Normals;
  std::vector<double> StartApproach; // PushOut's, per contact, kept to spare the allocation
  double MedianEdge = 0.0, SmallEdge = 0.0;
  // A triangle's grown box, and the fragment whose points skip it (SkippedBy).
  struct BoxedFace
  {
    double Lo[3], Hi[3];
    Id Face, Fragment;
  };
  // A bounding-volume hierarchy of boxes (median splits, leaves of up to LeafSize), each node
  // knowing whether all its boxes are one fragment's outer surface, so that a point of that
  // fragment skips it whole.
  class BoxTree
  {
  public:
    void Build(std::vector<BoxedFace> boxed);
    // The same hierarchy over boxed (one box per triangle, by its index), its nodes' boxes anew.
    void Refit(const std::vector<BoxedFace>& boxed);
    // Calls f(face) for every box holding q, but the outer surface of skipFragment (>= 0).
    template <typename F>
    void Visit(const double q[3], Id skipFragment, F&& f) const;

  private:
    static constexpr std::size_t LeafSize = 4;
    struct Node
    {
      double Lo[3], Hi[3];
      Id Fragment = -1; // the one fragment of every box below, else -1
      std::size_t Begin = 0, End = 0, Left = 0, Right = 0; // Left 0: a leaf
    };
    std::size_t Split(std::size_t begin, std::size_t end);
    std::vector<Node> Nodes;
    std::vector<BoxedFace> Leaves;
  };
  BoxTree Tree;
  // The steps of BuildPairs (see there).
  double Moved(const std::vector<double>& x) const;
  std::vector<BoxedFace> GrownBoxes(const std::vector<double>& x, double grow) const;
  struct PairList
  {
    std::vector<Id> Ends, Faces; // per point, the end of its pairs in Faces
  };
  // What the last listing tells about the surface now: per old triangle its new index (-1:
  // gone), per triangle whether it is new (or moved) and whether kept points search it, per point
  // id its old slot (-1: not listed, or to search everything), per piece the largest part of the
  // piece it broke from (-1: none).
  struct PairUpdate
  {
    std::vector<Id> Face, Slot, BigSibling;
    std::vector<char> Changed, Added;
  };
  void KeepListing(bool staying);
  PairUpdate ComparePrevious(const std::vector<double>& x, double far);
  void MarkMoved(const std::vector<double>& x, double far, PairUpdate& update);
  template <typename Accept>
  void NearFaces(const BoxTree& tree, const std::vector<double>& x, Id p, double grow,
    Accept&& accept, std::vector<Id>& pairs) const;
  void ListPairs(const std::vector<double>& x, double grow, const PairUpdate& update, Id begin,
    Id end, PairList& range) const;
  // The steps of ForEachPenetration (see there); a Candidate is defined in the .cxx.
  struct Candidate;
  void ComputePlanes(const std::vector<double>& x);
  void FindCandidates(const std::vector<double>& x, Id i, double touching,
    std::vector<Candidate>& candidates, std::vector<Id>& corners) const;
  const Candidate* Gate(const std::vector<Candidate>& candidates, Id piece) const;
  bool NearestOfPiece(const std::vector<double>& x, Id i, const Candidate& gate, double touching,
    Candidate& contact) const;
  std::vector<Id> PairStart, PairFaces; // per surface point (CSR): the triangles to test
  bool Listed = false;                  // the pairs are this surface's
  bool IncrementalPairs = true;
  long PairSearches = 0, PairUpdates = 0;
  // The points' positions when their pairs were listed (per point id), how far they may move
  // from there, and how far the median edge may grow (the tracked depths with it). The pairs
  // are listed for tracked depths a quarter deeper than the median edge gives, so that its
  // small changes with the surface do not force a whole search.
  std::vector<double> Reference;
  std::vector<char> Referenced;
  double Slack = 0.0, MedianCeiling = 0.0;
  static constexpr double MedianHeadroom = 1.25;
  // The surface the pairs were last listed for, while a new one waits for its pairs.
  struct Listing
  {
    std::vector<Id> Faces, Opposite, Points, PointFragment, FaceFragment, PairStart, PairFaces;
    std::size_t RealSurfacePoints = 0; // Points' vertices (edge points after them)
    Id RealPoints = 0;                 // the edge points' ids begin here
    std::vector<Id> EdgePointEnds;
    std::vector<double> EdgeReference; // where each was listed
    std::vector<char> EdgeReferenced;
    bool Valid = false;
    bool Staying = false; // the surface is the same (only the pairs are kept here)
  };
  Listing Previous;
  BoxTree Additions; // the triangles the kept points search in an update
  ParallelForFunction ParallelFor = [](Id count, const std::function<void(Id, Id)>& body)
  { body(0, count); };
};

}

#endif
