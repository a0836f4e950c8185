// The invariants every sequence of splits must keep (DESIGN.md, "Splitting"), checked on a
// FractureSplit: positive tets above a volume floor, material volume and surface area
// conserved (a hanging node, or a crack face without its twin, would add surface area), no
// face in more than two tets, crack faces in coincident pairs of opposite orientation; and
// the side-of-plane invariant of each split (BeforeSplit, CheckSplitSides).
#ifndef fracture_SplitInvariants_h
#define fracture_SplitInvariants_h

#include "FractureSplit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <unordered_map>
#include <vector>

namespace fracture_test
{
struct TripleHash
{
  std::size_t operator()(const std::array<fracture::FractureSplit::Id, 3>& k) const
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
using TripleMap = std::unordered_map<std::array<fracture::FractureSplit::Id, 3>, T, TripleHash>;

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
inline std::string Measure(const fracture::FractureSplit& mesh, MeshMeasures& m)
{
  using Id = fracture::FractureSplit::Id;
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
        return "two crack faces coincide but are not of opposite orientation: " +
          [&]
        {
          char numbers[128];
          std::snprintf(
            numbers, sizeof numbers, "|n1 + n2| = %g, tolerance %g, area %g", s, tolerance, area);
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
// The side-of-plane invariant of one Split(node, n) (FractureSplit.h, "Snapping"), from the
// mesh before and after it. Split cuts along a plane through the node's world position with
// a unit normal n' (n itself, or n turned by at most SnapAngle when no snap along n keeps
// the tets' quality: MaximumTurn below), takes the signed distances d_v = n' . (x_v - x_node)
// of the star's vertices, and counts a vertex as on the plane (d = 0) when
//  (a) |d| <= s * mean edge at the node, or
//  (b) |d| <= sin(SnapAngle) |x_v - x_node|, or
//  (c) it is the nearer end of a star edge (v, b) off the node that the plane crosses closer
//      than s of the way from v: d_v d_b < 0 and |d_v| < s (|d_v| + |d_b|),
// with the snap distance s it settles on, SnapDistance <= s <= MaximumSnapDistance; then the
// node's tets with a vertex at d < 0 take its copy. So, exactly, with s = MaximumSnapDistance
// in (a) and (c) ("may be on the plane"):
//  1. every tet holding the copy has its old vertices at d <= 0 or on the plane, and one at
//     d < -max(SnapDistance * mean edge, sin(SnapAngle) |x_v - x_node|) (not snapped);
//  2. every tet holding the node has its old vertices at d >= 0 or on the plane;
//  3. the vertices of the new crack faces (faces of the copy's tets through the copy that the
//     node's tets have through the node) are on the plane;
//  4. the new points on cut edges lie on one plane through the node to round-off (interpolated
//     at the plane's crossing), within MaximumTurn of n; a cut that shares its canonical edge
//     with others (the two sides of an old crack) takes their parameter, and one of them is
//     on the plane; a surface edge's second point sits on its first;
//  5. the copy is the last point added, a copy of the node at its position; the node and the
//     copy both keep tets; a split that returns false changes nothing.
// n' is found from the new edge points (the crack sides must coincide in the world, as in the
// property tests, world = material); without two of them off one line through the node it is
// unknown, and the checks use n with d widened by 2 sin(MaximumTurn / 2) |x_v - x_node| and (c)
// by |d_v| <= s |x_v - x_b|. (A tet holding the copy may have its centroid at d > 0: three
// vertices on the plane from d > 0 can outweigh the fourth; SideStatistics counts those.)
struct SplitPlane
{
  using Id = fracture::FractureSplit::Id;
  Id Node = -1, PointsBefore = 0, TetsBefore = 0;
  double Origin[3] = { 0.0, 0.0, 0.0 }, Normal[3] = { 0.0, 0.0, 0.0 };
  double MeanEdge = 0.0, SnapDistance = 0.0, MaximumSnapDistance = 0.0, SinSnapAngle = 0.0;
  double MaximumTurn = 0.0;
  std::unordered_map<Id, std::vector<Id>>
    Neighbours; // star vertices: their star edges off the node
  double FromNode(const fracture::FractureSplit& mesh, Id v) const
  {
    const double* x = &mesh.GetWorldPoints()[3 * v];
    double e[3];
    Sub(x, this->Origin, e);
    return std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  }
};

// What the checks saw over many splits.
struct SideStatistics
{
  long Splits = 0, CopyTets = 0, NodeTets = 0, CrackFaces = 0, EdgePoints = 0, SharedEdgePoints = 0;
  long PlaneFound = 0;          // splits whose plane n' the edge points determine
  double LargestTurn = 0.0;     // the largest angle between n' and n (radians)
  long WrongSideVertices = 0;   // vertices at d > 0 in the copy's tets or d < 0 in the node's
  double WorstWrongSide = 0.0;  // their largest |d| / mean edge
  long CentroidsOnPlusSide = 0; // tets holding the copy whose centroid has d > 0
  double WorstOnPlane = 0.0;    // the largest |d| / mean edge of a new edge point on n' (found)
};

// Call before Split(node, normal, options); maximumTurn: how far Split may turn the plane.
inline SplitPlane BeforeSplit(const fracture::FractureSplit& mesh, fracture::FractureSplit::Id node,
  const double normal[3], const fracture::SplitOptions& options, double maximumTurn)
{
  using Id = fracture::FractureSplit::Id;
  SplitPlane plane;
  plane.Node = node;
  plane.PointsBefore = mesh.GetNumberOfPoints();
  plane.TetsBefore = mesh.GetNumberOfTets();
  for (int i = 0; i < 3; ++i)
  {
    plane.Origin[i] = mesh.GetWorldPoints()[3 * node + i];
    plane.Normal[i] = normal[i];
  }
  for (Id t : mesh.GetPointTets(node))
  {
    const Id* v = &mesh.GetTets()[4 * t];
    for (int i = 0; i < 4; ++i)
    {
      for (int j = 0; j < 4 && v[i] != node; ++j)
      {
        std::vector<Id>& around = plane.Neighbours[v[i]];
        if (j != i && v[j] != node && std::find(around.begin(), around.end(), v[j]) == around.end())
        {
          around.push_back(v[j]);
        }
      }
    }
  }
  for (const auto& entry : plane.Neighbours)
  {
    plane.MeanEdge += plane.FromNode(mesh, entry.first);
  }
  plane.MeanEdge /= std::max<double>(1.0, static_cast<double>(plane.Neighbours.size()));
  plane.SnapDistance = options.SnapDistance;
  plane.MaximumSnapDistance = options.MaximumSnapDistance;
  plane.SinSnapAngle = std::sin(options.SnapAngle);
  plane.MaximumTurn = maximumTurn;
  return plane;
}

// Call after it, with what it returned; a non-empty string names the violation.
inline std::string CheckSplitSides(const fracture::FractureSplit& mesh, const SplitPlane& plane,
  bool split, SideStatistics* statistics = nullptr)
{
  using Id = fracture::FractureSplit::Id;
  auto text = [](const char* format, auto... values)
  {
    char buffer[400];
    std::snprintf(buffer, sizeof buffer, format, values...);
    return std::string(buffer);
  };
  const long long node = plane.Node;
  if (!split)
  {
    return mesh.GetNumberOfPoints() == plane.PointsBefore &&
        mesh.GetNumberOfTets() == plane.TetsBefore
      ? ""
      : text("split of node %lld returned false but changed the mesh", node);
  }
  SideStatistics local;
  SideStatistics& stats = statistics ? *statistics : local;
  ++stats.Splits;
  const std::vector<double>& x = mesh.GetWorldPoints();
  const std::vector<Id>& T = mesh.GetTets();
  // 5. The copy.
  const Id copy = mesh.GetNumberOfPoints() - 1;
  const fracture::FractureSplit::PointOrigin& origin = mesh.GetOrigins()[copy];
  if (copy < plane.PointsBefore || origin.A != plane.Node || origin.B != -1 ||
    mesh.GetCanonical(copy) != mesh.GetCanonical(plane.Node) || x[3 * copy] != plane.Origin[0] ||
    x[3 * copy + 1] != plane.Origin[1] || x[3 * copy + 2] != plane.Origin[2])
  {
    return text("split of node %lld: the last point %lld is not a copy of the node at its position",
      node, static_cast<long long>(copy));
  }
  if (mesh.GetPointTets(copy).empty() || mesh.GetPointTets(plane.Node).empty())
  {
    return text("split of node %lld: the node keeps %zu tets, its copy %zu", node,
      mesh.GetPointTets(plane.Node).size(), mesh.GetPointTets(copy).size());
  }
  auto offset = [&](Id p, double w[3]) { Sub(&x[3 * p], plane.Origin, w); };
  double coordinate = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    coordinate = std::max(coordinate, std::abs(plane.Origin[i]));
  }
  const double roundOff = 1e-11 * (plane.MeanEdge + coordinate);
  // 4. The new points on cut edges (between the old points and the copy), by canonical edge.
  std::unordered_map<Id, std::vector<Id>> byCanonical;
  std::vector<Id> edgePoints;
  for (Id p = plane.PointsBefore; p < copy; ++p)
  {
    const fracture::FractureSplit::PointOrigin& o = mesh.GetOrigins()[p];
    if (o.B < 0) // a surface edge's second point: on its first
    {
      if (o.A < plane.PointsBefore || o.A >= p || mesh.GetOrigins()[o.A].B < 0 ||
        x[3 * p] != x[3 * o.A] || x[3 * p + 1] != x[3 * o.A + 1] || x[3 * p + 2] != x[3 * o.A + 2])
      {
        return text("split of node %lld: new point %lld is neither on a cut edge nor a copy of one",
          node, static_cast<long long>(p));
      }
      continue;
    }
    byCanonical[mesh.GetCanonical(p)].push_back(p);
    edgePoints.push_back(p);
  }
  // The plane n': the normal of the two edge points farthest from one line through the node.
  double n[3] = { plane.Normal[0], plane.Normal[1], plane.Normal[2] }, largest = 0.0;
  for (std::size_t i = 0; i < edgePoints.size(); ++i)
  {
    for (std::size_t j = i + 1; j < edgePoints.size(); ++j)
    {
      double a[3], b[3], c[3];
      offset(edgePoints[i], a);
      offset(edgePoints[j], b);
      Cross(a, b, c);
      const double area = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
      if (area > largest)
      {
        largest = area;
        const double along =
          c[0] * plane.Normal[0] + c[1] * plane.Normal[1] + c[2] * plane.Normal[2];
        const double sign = along < 0.0 ? -1.0 : 1.0;
        for (int k = 0; k < 3; ++k)
        {
          n[k] = sign * c[k] / area;
        }
      }
    }
  }
  const bool found = largest > 1e-3 * plane.MeanEdge * plane.MeanEdge;
  if (!found)
  {
    std::copy(plane.Normal, plane.Normal + 3, n);
  }
  const double turn = std::acos(
    std::min(1.0, n[0] * plane.Normal[0] + n[1] * plane.Normal[1] + n[2] * plane.Normal[2]));
  if (turn > plane.MaximumTurn + 1e-9)
  {
    return text(
      "split of node %lld: the edge points lie on a plane %g rad from the normal (at most %g)",
      node, turn, plane.MaximumTurn);
  }
  stats.PlaneFound += found;
  stats.LargestTurn = std::max(stats.LargestTurn, turn);
  auto distance = [&](Id p)
  {
    double w[3];
    offset(p, w);
    return n[0] * w[0] + n[1] * w[1] + n[2] * w[2];
  };
  // The unknown turn's effect on a distance.
  auto widening = [&](Id p)
  { return found ? 0.0 : 2.0 * std::sin(0.5 * plane.MaximumTurn) * plane.FromNode(mesh, p); };
  for (const auto& group : byCanonical)
  {
    // The parameter from the lower canonical end.
    auto parameter = [&](Id p)
    {
      const fracture::FractureSplit::PointOrigin& o = mesh.GetOrigins()[p];
      return mesh.GetCanonical(o.A) < mesh.GetCanonical(o.B) ? o.T : 1.0 - o.T;
    };
    bool onPlane = false;
    for (Id p : group.second)
    {
      const double d = std::abs(distance(p));
      ++stats.EdgePoints;
      stats.SharedEdgePoints += group.second.size() > 1;
      if (d <= roundOff + widening(p))
      {
        onPlane = true;
        stats.WorstOnPlane = std::max(stats.WorstOnPlane, found ? d / plane.MeanEdge : 0.0);
      }
      if (std::abs(parameter(p) - parameter(group.second[0])) > 1e-15)
      {
        return text(
          "split of node %lld: the cuts %lld and %lld of one canonical edge at parameters "
          "%.17g and %.17g",
          node, static_cast<long long>(group.second[0]), static_cast<long long>(p),
          parameter(group.second[0]), parameter(p));
      }
    }
    if (!onPlane)
    {
      return text("split of node %lld: new point %lld at d = %g off the plane (round-off %g)", node,
        static_cast<long long>(group.second[0]), distance(group.second[0]), roundOff);
    }
  }
  // Whether Split may have counted star vertex v as on the plane: (a), (b) or (c).
  auto mayBeOnPlane = [&](Id v)
  {
    const double d = std::abs(distance(v)) - widening(v) - roundOff, e = plane.FromNode(mesh, v);
    if (d <= plane.MaximumSnapDistance * plane.MeanEdge || d <= plane.SinSnapAngle * e)
    {
      return true;
    }
    for (Id b : plane.Neighbours.at(v))
    {
      double w[3];
      Sub(&x[3 * v], &x[3 * b], w);
      const double l = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
      const bool crossed = found ? distance(v) * distance(b) < 0.0 &&
          d < plane.MaximumSnapDistance * (std::abs(distance(v)) + std::abs(distance(b)))
                                 : d < plane.MaximumSnapDistance * l;
      if (crossed)
      {
        return true;
      }
    }
    return false;
  };
  // 1-2. The sides of the tets around the copy and the node (new points checked above).
  for (int side = 0; side < 2; ++side)
  {
    const Id centre = side == 0 ? copy : plane.Node;
    for (Id t : mesh.GetPointTets(centre))
    {
      const Id* v = &T[4 * t];
      bool separated = side == 1; // a copy's tet needs a vertex clearly on the minus side
      double centroid = 0.0;
      for (int k = 0; k < 4; ++k)
      {
        centroid += 0.25 * (v[k] == centre ? 0.0 : distance(v[k]));
        if (v[k] == centre || v[k] >= plane.PointsBefore)
        {
          continue;
        }
        if (plane.Neighbours.count(v[k]) == 0)
        {
          return text(
            "split of node %lld: tet %lld around the %s holds point %lld, not of the node's star",
            node, static_cast<long long>(t), side == 0 ? "copy" : "node",
            static_cast<long long>(v[k]));
        }
        const double d = distance(v[k]);
        if (side == 0 ? d > 0.0 : d < 0.0)
        {
          ++stats.WrongSideVertices;
          stats.WorstWrongSide = std::max(stats.WorstWrongSide, std::abs(d) / plane.MeanEdge);
          if (!mayBeOnPlane(v[k]))
          {
            return text(
              "split of node %lld: tet %lld around the %s has vertex %lld at d = %.6g (mean edge "
              "%.6g), which no snap puts on the plane",
              node, static_cast<long long>(t), side == 0 ? "copy" : "node",
              static_cast<long long>(v[k]), d, plane.MeanEdge);
          }
        }
        const double unsnapped = std::max(plane.SnapDistance * plane.MeanEdge,
                                   plane.SinSnapAngle * plane.FromNode(mesh, v[k])) -
          widening(v[k]) - roundOff;
        separated |= d < -unsnapped;
      }
      if (!separated)
      {
        return text(
          "split of node %lld: tet %lld took the copy without a vertex beyond the snap distance on "
          "the minus side",
          node, static_cast<long long>(t));
      }
      stats.CentroidsOnPlusSide += side == 0 && centroid > 0.0;
      (side == 0 ? stats.CopyTets : stats.NodeTets) += 1;
    }
  }
  // 3. The new crack faces: faces through the copy that the node's tets have through the node
  // (the same points, the copy for the node).
  TripleMap<char> nodeFaces;
  for (Id t : mesh.GetPointTets(plane.Node))
  {
    const Id* v = &T[4 * t];
    for (int k = 0; k < 4; ++k)
    {
      std::array<Id, 3> key;
      for (int j = 0, m = 0; j < 4; ++j)
      {
        if (j != k)
        {
          key[m++] = v[j];
        }
      }
      std::sort(key.begin(), key.end());
      nodeFaces[key] = 1;
    }
  }
  for (Id t : mesh.GetPointTets(copy))
  {
    const Id* v = &T[4 * t];
    for (int k = 0; k < 4; ++k)
    {
      if (v[k] == copy)
      {
        continue;
      }
      // The copy's side of the face in the node's side's ids: the copy is the node, a surface
      // edge's second point its first (an old crack's faces do not match: other copies).
      std::array<Id, 3> key, face;
      for (int j = 0, m = 0; j < 4; ++j)
      {
        if (j != k)
        {
          face[m] = v[j];
          const bool second =
            v[j] >= plane.PointsBefore && v[j] < copy && mesh.GetOrigins()[v[j]].B < 0;
          key[m++] = v[j] == copy ? plane.Node : second ? mesh.GetOrigins()[v[j]].A : v[j];
        }
      }
      std::sort(key.begin(), key.end());
      if (nodeFaces.count(key) == 0)
      {
        continue;
      }
      ++stats.CrackFaces;
      for (Id p : face)
      {
        if (p != copy && p < plane.PointsBefore && !mayBeOnPlane(p))
        {
          return text(
            "split of node %lld: crack face vertex %lld at d = %.6g (mean edge %.6g), which no "
            "snap puts on the plane",
            node, static_cast<long long>(p), distance(p), plane.MeanEdge);
        }
      }
    }
  }
  return "";
}
}

#endif
