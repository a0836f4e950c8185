// The kernel of vtkFractureSplit (the crack remesher), also the simulation's mesh.
// Local remeshing along a fracture plane (O'Brien & Hodgins 1999, section 4): the failing
// node is duplicated, the tets around it go to either side of the plane, the tets the plane
// cuts are split, and every tet sharing a cut edge is split too so that the mesh stays
// conforming. Plain C++ on flat arrays; the cost of a split is proportional to the size of
// the node's neighbourhood, never to the mesh.
//
// How tets are split: every tet that holds a cut edge is bisected at the edge's new point,
// one cut edge after the other in a global order (the order of the new points' canonical
// ids), so that two tets sharing a face, or the two sides of an old crack, always
// triangulate it the same way. A cut tet with two cut edges
// becomes 3 tets, with one (the plane through a vertex) 2. Tets without the node (secondary
// tets) are only bisected, never separated, so the crack does not run between them; the
// crack front runs along the new edge points. A cut edge all of whose tets hold the node is
// on the body's surface: the crack has reached it there, and the edge gets a second point so
// the two sides separate.
//
// Snapping: a vertex whose distance to the plane is below SnapDistance times the mean edge
// length at the node, or whose direction from the node is within SnapAngle of the plane,
// counts as lying on the plane, so no sliver is cut next to it; so does the nearer end of an
// edge the plane would cut closer than SnapDistance of its length to that end. Snapping is
// quality-aware: before cutting, the tets the cut would make are evaluated, and while one of
// them is thinner than MinimumQuality or smaller than MinimumSize the snap distance grows
// (the crack then follows the mesh a little more and the plane a little less).
//
// Invariants (tested in Testing/Core/TestFractureSplitKernel.cxx): material volume is exactly
// conserved, every tet keeps a positive volume, every interior face has exactly two tets,
// crack faces come in coincident pairs of opposite orientation.
#ifndef fracture_FractureSplit_h
#define fracture_FractureSplit_h

#include <array>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace fracture
{
namespace detail
{
struct CutEdge // a planned cut
{
  std::int64_t A, B;  // A < B
  double T;           // parameter from A to B
  std::int64_t Point; // the new point
  std::int64_t Twin;  // its copy for the other side, when the crack reaches the surface; else -1
};
}

struct SplitOptions
{
  double SnapDistance = 0.05; // relative to the mean edge length at the node
  double SnapAngle = 0.1;     // radians
  // Quality-aware snapping: when the cut would leave a tet whose shape quality (see
  // FractureSplit::GetTetQuality) is below MinimumQuality, or whose size (GetTetSize) is
  // below MinimumSize times the median input tet's, the snap distance grows in steps of 0.1
  // up to MaximumSnapDistance, and the first snap that keeps every new tet above both is
  // taken (else the one whose worst tet is best). Either 0: not checked. The size bound
  // keeps nested cuts from shrinking tets, and the explicit step with them, without end.
  double MinimumQuality = 0.2;
  double MinimumSize = 0.3;
  double MaximumSnapDistance = 0.5;
  // When even the best snap (and plane turned within SnapAngle) leaves a tet below this
  // fraction of either bound, the split is not made (Split returns false): such a tet would
  // be a sliver to remove or would set the step of the whole mesh. 0: always split.
  double RefuseScore = 0.25;
};

class FractureSplit
{
public:
  using Id = std::int64_t;

  // Where a point came from: original (A = B = -1), a copy of point A (B = -1), or the point
  // at parameter T on the edge from A to B.
  struct PointOrigin
  {
    Id A = -1;
    Id B = -1;
    double T = 0.0;
  };

  // material and world: xyz per point; tets: 4 point ids per tet, positive volume.
  FractureSplit(std::vector<double> material, std::vector<double> world, std::vector<Id> tets);

  // Split at `node` along the plane through its world position with unit `normal` (world
  // space). Returns false, changing nothing, when the plane leaves all of the node's tets on
  // one side, or when no snap avoids a tet below options.RefuseScore.
  bool Split(Id node, const double normal[3], const SplitOptions& options = SplitOptions());

  Id GetNumberOfPoints() const { return static_cast<Id>(this->Origins.size()); }
  Id GetNumberOfTets() const { return static_cast<Id>(this->Parents.size()); }
  Id GetNumberOfOriginalPoints() const { return this->OriginalPoints; }
  const std::vector<double>& GetMaterialPoints() const { return this->Material; }
  const std::vector<double>& GetWorldPoints() const { return this->World; }
  // World positions may move between splits (a simulation integrates them in place); the
  // mesh's topology does not depend on them.
  std::vector<double>& GetWorldPoints() { return this->World; }
  const std::vector<Id>& GetTets() const { return this->Connectivity; }
  // The input tet each tet descends from.
  const std::vector<Id>& GetParents() const { return this->Parents; }
  const std::vector<PointOrigin>& GetOrigins() const { return this->Origins; }
  // The point a duplicate stands for (itself if not a duplicate): the two sides of a crack
  // have the same canonical points.
  Id GetCanonical(Id p) const { return this->Canonical[p]; }
  // The points that stand for a canonical point (itself first).
  const std::vector<Id>& GetCopies(Id canonical) const { return this->Copies[canonical]; }
  const std::vector<Id>& GetPointTets(Id p) const { return this->PointTets[p]; }
  // The tets whose material shape the last successful Split changed or created, so that a
  // caller recomputes reference shapes and masses for them only.
  const std::vector<Id>& GetReshapedTets() const { return this->Reshaped; }

  // Shape quality of a tet in material space: sqrt(6 / sum_k |grad N_k|^2) / its longest
  // edge, 1 for a regular tet and 0 for a flat (or inverted) one. An explicit step scales
  // with it times the tet's longest edge.
  double GetTetQuality(Id tet) const;
  // The smallest dihedral angle of a tet in material space, in degrees (70.5 when regular).
  double GetTetMinDihedralAngle(Id tet) const;
  // A tet's size in material space, sqrt(6 / sum_k |grad N_k|^2): its edge length when
  // regular; the explicit stable step is proportional to it. And the median over the input
  // tets.
  double GetTetSize(Id tet) const;
  double GetReferenceSize() const { return this->ReferenceSize; }

  // Pinched nodes: a node whose tets fall into groups that share no face through it (pieces
  // that a crack has cut apart all around the node, still joined at that one point or along
  // an edge through it) gets a copy for every group but the first (the one with the lowest
  // tet), so the pieces come apart. Same positions, same canonical point (the copies face
  // each other across the crack). Returns the copies made (point ids, in order); O(star) per
  // node.
  std::vector<Id> SeparatePinchedNodes(const std::vector<Id>& nodes);

  // Removes a tet (a sliver, or a broken bridge: the caller decides): the last tet takes its
  // id. Returns the old id of the tet that moved (-1 when the removed one was the last). Its
  // faces become boundary faces; no point is removed.
  Id RemoveTet(Id tet);

  // Connected components through shared faces; returns the number of fragments. O(mesh).
  Id ComputeFragments(std::vector<Id>& fragmentOfTet) const;

  // Boundary faces (3 ids each, outward), and for each whether it is a crack face (it has a
  // coincident twin of opposite orientation) or on the body's surface, and optionally the
  // tet it bounds. O(mesh).
  void ComputeBoundary(
    std::vector<Id>& faces, std::vector<char>& isCrack, std::vector<Id>* faceTets = nullptr) const;
  // Both at once, from one pass over the faces; any output may be null (isCrack and faceTets
  // need faces). Returns the number of fragments when fragmentOfTet is given, else 0.
  Id ComputeSurface(std::vector<Id>* faces, std::vector<char>* isCrack, std::vector<Id>* faceTets,
    std::vector<Id>* fragmentOfTet) const;
  // The connected crack sheets: crack faces that share an edge of canonical points are one
  // sheet, so the two sides of a crack are too. faces: 3 point ids each (ComputeBoundary's);
  // crackFaces: the indices of the crack faces among them. Returns each crack face's sheet,
  // the sheets numbered in order of their first face in crackFaces. O(crack faces).
  std::vector<Id> CrackSheets(
    const std::vector<Id>& faces, const std::vector<Id>& crackFaces) const;

private:
  struct TetFace
  {
    std::array<Id, 3> V; // sorted point ids
    Id Slot;             // 4 tet + face
  };
  // Every tet's faces, sorted by their points: equal faces side by side.
  std::vector<TetFace> SortedFaces() const;
  Id AddPoint(const PointOrigin& origin, Id canonical);
  void AddTet(const Id* v, Id parent);
  void ReplaceVertex(Id tet, Id from, Id to);
  // The tet becomes the first piece, the others new tets of its parent; all are reshaped.
  void ReplaceTet(Id t, const std::vector<std::array<Id, 4>>& pieces);
  // The edges a cut with these (snapped) distances crosses, sorted, with the parameter
  // where, shared by the two sides of an old crack, and their twin edges on its other side.
  std::vector<detail::CutEdge> PlanCuts(
    Id node, const std::vector<Id>& star, std::unordered_map<Id, double>& distance) const;
  // Cut edges: vertex pairs of the star's tets on opposite sides, in a global order.
  std::vector<detail::CutEdge> DirectCuts(
    Id node, const std::vector<Id>& star, std::unordered_map<Id, double>& distance) const;
  // Both sides of an old crack can be cut directly (its front runs through the star): their
  // points become one canonical point, so they must share one edge parameter, although the
  // opened crack puts the two sides at different world distances.
  void ShareCrackParameters(std::vector<detail::CutEdge>& cuts) const;
  // A cut edge on a crack face has a twin edge on the crack's other side (the same canonical
  // end points): cut it too, at the same place, so the two sides stay face to face. Appended
  // unsorted.
  void AddTwinCuts(std::vector<detail::CutEdge>& cuts) const;
  // The worst score of the tets a cut with these (snapped) distances would make: the least
  // of quality / MinimumQuality and size / (MinimumSize * ReferenceSize); >= 1 meets both.
  double WorstCutScore(Id node, const std::vector<Id>& star,
    std::unordered_map<Id, double>& distance, const SplitOptions& options) const;

  // Split's steps. Signed distances to the plane of the star's vertices, snapped to 0 near
  // the plane. Quality-aware snapping: the smallest snap distance (from
  // options.SnapDistance up) whose cut leaves no tet below options.MinimumQuality or
  // options.MinimumSize (see WorstCutScore); failing that, the same with the plane turned by
  // the snap angle towards each of four directions; else the cut whose worst tet is best.
  // False, the split refused, when that is below options.RefuseScore.
  struct SnapSearch;
  bool ChooseSnap(Id node, const std::vector<Id>& star, const double normal[3],
    const SplitOptions& options, std::unordered_map<Id, double>& distance) const;
  using TetCuts = std::vector<std::pair<Id, std::size_t>>; // (tet, cut index)
  // New points; an edge whose tets all hold the node lies on the surface: two points.
  // Points on twin edges share one canonical point. Returns the tets holding each cut.
  TetCuts AddCutPoints(const std::vector<Id>& star, std::vector<detail::CutEdge>& cuts,
    std::unordered_map<Id, double>& distance);
  // Bisect every tet holding cut edges, edge after edge in one global order: by canonical
  // point, so that the two sides of an old crack triangulate their faces alike.
  void BisectCutTets(const std::vector<detail::CutEdge>& cuts, TetCuts& tetCuts);
  // Separate: the node's tets on the minus side take its copy (and the surface edges'
  // second points).
  void Separate(
    Id node, const std::vector<detail::CutEdge>& cuts, std::unordered_map<Id, double>& distance);

  std::vector<double> Material, World;
  std::vector<Id> Connectivity, Parents, Canonical, Reshaped;
  std::vector<PointOrigin> Origins;
  std::vector<std::vector<Id>> PointTets;
  std::vector<std::vector<Id>> Copies; // by canonical point: the points standing for it
  Id OriginalPoints = 0;
  double ReferenceSize = 0.0;
};

}

#endif
