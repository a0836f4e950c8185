#include "FractureSplit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace fracture
{
namespace
{
using Id = FractureSplit::Id;
using Tet = std::array<Id, 4>;

using CutEdge = detail::CutEdge;

bool Holds(const Tet& t, Id v)
{
  return t[0] == v || t[1] == v || t[2] == v || t[3] == v;
}

// Bisects every piece holding the cut edge at its new point.
void Bisect(std::vector<Tet>& pieces, const CutEdge& cut)
{
  const std::size_t count = pieces.size();
  for (std::size_t p = 0; p < count; ++p)
  {
    if (Holds(pieces[p], cut.A) && Holds(pieces[p], cut.B))
    {
      Tet other = pieces[p];
      std::replace(pieces[p].begin(), pieces[p].end(), cut.B, cut.Point);
      std::replace(other.begin(), other.end(), cut.A, cut.Point);
      pieces.push_back(other);
    }
  }
}

// Cuts in the global order (by end points), each edge once.
void SortUnique(std::vector<CutEdge>& cuts)
{
  std::sort(cuts.begin(), cuts.end(),
    [](const CutEdge& x, const CutEdge& y) { return x.A != y.A ? x.A < y.A : x.B < y.B; });
  cuts.erase(std::unique(cuts.begin(), cuts.end(),
               [](const CutEdge& x, const CutEdge& y) { return x.A == y.A && x.B == y.B; }),
    cuts.end());
}

// The faces of tet (v0, v1, v2, v3), each oriented outward for a positive tet.
const int FaceVertices[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };

// A tet's size for the explicit step, sqrt(6 / sum_k |grad N_k|^2) (|grad N_k| = 1 / h_k,
// h_k the height over face k; the edge length for a regular tet), and its longest edge.
// Size 0 for inverted or flat tets.
void SizeAndLongestEdge(const double* const p[4], double& size, double& longest)
{
  double e[3][3];
  for (int c = 0; c < 3; ++c)
  {
    for (int i = 0; i < 3; ++i)
    {
      e[c][i] = p[c + 1][i] - p[0][i];
    }
  }
  auto cross = [](const double* a, const double* b, double* out)
  {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
  };
  double n[4][3]; // area vectors of the faces opposite vertices 1..3 (times 2), and vertex 0
  cross(e[1], e[2], n[1]);
  cross(e[2], e[0], n[2]);
  cross(e[0], e[1], n[3]);
  const double det = e[0][0] * n[1][0] + e[0][1] * n[1][1] + e[0][2] * n[1][2];
  longest = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      const double d[3] = { p[j][0] - p[i][0], p[j][1] - p[i][1], p[j][2] - p[i][2] };
      longest = std::max(longest, d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    }
  }
  longest = std::sqrt(longest);
  size = 0.0;
  if (!(det > 0.0))
  {
    return;
  }
  double gradients = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    n[0][i] = -(n[1][i] + n[2][i] + n[3][i]);
  }
  for (const auto& a : n)
  {
    gradients += a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
  }
  size = std::sqrt(6.0 / gradients) * det;
}

// Shape quality: size / longest edge, 1 for a regular tet and 0 for a flat one: the explicit
// stable step relative to the tet's edge length.
double ShapeQuality(const double* const p[4])
{
  double size, longest;
  SizeAndLongestEdge(p, size, longest);
  return longest > 0.0 ? size / longest : 0.0;
}

// A tet's score against the bounds of options: the least of quality / MinimumQuality and
// size / (MinimumSize * referenceSize). Each requirement met scores >= 1; a tet that is both
// small and thin scores its worse.
double CutTetScore(
  const double* const corners[4], const SplitOptions& options, double referenceSize)
{
  double size, longest;
  SizeAndLongestEdge(corners, size, longest);
  double score = std::numeric_limits<double>::infinity();
  if (options.MinimumQuality > 0.0)
  {
    score = longest > 0.0 ? size / longest / options.MinimumQuality : 0.0;
  }
  if (options.MinimumSize > 0.0 && referenceSize > 0.0)
  {
    score = std::min(score, size / (options.MinimumSize * referenceSize));
  }
  return score;
}

// Two directions in the plane: u, any unit vector normal to n, and w = n x u.
void InPlaneDirections(const double normal[3], double u[3], double w[3])
{
  const int axis = std::abs(normal[0]) < 0.6 ? 0 : (std::abs(normal[1]) < 0.6 ? 1 : 2);
  u[0] = u[1] = u[2] = 0.0;
  u[axis] = 1.0;
  const double along = u[0] * normal[0] + u[1] * normal[1] + u[2] * normal[2];
  double length = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    u[i] -= along * normal[i];
    length += u[i] * u[i];
  }
  length = std::sqrt(length);
  for (int i = 0; i < 3; ++i)
  {
    u[i] /= length;
  }
  w[0] = normal[1] * u[2] - normal[2] * u[1];
  w[1] = normal[2] * u[0] - normal[0] * u[2];
  w[2] = normal[0] * u[1] - normal[1] * u[0];
}

Id FindRoot(std::vector<Id>& parent, Id i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

// The components of a union-find forest (of tets, or of crack faces), numbered in order of
// their first member; returns how many.
Id NumberComponents(std::vector<Id>& parent, std::vector<Id>& componentOf)
{
  const Id n = static_cast<Id>(parent.size());
  Id count = 0;
  componentOf.assign(n, -1);
  std::vector<Id> componentOfRoot(n, -1);
  for (Id t = 0; t < n; ++t)
  {
    const Id root = FindRoot(parent, t);
    if (componentOfRoot[root] < 0)
    {
      componentOfRoot[root] = count++;
    }
    componentOf[t] = componentOfRoot[root];
  }
  return count;
}
}

FractureSplit::FractureSplit(
  std::vector<double> material, std::vector<double> world, std::vector<Id> tets)
  : Material(std::move(material))
  , World(std::move(world))
  , Connectivity(std::move(tets))
{
  this->OriginalPoints = static_cast<Id>(this->Material.size() / 3);
  // Room to grow by a quarter before any array has to move: a reallocation copies the whole
  // mesh, which would make the cost of a split depend on the mesh size.
  const Id numberOfTets = static_cast<Id>(this->Connectivity.size() / 4);
  const std::size_t pointRoom = this->OriginalPoints + this->OriginalPoints / 4 + 1024;
  const std::size_t tetRoom = numberOfTets + numberOfTets / 4 + 4096;
  this->Material.reserve(3 * pointRoom);
  this->World.reserve(3 * pointRoom);
  this->Origins.reserve(pointRoom);
  this->Canonical.reserve(pointRoom);
  this->PointTets.reserve(pointRoom);
  this->Copies.reserve(pointRoom);
  this->Connectivity.reserve(4 * tetRoom);
  this->Parents.reserve(tetRoom);
  this->Origins.resize(this->OriginalPoints);
  this->Canonical.resize(this->OriginalPoints);
  std::iota(this->Canonical.begin(), this->Canonical.end(), 0);
  this->PointTets.resize(this->OriginalPoints);
  this->Copies.resize(this->OriginalPoints);
  for (Id p = 0; p < this->OriginalPoints; ++p)
  {
    this->Copies[p].push_back(p);
  }
  this->Parents.resize(numberOfTets);
  std::iota(this->Parents.begin(), this->Parents.end(), 0);
  std::vector<double> sizes(numberOfTets);
  for (Id t = 0; t < numberOfTets; ++t)
  {
    for (int k = 0; k < 4; ++k)
    {
      this->PointTets[this->Connectivity[4 * t + k]].push_back(t);
    }
    sizes[t] = this->GetTetSize(t);
  }
  if (numberOfTets > 0)
  {
    std::nth_element(sizes.begin(), sizes.begin() + numberOfTets / 2, sizes.end());
    this->ReferenceSize = sizes[numberOfTets / 2];
  }
}

Id FractureSplit::AddPoint(const PointOrigin& origin, Id canonical)
{
  const Id p = this->GetNumberOfPoints();
  for (std::vector<double>* xyz : { &this->Material, &this->World })
  {
    double v[3];
    for (int i = 0; i < 3; ++i)
    {
      const double a = (*xyz)[3 * origin.A + i];
      v[i] = origin.B < 0 ? a : a + origin.T * ((*xyz)[3 * origin.B + i] - a);
    }
    xyz->insert(xyz->end(), v, v + 3);
  }
  this->Origins.push_back(origin);
  this->Canonical.push_back(canonical < 0 ? p : canonical);
  this->Copies.emplace_back();
  this->Copies[this->Canonical[p]].push_back(p);
  this->PointTets.emplace_back();
  return p;
}

void FractureSplit::AddTet(const Id* v, Id parent)
{
  const Id t = this->GetNumberOfTets();
  this->Connectivity.insert(this->Connectivity.end(), v, v + 4);
  this->Parents.push_back(parent);
  for (int k = 0; k < 4; ++k)
  {
    this->PointTets[v[k]].push_back(t);
  }
}

Id FractureSplit::RemoveTet(Id tet)
{
  const Id last = this->GetNumberOfTets() - 1;
  for (int k = 0; k < 4; ++k)
  {
    std::vector<Id>& list = this->PointTets[this->Connectivity[4 * tet + k]];
    list.erase(std::find(list.begin(), list.end(), tet));
  }
  if (tet != last)
  {
    for (int k = 0; k < 4; ++k)
    {
      const Id v = this->Connectivity[4 * last + k];
      std::replace(this->PointTets[v].begin(), this->PointTets[v].end(), last, tet);
      this->Connectivity[4 * tet + k] = v;
    }
    this->Parents[tet] = this->Parents[last];
  }
  this->Connectivity.resize(4 * last);
  this->Parents.resize(last);
  return tet != last ? last : -1;
}

void FractureSplit::ReplaceVertex(Id tet, Id from, Id to)
{
  Id* v = &this->Connectivity[4 * tet];
  for (int k = 0; k < 4; ++k)
  {
    if (v[k] == from)
    {
      v[k] = to;
    }
  }
  std::vector<Id>& old = this->PointTets[from];
  old.erase(std::find(old.begin(), old.end(), tet));
  this->PointTets[to].push_back(tet);
}

bool FractureSplit::Split(Id node, const double normal[3], const SplitOptions& options)
{
  std::vector<Id> star = this->PointTets[node];
  if (star.empty())
  {
    return false;
  }
  std::sort(star.begin(), star.end());
  std::unordered_map<Id, double> distance;
  if (!this->ChooseSnap(node, star, normal, options, distance))
  {
    return false;
  }
  this->Reshaped.clear();

  std::vector<CutEdge> cuts = this->PlanCuts(node, star, distance);
  TetCuts tetCuts = this->AddCutPoints(star, cuts, distance);
  this->BisectCutTets(cuts, tetCuts);
  this->Separate(node, cuts, distance);
  return true;
}

// Split's search for the snap, and the plane, whose cut leaves the best tets: the star's
// vertices with their snapped signed distances to the plane being tried, and the best yet.
struct FractureSplit::SnapSearch
{
  SnapSearch(const FractureSplit& mesh, Id node, const std::vector<Id>& star,
    const double normal[3], const SplitOptions& options);
  // Calls f(a, b) for every edge of the star's tets that does not touch the node and that
  // the plane crosses (its ends on opposite sides).
  template <typename F>
  void ForEachCrossingEdge(F&& f);
  // Signed distances snapped with a given snap distance (relative): a vertex near the plane
  // lies on it, and so does the nearer end of an edge the plane would cut too near that end.
  // False when they leave all of the node's tets on one side.
  bool Snap(double snapDistance);
  // The snap distances from options.SnapDistance up to options.MaximumSnapDistance, keeping
  // the best; true at the first whose cut leaves no tet below the bounds.
  bool Sweep();
  // The same with the plane turned by the snap angle towards each of four directions, until
  // one sweep succeeds.
  void SweepTurnedPlanes(const double normal[3]);

  const FractureSplit& Mesh;
  const Id Node;
  const std::vector<Id>& Star;
  const SplitOptions& Options;
  const double* Xn; // the node's world position
  const double SinSnap;
  double MeanEdge = 0.0;
  double Plane[3];                         // the plane being tried
  std::unordered_map<Id, double> Distance; // of the snap being tried
  std::unordered_map<Id, double> Snapped;  // of the best snap yet
  double BestScore = -1.0;                 // its WorstCutScore; -1: none splits the star
};

FractureSplit::SnapSearch::SnapSearch(const FractureSplit& mesh, Id node,
  const std::vector<Id>& star, const double normal[3], const SplitOptions& options)
  : Mesh(mesh)
  , Node(node)
  , Star(star)
  , Options(options)
  , Xn(&mesh.World[3 * node])
  , SinSnap(std::sin(options.SnapAngle))
  , Plane{ normal[0], normal[1], normal[2] }
{
  const double* xn = this->Xn;
  for (Id t : star)
  {
    for (int k = 0; k < 4; ++k)
    {
      const Id v = mesh.Connectivity[4 * t + k];
      if (v != node && this->Distance.emplace(v, 0.0).second)
      {
        const double* xv = &mesh.World[3 * v];
        this->MeanEdge += std::sqrt((xv[0] - xn[0]) * (xv[0] - xn[0]) +
          (xv[1] - xn[1]) * (xv[1] - xn[1]) + (xv[2] - xn[2]) * (xv[2] - xn[2]));
      }
    }
  }
  this->MeanEdge /= static_cast<double>(this->Distance.size());
}

template <typename F>
void FractureSplit::SnapSearch::ForEachCrossingEdge(F&& f)
{
  std::unordered_map<Id, double>& distance = this->Distance;
  for (Id t : this->Star)
  {
    const Id* v = &this->Mesh.Connectivity[4 * t];
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        if (v[i] != this->Node && v[j] != this->Node && distance[v[i]] * distance[v[j]] < 0.0)
        {
          f(std::min(v[i], v[j]), std::max(v[i], v[j]));
        }
      }
    }
  }
}

bool FractureSplit::SnapSearch::Snap(double snapDistance)
{
  const double* xn = this->Xn;
  const double* plane = this->Plane;
  for (auto& [v, d] : this->Distance)
  {
    const double* xv = &this->Mesh.World[3 * v];
    const double e[3] = { xv[0] - xn[0], xv[1] - xn[1], xv[2] - xn[2] };
    d = plane[0] * e[0] + plane[1] * e[1] + plane[2] * e[2];
    const double length = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    if (std::abs(d) <= snapDistance * this->MeanEdge || std::abs(d) <= this->SinSnap * length)
    {
      d = 0.0;
    }
  }
  // Until every cut edge is cut within [snapDistance, 1 - snapDistance] of its length.
  for (bool changed = true; changed;)
  {
    changed = false;
    this->ForEachCrossingEdge(
      [&](Id a, Id b)
      {
        double& da = this->Distance[a];
        double& db = this->Distance[b];
        const double s = da / (da - db); // where the edge is cut, from a
        if (s < snapDistance || s > 1.0 - snapDistance)
        {
          (s < 0.5 ? da : db) = 0.0;
          changed = true;
        }
      });
  }
  bool plus = false, minus = false;
  for (const auto& vd : this->Distance)
  {
    plus |= vd.second > 0.0;
    minus |= vd.second < 0.0;
  }
  return plus && minus;
}

bool FractureSplit::SnapSearch::Sweep()
{
  const SplitOptions& options = this->Options;
  for (double snapDistance = options.SnapDistance;; snapDistance += 0.1)
  {
    snapDistance = std::min(snapDistance, options.MaximumSnapDistance);
    if (this->Snap(snapDistance))
    {
      const double score =
        this->Mesh.WorstCutScore(this->Node, this->Star, this->Distance, options);
      if (score > this->BestScore)
      {
        this->BestScore = score;
        this->Snapped = this->Distance;
      }
      if (score >= 1.0)
      {
        return true;
      }
    }
    if (snapDistance >= options.MaximumSnapDistance)
    {
      return false;
    }
  }
}

void FractureSplit::SnapSearch::SweepTurnedPlanes(const double normal[3])
{
  double u[3], w[3];
  InPlaneDirections(normal, u, w);
  const double c = std::cos(this->Options.SnapAngle), s = std::sin(this->Options.SnapAngle);
  const double turns[4][2] = { { s, 0.0 }, { -s, 0.0 }, { 0.0, s }, { 0.0, -s } };
  for (const auto& turn : turns)
  {
    for (int i = 0; i < 3; ++i)
    {
      this->Plane[i] = c * normal[i] + turn[0] * u[i] + turn[1] * w[i];
    }
    if (this->Sweep())
    {
      break;
    }
  }
}

bool FractureSplit::ChooseSnap(Id node, const std::vector<Id>& star, const double normal[3],
  const SplitOptions& options, std::unordered_map<Id, double>& distance) const
{
  SnapSearch search(*this, node, star, normal, options);
  if (!search.Sweep() && options.SnapAngle > 0.0)
  {
    search.SweepTurnedPlanes(normal);
  }
  if (search.BestScore < options.RefuseScore)
  {
    // Every snap leaves all of the node's tets on one side (-1), or makes a tet so thin or
    // small that it would be removed or set the step of the whole mesh: no split now.
    return false;
  }
  distance = std::move(search.Snapped);
  return true;
}

FractureSplit::TetCuts FractureSplit::AddCutPoints(const std::vector<Id>& star,
  std::vector<detail::CutEdge>& cuts, std::unordered_map<Id, double>& distance)
{
  TetCuts tetCuts;
  std::vector<std::pair<std::pair<Id, Id>, Id>> canonicalOfEdge;
  for (std::size_t c = 0; c < cuts.size(); ++c)
  {
    CutEdge& cut = cuts[c];
    Id ca = this->Canonical[cut.A], cb = this->Canonical[cut.B];
    if (ca > cb)
    {
      std::swap(ca, cb);
    }
    auto known = std::find_if(canonicalOfEdge.begin(), canonicalOfEdge.end(),
      [&](const auto& e) { return e.first == std::make_pair(ca, cb); });
    cut.Point =
      this->AddPoint({ cut.A, cut.B, cut.T }, known == canonicalOfEdge.end() ? -1 : known->second);
    if (known == canonicalOfEdge.end())
    {
      canonicalOfEdge.push_back({ { ca, cb }, cut.Point });
    }
    distance[cut.Point] = 0.0;
    bool onSurface = true;
    for (Id t : this->PointTets[cut.A])
    {
      const Tet v = { this->Connectivity[4 * t], this->Connectivity[4 * t + 1],
        this->Connectivity[4 * t + 2], this->Connectivity[4 * t + 3] };
      if (Holds(v, cut.B))
      {
        tetCuts.emplace_back(t, c);
        onSurface &= std::binary_search(star.begin(), star.end(), t);
      }
    }
    if (onSurface)
    {
      cut.Twin = this->AddPoint({ cut.Point, -1, 0.0 }, this->Canonical[cut.Point]);
      distance[cut.Twin] = 0.0;
    }
  }
  return tetCuts;
}

void FractureSplit::BisectCutTets(const std::vector<detail::CutEdge>& cuts, TetCuts& tetCuts)
{
  std::sort(tetCuts.begin(), tetCuts.end(),
    [&](const auto& x, const auto& y)
    {
      if (x.first != y.first)
      {
        return x.first < y.first;
      }
      const Id px = cuts[x.second].Point, py = cuts[y.second].Point;
      const Id cx = this->Canonical[px], cy = this->Canonical[py];
      return cx != cy ? cx < cy : px < py;
    });
  std::vector<Tet> pieces;
  for (std::size_t i = 0; i < tetCuts.size();)
  {
    const Id t = tetCuts[i].first;
    pieces.assign(1,
      { this->Connectivity[4 * t], this->Connectivity[4 * t + 1], this->Connectivity[4 * t + 2],
        this->Connectivity[4 * t + 3] });
    for (; i < tetCuts.size() && tetCuts[i].first == t; ++i)
    {
      Bisect(pieces, cuts[tetCuts[i].second]);
    }
    this->ReplaceTet(t, pieces);
  }
}

void FractureSplit::ReplaceTet(Id t, const std::vector<std::array<Id, 4>>& pieces)
{
  for (int k = 0; k < 4; ++k)
  {
    std::vector<Id>& list = this->PointTets[this->Connectivity[4 * t + k]];
    list.erase(std::find(list.begin(), list.end(), t));
  }
  std::copy(pieces[0].begin(), pieces[0].end(), &this->Connectivity[4 * t]);
  this->Reshaped.push_back(t);
  for (int k = 0; k < 4; ++k)
  {
    this->PointTets[pieces[0][k]].push_back(t);
  }
  for (std::size_t p = 1; p < pieces.size(); ++p)
  {
    this->Reshaped.push_back(this->GetNumberOfTets());
    this->AddTet(pieces[p].data(), this->Parents[t]);
  }
}

void FractureSplit::Separate(
  Id node, const std::vector<detail::CutEdge>& cuts, std::unordered_map<Id, double>& distance)
{
  const Id copy = this->AddPoint({ node, -1, 0.0 }, this->Canonical[node]);
  const std::vector<Id> around = this->PointTets[node];
  for (Id t : around)
  {
    bool onMinus = false;
    for (int k = 0; k < 4; ++k)
    {
      const Id v = this->Connectivity[4 * t + k];
      if (v != node && distance[v] < 0.0)
      {
        onMinus = true;
      }
    }
    if (!onMinus)
    {
      continue;
    }
    this->ReplaceVertex(t, node, copy);
    for (const CutEdge& cut : cuts)
    {
      if (cut.Twin >= 0 &&
        Holds({ this->Connectivity[4 * t], this->Connectivity[4 * t + 1],
                this->Connectivity[4 * t + 2], this->Connectivity[4 * t + 3] },
          cut.Point))
      {
        this->ReplaceVertex(t, cut.Point, cut.Twin);
      }
    }
  }
}

std::vector<detail::CutEdge> FractureSplit::PlanCuts(
  Id node, const std::vector<Id>& star, std::unordered_map<Id, double>& distance) const
{
  std::vector<CutEdge> cuts = this->DirectCuts(node, star, distance);
  this->ShareCrackParameters(cuts);
  this->AddTwinCuts(cuts);
  SortUnique(cuts);
  return cuts;
}

std::vector<detail::CutEdge> FractureSplit::DirectCuts(
  Id node, const std::vector<Id>& star, std::unordered_map<Id, double>& distance) const
{
  std::vector<CutEdge> cuts;
  for (Id t : star)
  {
    const Id* v = &this->Connectivity[4 * t];
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        if (v[i] != node && v[j] != node && distance[v[i]] * distance[v[j]] < 0.0)
        {
          const Id a = std::min(v[i], v[j]), b = std::max(v[i], v[j]);
          cuts.push_back({ a, b, distance[a] / (distance[a] - distance[b]), -1, -1 });
        }
      }
    }
  }
  SortUnique(cuts);
  return cuts;
}

void FractureSplit::ShareCrackParameters(std::vector<detail::CutEdge>& cuts) const
{
  std::vector<std::pair<std::pair<Id, Id>, double>> parameterOfEdge; // from lower canonical end
  for (CutEdge& cut : cuts)
  {
    Id ca = this->Canonical[cut.A], cb = this->Canonical[cut.B];
    const bool flip = ca > cb;
    if (flip)
    {
      std::swap(ca, cb);
    }
    auto known = std::find_if(parameterOfEdge.begin(), parameterOfEdge.end(),
      [&](const auto& e) { return e.first == std::make_pair(ca, cb); });
    if (known == parameterOfEdge.end())
    {
      parameterOfEdge.push_back({ { ca, cb }, flip ? 1.0 - cut.T : cut.T });
    }
    else
    {
      cut.T = flip ? 1.0 - known->second : known->second;
    }
  }
}

void FractureSplit::AddTwinCuts(std::vector<detail::CutEdge>& cuts) const
{
  const std::size_t direct = cuts.size();
  for (std::size_t c = 0; c < direct; ++c)
  {
    const CutEdge cut = cuts[c];
    for (Id a : this->Copies[this->Canonical[cut.A]])
    {
      for (Id b : this->Copies[this->Canonical[cut.B]])
      {
        if ((a == cut.A && b == cut.B) || a == b)
        {
          continue;
        }
        const std::vector<Id>& around = this->PointTets[a];
        const bool edge = std::any_of(around.begin(), around.end(),
          [&](Id t)
          {
            return Holds({ this->Connectivity[4 * t], this->Connectivity[4 * t + 1],
                           this->Connectivity[4 * t + 2], this->Connectivity[4 * t + 3] },
              b);
          });
        if (edge)
        {
          cuts.push_back(
            a < b ? CutEdge{ a, b, cut.T, -1, -1 } : CutEdge{ b, a, 1.0 - cut.T, -1, -1 });
        }
      }
    }
  }
}

double FractureSplit::WorstCutScore(Id node, const std::vector<Id>& star,
  std::unordered_map<Id, double>& distance, const SplitOptions& options) const
{
  // The cuts Split would make (twins across old cracks and shared parameters included) and
  // the tets holding them, bisected edge after edge in Split's order; new points get ids
  // -1, -2, ... with material positions interpolated along their edges.
  std::vector<CutEdge> cuts = this->PlanCuts(node, star, distance);
  std::vector<std::array<double, 3>> added(cuts.size());
  std::vector<std::pair<Id, std::size_t>> tetCuts;
  // Split's order: by canonical point (the first cut of the same canonical edge), then point.
  std::vector<std::size_t> canonical(cuts.size());
  for (std::size_t c = 0; c < cuts.size(); ++c)
  {
    CutEdge& cut = cuts[c];
    cut.Point = -1 - static_cast<Id>(c);
    const auto key = std::minmax(this->Canonical[cut.A], this->Canonical[cut.B]);
    canonical[c] = c;
    for (std::size_t d = 0; d < c; ++d)
    {
      if (std::minmax(this->Canonical[cuts[d].A], this->Canonical[cuts[d].B]) == key)
      {
        canonical[c] = d;
        break;
      }
    }
    for (int i = 0; i < 3; ++i)
    {
      const double a = this->Material[3 * cut.A + i];
      added[c][i] = a + cut.T * (this->Material[3 * cut.B + i] - a);
    }
    for (Id t : this->PointTets[cut.A])
    {
      const Id* v = &this->Connectivity[4 * t];
      if (Holds({ v[0], v[1], v[2], v[3] }, cut.B))
      {
        tetCuts.emplace_back(t, c);
      }
    }
  }
  std::sort(tetCuts.begin(), tetCuts.end(),
    [&](const auto& x, const auto& y)
    {
      return x.first != y.first ? x.first < y.first
                                : std::make_pair(canonical[x.second], x.second) <
          std::make_pair(canonical[y.second], y.second);
    });
  auto position = [&](Id p) { return p >= 0 ? &this->Material[3 * p] : added[-1 - p].data(); };
  double worst = std::numeric_limits<double>::infinity();
  std::vector<Tet> pieces;
  for (std::size_t i = 0; i < tetCuts.size();)
  {
    const Id t = tetCuts[i].first;
    const Id* v = &this->Connectivity[4 * t];
    pieces.assign(1, { v[0], v[1], v[2], v[3] });
    for (; i < tetCuts.size() && tetCuts[i].first == t; ++i)
    {
      Bisect(pieces, cuts[tetCuts[i].second]);
    }
    for (const Tet& piece : pieces)
    {
      const double* corners[4] = { position(piece[0]), position(piece[1]), position(piece[2]),
        position(piece[3]) };
      worst = std::min(worst, CutTetScore(corners, options, this->ReferenceSize));
    }
  }
  return worst;
}

double FractureSplit::GetTetQuality(Id tet) const
{
  const Id* v = &this->Connectivity[4 * tet];
  const double* corners[4] = { &this->Material[3 * v[0]], &this->Material[3 * v[1]],
    &this->Material[3 * v[2]], &this->Material[3 * v[3]] };
  return ShapeQuality(corners);
}

double FractureSplit::GetTetSize(Id tet) const
{
  const Id* v = &this->Connectivity[4 * tet];
  const double* corners[4] = { &this->Material[3 * v[0]], &this->Material[3 * v[1]],
    &this->Material[3 * v[2]], &this->Material[3 * v[3]] };
  double size, longest;
  SizeAndLongestEdge(corners, size, longest);
  return size;
}

double FractureSplit::GetTetMinDihedralAngle(Id tet) const
{
  const Id* v = &this->Connectivity[4 * tet];
  double normal[4][3]; // unit outward normals of the faces opposite each vertex
  for (int k = 0; k < 4; ++k)
  {
    const double* a = &this->Material[3 * v[(k + 1) % 4]];
    const double* b = &this->Material[3 * v[(k + 2) % 4]];
    const double* c = &this->Material[3 * v[(k + 3) % 4]];
    const double* o = &this->Material[3 * v[k]];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    double* n = normal[k];
    n[0] = u[1] * w[2] - u[2] * w[1];
    n[1] = u[2] * w[0] - u[0] * w[2];
    n[2] = u[0] * w[1] - u[1] * w[0];
    const double side = n[0] * (o[0] - a[0]) + n[1] * (o[1] - a[1]) + n[2] * (o[2] - a[2]);
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double scale = length > 0.0 ? (side > 0.0 ? -1.0 : 1.0) / length : 0.0;
    n[0] *= scale;
    n[1] *= scale;
    n[2] *= scale;
  }
  // The dihedral angle at the edge shared by faces i and j is pi minus the angle between
  // their outward normals.
  double largestCosine = -1.0;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      largestCosine = std::max(largestCosine,
        -(normal[i][0] * normal[j][0] + normal[i][1] * normal[j][1] + normal[i][2] * normal[j][2]));
    }
  }
  return std::acos(std::min(1.0, largestCosine)) * 180.0 / std::acos(-1.0);
}

std::vector<FractureSplit::TetFace> FractureSplit::SortedFaces() const
{
  const Id n = this->GetNumberOfTets();
  std::vector<TetFace> faces(4 * static_cast<std::size_t>(n));
  for (Id t = 0; t < n; ++t)
  {
    const Id* v = &this->Connectivity[4 * t];
    for (int f = 0; f < 4; ++f)
    {
      TetFace& face = faces[4 * t + f];
      face.V = { v[FaceVertices[f][0]], v[FaceVertices[f][1]], v[FaceVertices[f][2]] };
      std::sort(face.V.begin(), face.V.end());
      face.Slot = 4 * t + f;
    }
  }
  // Equal faces side by side (a sort, not a hash: about 3x faster here, and no allocation
  // per face); slots break ties so that the order is deterministic.
  std::sort(faces.begin(), faces.end(),
    [](const TetFace& a, const TetFace& b)
    {
      return a.V[0] != b.V[0] ? a.V[0] < b.V[0]
        : a.V[1] != b.V[1]    ? a.V[1] < b.V[1]
        : a.V[2] != b.V[2]    ? a.V[2] < b.V[2]
                              : a.Slot < b.Slot;
    });
  return faces;
}

std::vector<Id> FractureSplit::SeparatePinchedNodes(const std::vector<Id>& nodes)
{
  std::vector<Id> copies;
  std::vector<std::pair<std::array<Id, 2>, std::size_t>> faces; // the faces through the node
  for (const Id node : nodes)
  {
    std::vector<Id> star = this->PointTets[node];
    if (star.size() < 2)
    {
      continue;
    }
    std::sort(star.begin(), star.end());
    // Tets of the star joined through a face with the node: by that face's other two points.
    faces.clear();
    for (std::size_t i = 0; i < star.size(); ++i)
    {
      const Id* v = &this->Connectivity[4 * star[i]];
      Id others[3];
      int n = 0;
      for (int k = 0; k < 4; ++k)
      {
        if (v[k] != node)
        {
          others[n++] = v[k];
        }
      }
      for (int k = 0; k < 3; ++k)
      {
        std::array<Id, 2> edge = { others[k], others[(k + 1) % 3] };
        std::sort(edge.begin(), edge.end());
        faces.emplace_back(edge, i);
      }
    }
    std::sort(faces.begin(), faces.end());
    std::vector<Id> parent(star.size());
    std::iota(parent.begin(), parent.end(), 0);
    for (std::size_t f = 0; f + 1 < faces.size(); ++f)
    {
      if (faces[f].first == faces[f + 1].first)
      {
        const Id a = FindRoot(parent, static_cast<Id>(faces[f].second));
        const Id b = FindRoot(parent, static_cast<Id>(faces[f + 1].second));
        parent[std::max(a, b)] = std::min(a, b);
      }
    }
    std::vector<Id> group;
    const Id groups = NumberComponents(parent, group); // in order of the lowest tet
    for (Id g = 1; g < groups; ++g)
    {
      const Id copy = this->AddPoint({ node, -1, 0.0 }, this->Canonical[node]);
      for (std::size_t i = 0; i < star.size(); ++i)
      {
        if (group[i] == g)
        {
          this->ReplaceVertex(star[i], node, copy);
        }
      }
      copies.push_back(copy);
    }
  }
  return copies;
}

Id FractureSplit::ComputeFragments(std::vector<Id>& fragmentOfTet) const
{
  return this->ComputeSurface(nullptr, nullptr, nullptr, &fragmentOfTet);
}

void FractureSplit::ComputeBoundary(
  std::vector<Id>& faces, std::vector<char>& isCrack, std::vector<Id>* faceTets) const
{
  this->ComputeSurface(&faces, &isCrack, faceTets, nullptr);
}

Id FractureSplit::ComputeSurface(std::vector<Id>* faces, std::vector<char>* isCrack,
  std::vector<Id>* faceTets, std::vector<Id>* fragmentOfTet) const
{
  const Id n = this->GetNumberOfTets();
  const std::vector<TetFace> sorted = this->SortedFaces();
  std::vector<Id> boundary; // slots 4 t + f of the faces of one tet only
  std::vector<Id> parent(fragmentOfTet ? n : 0);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0; i < sorted.size();)
  {
    std::size_t j = i + 1;
    while (j < sorted.size() && sorted[j].V == sorted[i].V)
    {
      ++j;
    }
    if (j == i + 1)
    {
      boundary.push_back(sorted[i].Slot);
    }
    for (std::size_t k = i + 1; k < j && fragmentOfTet; ++k)
    {
      const Id a = FindRoot(parent, sorted[i].Slot / 4), b = FindRoot(parent, sorted[k].Slot / 4);
      parent[std::max(a, b)] = std::min(a, b);
    }
    i = j;
  }
  const Id count = fragmentOfTet ? NumberComponents(parent, *fragmentOfTet) : 0;
  if (!faces)
  {
    return count;
  }
  // Boundary faces in tet order, outward; a crack face has a twin: another boundary face
  // with the same canonical points.
  std::sort(boundary.begin(), boundary.end());
  faces->clear();
  if (faceTets)
  {
    faceTets->clear();
  }
  std::vector<std::pair<std::array<Id, 3>, std::size_t>> canonical(boundary.size());
  for (std::size_t i = 0; i < boundary.size(); ++i)
  {
    const Id t = boundary[i] / 4;
    const int* f = FaceVertices[boundary[i] % 4];
    const Id* v = &this->Connectivity[4 * t];
    faces->insert(faces->end(), { v[f[0]], v[f[1]], v[f[2]] });
    if (faceTets)
    {
      faceTets->push_back(t);
    }
    canonical[i].first = { this->Canonical[v[f[0]]], this->Canonical[v[f[1]]],
      this->Canonical[v[f[2]]] };
    std::sort(canonical[i].first.begin(), canonical[i].first.end());
    canonical[i].second = i;
  }
  if (!isCrack)
  {
    return count;
  }
  std::sort(canonical.begin(), canonical.end());
  isCrack->assign(boundary.size(), 0);
  for (std::size_t i = 0; i + 1 < canonical.size(); ++i)
  {
    if (canonical[i].first == canonical[i + 1].first)
    {
      (*isCrack)[canonical[i].second] = (*isCrack)[canonical[i + 1].second] = 1;
    }
  }
  return count;
}

std::vector<Id> FractureSplit::CrackSheets(
  const std::vector<Id>& faces, const std::vector<Id>& crackFaces) const
{
  std::vector<Id> parent(crackFaces.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::unordered_map<std::uint64_t, Id> edgeOwner; // canonical edge -> its first crack face
  for (std::size_t c = 0; c < crackFaces.size(); ++c)
  {
    const Id* f = &faces[3 * crackFaces[c]];
    for (int k = 0; k < 3; ++k)
    {
      Id a = this->Canonical[f[k]], b = this->Canonical[f[(k + 1) % 3]];
      if (a > b)
      {
        std::swap(a, b);
      }
      const std::uint64_t key =
        (static_cast<std::uint64_t>(a) << 32) ^ static_cast<std::uint64_t>(b);
      auto [it, first] = edgeOwner.emplace(key, static_cast<Id>(c));
      if (!first)
      {
        const Id ra = FindRoot(parent, it->second), rb = FindRoot(parent, static_cast<Id>(c));
        parent[std::max(ra, rb)] = std::min(ra, rb);
      }
    }
  }
  std::vector<Id> sheetOfFace;
  NumberComponents(parent, sheetOfFace);
  return sheetOfFace;
}
}
