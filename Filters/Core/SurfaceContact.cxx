#include "SurfaceContact.h"

#include "FractureSimulation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <numeric>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace fracture
{
using Id = SurfaceContact::Id;

namespace
{

struct V3
{
  double X, Y, Z;
};
inline V3 Load(const std::vector<double>& a, Id p)
{
  return { a[3 * p], a[3 * p + 1], a[3 * p + 2] };
}
inline V3 operator-(const V3& a, const V3& b)
{
  return { a.X - b.X, a.Y - b.Y, a.Z - b.Z };
}
inline V3 operator+(const V3& a, const V3& b)
{
  return { a.X + b.X, a.Y + b.Y, a.Z + b.Z };
}
inline V3 operator*(double s, const V3& a)
{
  return { s * a.X, s * a.Y, s * a.Z };
}
inline double Dot(const V3& a, const V3& b)
{
  return a.X * b.X + a.Y * b.Y + a.Z * b.Z;
}
inline V3 Cross(const V3& a, const V3& b)
{
  return { a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X };
}
inline void Add(std::vector<double>& a, Id p, const V3& f)
{
  a[3 * p] += f.X;
  a[3 * p + 1] += f.Y;
  a[3 * p + 2] += f.Z;
}

// A triangle's corner a, edges b - a and c - a, their dot products and Gram determinant: what
// the barycentric weights of any point need of it (computed once per pass, not per pair).
struct TriangleFrame
{
  V3 A, E0, E1;
  double D00, D01, D11, Det;
};
TriangleFrame Frame(const V3& a, const V3& b, const V3& c)
{
  TriangleFrame t{ a, b - a, c - a, 0.0, 0.0, 0.0, 0.0 };
  t.D00 = Dot(t.E0, t.E0);
  t.D01 = Dot(t.E0, t.E1);
  t.D11 = Dot(t.E1, t.E1);
  t.Det = t.D00 * t.D11 - t.D01 * t.D01;
  return t;
}

// Barycentric weights of the projection of q onto the triangle; false for a degenerate one.
bool Barycentric(const V3& q, const TriangleFrame& t, double w[3])
{
  if (!(t.Det > 0.0))
  {
    return false;
  }
  const V3 r = q - t.A;
  const double d20 = Dot(r, t.E0), d21 = Dot(r, t.E1);
  w[1] = (t.D11 * d20 - t.D01 * d21) / t.Det;
  w[2] = (t.D00 * d21 - t.D01 * d20) / t.Det;
  w[0] = 1.0 - w[1] - w[2];
  return true;
}

// The point of the triangle nearest q, its edges and corners included (Ericson, Real-Time
// Collision Detection, 5.1.5, on the frame's dot products): its barycentric weights w and the
// squared distance to it.
double ClosestOnTriangle(const V3& q, const TriangleFrame& t, double w[3])
{
  const auto set = [w](double w0, double w1, double w2)
  {
    w[0] = w0;
    w[1] = w1;
    w[2] = w2;
  };
  const V3 ap = q - t.A;
  const double d1 = Dot(t.E0, ap), d2 = Dot(t.E1, ap); // from a
  const double d3 = d1 - t.D00, d4 = d2 - t.D01;       // from b
  const double d5 = d1 - t.D01, d6 = d2 - t.D11;       // from c
  const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    set(1.0, 0.0, 0.0);
  }
  else if (d3 >= 0.0 && d4 <= d3)
  {
    set(0.0, 1.0, 0.0);
  }
  else if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double s = d1 / (d1 - d3);
    set(1.0 - s, s, 0.0);
  }
  else if (d6 >= 0.0 && d5 <= d6)
  {
    set(0.0, 0.0, 1.0);
  }
  else if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double s = d2 / (d2 - d6);
    set(1.0 - s, 0.0, s);
  }
  else if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
  {
    const double s = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    set(0.0, 1.0 - s, s);
  }
  else if (va + vb + vc > 0.0)
  {
    const double sum = va + vb + vc;
    set(1.0 - (vb + vc) / sum, vb / sum, vc / sum);
  }
  else // degenerate: its nearest corner
  {
    const double corner[3] = { Dot(ap, ap), Dot(ap - t.E0, ap - t.E0), Dot(ap - t.E1, ap - t.E1) };
    const int k = static_cast<int>(std::min_element(corner, corner + 3) - corner);
    set(k == 0, k == 1, k == 2);
  }
  const V3 d = ap - (w[1] * t.E0 + w[2] * t.E1);
  return Dot(d, d);
}

// Whether q is inside the tet (a, b, c, o) of either orientation: barycentric weights of at
// least -1e-9 (exact for the points the contact meets; concave corners give no false hits).
bool InsideWholeTet(const V3& q, const V3& a, const V3& b, const V3& c, const V3& o)
{
  const auto volume = [](const V3& p0, const V3& p1, const V3& p2, const V3& p3)
  { return Dot(Cross(p1 - p0, p2 - p0), p3 - p0); };
  const double whole = volume(a, b, c, o);
  const double tolerance = -1e-9 * std::abs(whole);
  const double sign = whole >= 0.0 ? 1.0 : -1.0;
  return whole != 0.0 && sign * volume(q, b, c, o) >= tolerance &&
    sign * volume(a, q, c, o) >= tolerance && sign * volume(a, b, q, o) >= tolerance &&
    sign * volume(a, b, c, q) >= tolerance;
}

// Runs collect(begin, end, result) over the ranges of [0, count) that parallelFor makes,
// each range into a result of its own, then visit(result) for every range in the order of
// their beginnings: whatever the threads and the order they ran in, visit sees the same
// sequence as one loop would.
template <typename Result, typename Collect, typename Visit>
void CollectInRanges(const SurfaceContact::ParallelForFunction& parallelFor, Id count,
  Collect&& collect, Visit&& visit)
{
  struct Range
  {
    Id Begin;
    Result Value;
  };
  std::vector<Range> ranges;
  std::mutex joining;
  parallelFor(count,
    [&](Id begin, Id end)
    {
      Range range{ begin, {} };
      collect(begin, end, range.Value);
      const std::lock_guard<std::mutex> guard(joining);
      ranges.push_back(std::move(range));
    });
  std::sort(
    ranges.begin(), ranges.end(), [](const Range& a, const Range& b) { return a.Begin < b.Begin; });
  for (const Range& range : ranges)
  {
    visit(range.Value);
  }
}

// Whether the edge (p, q) of the triangles f1 and f2 (3 ids each, outward) is a ridge: convex
// (f2's corner off the edge behind f1's plane), bent by at least 45 degrees (the
// bumps of a crack's surface, 20 to 40, are left to its vertices: they doubled the contact's cost).
bool IsRidge(const std::vector<double>& x, const Id* f1, const Id* f2, Id p, Id q)
{
  const auto normal = [&x](const Id* f)
  {
    const V3 n = Cross(Load(x, f[1]) - Load(x, f[0]), Load(x, f[2]) - Load(x, f[0]));
    const double length = std::sqrt(Dot(n, n));
    return length > 0.0 ? (1.0 / length) * n : V3{ 0, 0, 0 };
  };
  const V3 n1 = normal(f1), n2 = normal(f2);
  const Id off = f2[0] != p && f2[0] != q ? f2[0] : f2[1] != p && f2[1] != q ? f2[1] : f2[2];
  constexpr double cosineOfBend = 0.7071067811865476; // cos(45 degrees)
  return Dot(Load(x, off) - Load(x, p), n1) < 0.0 && Dot(n1, n2) < cosineOfBend;
}

// A hash of a triangle's points and the vertex behind it.
struct FaceHash
{
  std::size_t operator()(const std::array<Id, 4>& k) const
  {
    std::size_t h = 0;
    for (const Id v : k)
    {
      h = h * 0x9E3779B97F4A7C15ull + static_cast<std::size_t>(v);
    }
    return h ^ (h >> 29);
  }
};

// The fragment whose points skip each triangle: its own, as a piece's vertices never need
// pushing out of that piece, but none (-1) for a crack face whose other side (the face of the
// same canonical points) is the same piece: there the crack has not yet cut it through, and its
// two sides meet.
std::vector<Id> SkippingFragments(const std::vector<Id>& faces, const std::vector<Id>& faceFragment,
  const std::vector<char>& isCrack, const std::vector<Id>& canonical)
{
  std::vector<Id> skippedBy = faceFragment;
  std::vector<std::pair<std::array<Id, 3>, Id>> sides; // canonical triangle, face
  for (std::size_t f = 0; f < faceFragment.size(); ++f)
  {
    if (isCrack[f])
    {
      std::array<Id, 3> key = { canonical[faces[3 * f]], canonical[faces[3 * f + 1]],
        canonical[faces[3 * f + 2]] };
      std::sort(key.begin(), key.end());
      sides.emplace_back(key, static_cast<Id>(f));
    }
  }
  std::sort(sides.begin(), sides.end());
  for (std::size_t begin = 0, end = 0; begin < sides.size(); begin = end)
  {
    for (end = begin + 1; end < sides.size() && sides[end].first == sides[begin].first; ++end)
    {
    }
    for (std::size_t a = begin; a < end; ++a)
    {
      for (std::size_t b = begin; b < end; ++b)
      {
        if (a != b && faceFragment[sides[a].second] == faceFragment[sides[b].second])
        {
          skippedBy[sides[a].second] = -1;
        }
      }
    }
  }
  // Nor the faces that touch such a crack (by canonical points): at its mouth the outer
  // surface of one side is where the other side's vertices enter it (a glass vertex went 1 cm
  // into its own piece there, unseen until the crack cut the piece in two).
  std::vector<char> atCrack(canonical.size(), 0);
  for (std::size_t f = 0; f < faceFragment.size(); ++f)
  {
    if (skippedBy[f] < 0)
    {
      for (int k = 0; k < 3; ++k)
      {
        atCrack[canonical[faces[3 * f + k]]] = 1;
      }
    }
  }
  for (std::size_t f = 0; f < faceFragment.size(); ++f)
  {
    if (atCrack[canonical[faces[3 * f]]] || atCrack[canonical[faces[3 * f + 1]]] ||
      atCrack[canonical[faces[3 * f + 2]]])
    {
      skippedBy[f] = -1;
    }
  }
  return skippedBy;
}

}

void SurfaceContact::SetSurface(std::vector<Id> faces, std::vector<Id> opposite,
  std::vector<Id> faceFragment, const std::vector<char>& isCrack, std::vector<Id> pointFragment,
  const std::vector<Id>& canonical, const std::vector<Id>& tets, const std::vector<double>& x)
{
  if (this->Listed)
  {
    this->KeepListing(false);
  }
  this->Hits.clear(); // they name the old surface's triangles
  this->Faces = std::move(faces);
  this->Opposite = std::move(opposite);
  this->FaceFragment = std::move(faceFragment);
  this->PointFragment = std::move(pointFragment);
  this->Canonical = canonical;
  this->SkippedBy = SkippingFragments(this->Faces, this->FaceFragment, isCrack, canonical);
  const Id n = static_cast<Id>(canonical.size());
  std::vector<char> onSurface(n, 0);
  this->Points.clear();
  this->Edges.clear();
  std::vector<double> lengths;
  lengths.reserve(3 * this->Opposite.size());
  for (std::size_t f = 0; f < this->Opposite.size(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Id p = this->Faces[3 * f + k], q = this->Faces[3 * f + (k + 1) % 3];
      if (!onSurface[p])
      {
        onSurface[p] = 1;
        this->Points.push_back(p);
      }
      this->Edges.push_back(std::min(p, q));
      this->Edges.push_back(std::max(p, q));
      const V3 d = Load(x, p) - Load(x, q);
      lengths.push_back(std::sqrt(Dot(d, d)));
    }
  }
  // Unique edges (pairs sorted as 128-bit keys).
  std::vector<std::pair<Id, Id>> pairs(this->Edges.size() / 2);
  for (std::size_t e = 0; e < pairs.size(); ++e)
  {
    pairs[e] = { this->Edges[2 * e], this->Edges[2 * e + 1] };
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  this->Edges.resize(2 * pairs.size());
  for (std::size_t e = 0; e < pairs.size(); ++e)
  {
    this->Edges[2 * e] = pairs[e].first;
    this->Edges[2 * e + 1] = pairs[e].second;
  }
  // The edge points: points along every ridge (two triangles meeting at a convex edge bent by
  // at least 45 degrees), which meet the other pieces as vertices do.
  std::vector<Id> edgeFaces(2 * pairs.size(), -1);
  std::vector<int> faceCount(pairs.size(), 0);
  for (std::size_t f = 0; f < this->Opposite.size(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Id p = this->Faces[3 * f + k], q = this->Faces[3 * f + (k + 1) % 3];
      const std::pair<Id, Id> key(std::min(p, q), std::max(p, q));
      const std::size_t e = std::lower_bound(pairs.begin(), pairs.end(), key) - pairs.begin();
      if (faceCount[e] < 2)
      {
        edgeFaces[2 * e + faceCount[e]] = static_cast<Id>(f);
      }
      ++faceCount[e];
    }
  }
  const Id listedBefore = this->RealPoints; // ids from here on were edge points, or new
  this->RealPoints = n;
  this->RealSurfacePoints = this->Points.size();
  this->EdgePointEnds.clear();
  for (std::size_t e = 0; e < pairs.size(); ++e)
  {
    const Id p = pairs[e].first, q = pairs[e].second;
    if (faceCount[e] != 2 || // a crack's front, or pieces touching along it
      !IsRidge(x, &this->Faces[3 * edgeFaces[2 * e]], &this->Faces[3 * edgeFaces[2 * e + 1]], p, q))
    {
      continue;
    }
    this->Points.push_back(n + static_cast<Id>(this->EdgePointEnds.size() / 2));
    this->EdgePointEnds.insert(this->EdgePointEnds.end(), { p, q });
    this->PointFragment.push_back(this->FaceFragment[edgeFaces[2 * e]]);
  }
  // The median edge, not the mean (cracks refine the surface locally): the unit of the
  // penetrations reported.
  this->MedianEdge = this->SmallEdge = 0.0;
  if (!lengths.empty())
  {
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    this->MedianEdge = lengths[lengths.size() / 2];
    // The slack: a tenth of the tenth percentile, the crack's small faces.
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 10, lengths.end());
    this->SmallEdge = lengths[lengths.size() / 10];
  }
  const Id extent = static_cast<Id>(this->PointFragment.size());
  for (Id k = listedBefore; k < std::min(extent, static_cast<Id>(this->Referenced.size())); ++k)
  {
    this->Referenced[k] = 0;
  }
  this->Referenced.resize(extent, 0);
  this->Reference.resize(3 * extent, 0.0);
  // The tets around every surface point (CSR).
  this->Tets = tets;
  this->StarStart.assign(n + 1, 0);
  for (const Id p : tets)
  {
    this->StarStart[p + 1] += onSurface[p];
  }
  std::partial_sum(this->StarStart.begin(), this->StarStart.end(), this->StarStart.begin());
  this->StarTets.resize(this->StarStart[n]);
  std::vector<Id> filled(this->StarStart.begin(), this->StarStart.end() - 1);
  for (std::size_t k = 0; k < tets.size(); ++k)
  {
    if (onSurface[tets[k]])
    {
      this->StarTets[filled[tets[k]]++] = static_cast<Id>(k / 4);
    }
  }
}

void SurfaceContact::BoxTree::Build(std::vector<BoxedFace> boxed)
{
  this->Nodes.clear();
  this->Leaves = std::move(boxed);
  if (this->Leaves.empty())
  {
    return;
  }
  this->Nodes.reserve(2 * this->Leaves.size() / LeafSize + 2);
  this->Split(0, this->Leaves.size());
}

void SurfaceContact::BoxTree::Refit(const std::vector<BoxedFace>& boxed)
{
  for (BoxedFace& leaf : this->Leaves)
  {
    leaf = boxed[leaf.Face];
  }
  // Children come after their parents: the boxes grow from the leaves up.
  for (std::size_t k = this->Nodes.size(); k-- > 0;)
  {
    Node& node = this->Nodes[k];
    const auto grow = [&node](const double lo[3], const double hi[3])
    {
      for (int i = 0; i < 3; ++i)
      {
        node.Lo[i] = std::min(node.Lo[i], lo[i]);
        node.Hi[i] = std::max(node.Hi[i], hi[i]);
      }
    };
    for (int i = 0; i < 3; ++i)
    {
      node.Lo[i] = std::numeric_limits<double>::infinity();
      node.Hi[i] = -node.Lo[i];
    }
    if (node.Left == 0)
    {
      for (std::size_t j = node.Begin; j < node.End; ++j)
      {
        grow(this->Leaves[j].Lo, this->Leaves[j].Hi);
      }
    }
    else
    {
      for (const std::size_t child : { node.Left, node.Right })
      {
        grow(this->Nodes[child].Lo, this->Nodes[child].Hi);
      }
    }
  }
}

std::size_t SurfaceContact::BoxTree::Split(std::size_t begin, std::size_t end)
{
  const std::size_t index = this->Nodes.size();
  this->Nodes.emplace_back();
  Node node;
  node.Begin = begin;
  node.End = end;
  double centreLo[3], centreHi[3];
  for (int i = 0; i < 3; ++i)
  {
    node.Lo[i] = centreLo[i] = std::numeric_limits<double>::infinity();
    node.Hi[i] = centreHi[i] = -node.Lo[i];
  }
  node.Fragment = this->Leaves[begin].Fragment;
  for (std::size_t k = begin; k < end; ++k)
  {
    const BoxedFace& b = this->Leaves[k];
    for (int i = 0; i < 3; ++i)
    {
      node.Lo[i] = std::min(node.Lo[i], b.Lo[i]);
      node.Hi[i] = std::max(node.Hi[i], b.Hi[i]);
      const double centre = 0.5 * (b.Lo[i] + b.Hi[i]);
      centreLo[i] = std::min(centreLo[i], centre);
      centreHi[i] = std::max(centreHi[i], centre);
    }
    node.Fragment = b.Fragment == node.Fragment ? node.Fragment : -1;
  }
  if (end - begin > LeafSize)
  {
    // Median split along the widest spread of the boxes' centres.
    int axis = 0;
    for (int i = 1; i < 3; ++i)
    {
      axis = centreHi[i] - centreLo[i] > centreHi[axis] - centreLo[axis] ? i : axis;
    }
    const std::size_t middle = begin + (end - begin) / 2;
    std::nth_element(this->Leaves.begin() + begin, this->Leaves.begin() + middle,
      this->Leaves.begin() + end,
      [axis](const BoxedFace& a, const BoxedFace& b)
      { return a.Lo[axis] + a.Hi[axis] < b.Lo[axis] + b.Hi[axis]; });
    node.Left = this->Split(begin, middle);
    node.Right = this->Split(middle, end);
  }
  this->Nodes[index] = node;
  return index;
}

template <typename F>
void SurfaceContact::BoxTree::Visit(const double q[3], Id skipFragment, F&& f) const
{
  if (this->Nodes.empty())
  {
    return;
  }
  std::size_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = this->Nodes[stack[--top]];
    if (q[0] < node.Lo[0] || q[1] < node.Lo[1] || q[2] < node.Lo[2] || q[0] > node.Hi[0] ||
      q[1] > node.Hi[1] || q[2] > node.Hi[2] ||
      (skipFragment >= 0 && node.Fragment == skipFragment))
    {
      continue; // not here, or only the point's own piece's outer surface
    }
    if (node.Left == 0) // a leaf (the root is never a child)
    {
      for (std::size_t k = node.Begin; k < node.End; ++k)
      {
        const BoxedFace& b = this->Leaves[k];
        if ((skipFragment < 0 || b.Fragment != skipFragment) && q[0] >= b.Lo[0] &&
          q[1] >= b.Lo[1] && q[2] >= b.Lo[2] && q[0] <= b.Hi[0] && q[1] <= b.Hi[1] &&
          q[2] <= b.Hi[2])
        {
          f(b.Face);
        }
      }
      continue;
    }
    stack[top++] = node.Left;
    stack[top++] = node.Right;
  }
}

// How far a surface point has moved at most since its pairs were listed (0 for the points not
// listed yet).
double SurfaceContact::Moved(const std::vector<double>& x) const
{
  double moved = 0.0;
  for (const Id p : this->Points)
  {
    if (this->Referenced[p])
    {
      const V3 d = Load(x, p) - Load(this->Reference, p);
      moved = std::max(moved, Dot(d, d));
    }
  }
  return std::sqrt(moved);
}

// The triangles' boxes, grown by the deepest tracked penetration and by how far a point and a
// triangle may move together before the next build.
std::vector<SurfaceContact::BoxedFace> SurfaceContact::GrownBoxes(
  const std::vector<double>& x, double grow) const
{
  const std::size_t faces = this->Opposite.size();
  std::vector<BoxedFace> boxed;
  boxed.reserve(faces);
  for (std::size_t f = 0; f < faces; ++f)
  {
    double longest = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const V3 e = Load(x, this->Faces[3 * f + k]) - Load(x, this->Faces[3 * f + (k + 1) % 3]);
      longest = std::max(longest, Dot(e, e));
    }
    const double margin = MedianHeadroom * this->TrackedDepth(longest) + grow;
    boxed.emplace_back();
    BoxedFace& b = boxed.back();
    b.Face = static_cast<Id>(f);
    b.Fragment = this->SkippedBy[f];
    for (int i = 0; i < 3; ++i)
    {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int k = 0; k < 3; ++k)
      {
        const double c = x[3 * this->Faces[3 * f + k] + i];
        lo = std::min(lo, c - margin);
        hi = std::max(hi, c + margin);
      }
      b.Lo[i] = lo;
      b.Hi[i] = hi;
    }
  }
  return boxed;
}

// Appends to pairs the triangles of tree whose box holds point p, that accept takes, that are
// not p's own piece's to skip (SkippedBy) nor of its own tets, and whose plane it is near (it and
// they may move by grow together before the next build).
template <typename Accept>
void SurfaceContact::NearFaces(const BoxTree& tree, const std::vector<double>& x, Id p, double grow,
  Accept&& accept, std::vector<Id>& pairs) const
{
  const V3 xp = Load(x, p);
  const double q[3] = { xp.X, xp.Y, xp.Z };
  tree.Visit(q, this->PointFragment[p],
    [&](Id face)
    {
      const double* plane = &this->Normals[PlaneSize * face];
      const double d = Dot(xp, V3{ plane[0], plane[1], plane[2] }) - plane[3];
      if (!(d < grow && -d < MedianHeadroom * plane[4] + grow) || !accept(face))
      {
        return;
      }
      const Id* v = &this->Faces[3 * face];
      const Id tet[4] = { v[0], v[1], v[2], this->Opposite[face] };
      if (Skips(p, tet))
      {
        return;
      }
      // Near enough to come within its tracked depth of the triangle.
      TriangleFrame frame;
      std::memcpy(&frame, plane + 5, sizeof(frame));
      double w[3];
      const double reach = MedianHeadroom * plane[4] + grow;
      if (ClosestOnTriangle(xp, frame, w) <= reach * reach)
      {
        pairs.push_back(face);
      }
    });
}

// The pairs of the surface points [begin, end), each point's in the order of the triangles: a
// point listed before (update non-empty) keeps its pairs with the triangles still there (but
// those of its own piece) and adds the triangles that came since or that its piece is to meet
// now; any other searches every triangle.
void SurfaceContact::ListPairs(const std::vector<double>& x, double grow, const PairUpdate& update,
  Id begin, Id end, PairList& range) const
{
  range.Ends.reserve(end - begin);
  const auto every = [](Id) { return true; };
  for (Id i = begin; i < end; ++i)
  {
    const Id p = this->Points[i], own = this->PointFragment[p];
    const std::size_t first = range.Faces.size();
    const Id slot = update.Slot.empty() ? -1 : update.Slot[p];
    if (slot < 0)
    {
      this->NearFaces(this->Tree, x, p, grow, every, range.Faces);
    }
    else
    {
      const std::vector<Id>& start = this->Previous.PairStart;
      for (Id k = start[slot]; k < start[slot + 1]; ++k)
      {
        const Id face = update.Face[this->Previous.PairFaces[k]];
        if (face >= 0 && this->SkippedBy[face] != own)
        {
          range.Faces.push_back(face);
        }
      }
      this->NearFaces(
        this->Additions, x, p, grow,
        [&](Id face)
        {
          return update.Added[face] &&
            (update.Changed[face] || update.BigSibling[this->FaceFragment[face]] == own);
        },
        range.Faces);
    }
    std::sort(range.Faces.begin() + first, range.Faces.end());
    range.Faces.erase(
      std::unique(range.Faces.begin() + first, range.Faces.end()), range.Faces.end());
    range.Ends.push_back(static_cast<Id>(range.Faces.size()));
  }
}

// The pairs listed for this surface become the base of the next build's update, with the
// surface they were listed for when a new one replaces it (when it stays, it is this one).
void SurfaceContact::KeepListing(bool staying)
{
  Listing& old = this->Previous;
  if (!staying)
  {
    old.Faces = std::move(this->Faces);
    old.Opposite = std::move(this->Opposite);
    old.Points = std::move(this->Points);
    old.RealSurfacePoints = this->RealSurfacePoints;
    old.RealPoints = this->RealPoints;
    old.EdgePointEnds = std::move(this->EdgePointEnds); // SetSurface lists its own next
    old.EdgeReferenced.assign(this->Referenced.begin() + this->RealPoints, this->Referenced.end());
    old.EdgeReference.assign(this->Reference.begin() + 3 * this->RealPoints, this->Reference.end());
    old.PointFragment = std::move(this->PointFragment);
    old.FaceFragment = std::move(this->FaceFragment);
  }
  old.PairStart = std::move(this->PairStart);
  old.PairFaces = std::move(this->PairFaces);
  old.Valid = true;
  old.Staying = staying;
  this->Listed = false;
}

// What the pairs listed for the previous surface tell about this one (see BuildPairs); the
// points that moved by more than far since their listing are listed again (no longer
// Referenced).
SurfaceContact::PairUpdate SurfaceContact::ComparePrevious(const std::vector<double>& x, double far)
{
  PairUpdate update;
  const Listing& old = this->Previous;
  if (old.Staying) // the same triangles, points (edge points too) and pieces
  {
    update.Face.resize(this->Opposite.size());
    std::iota(update.Face.begin(), update.Face.end(), 0);
    update.Changed.assign(this->Opposite.size(), 0);
    update.Slot.assign(this->PointFragment.size(), -1);
    for (std::size_t i = 0; i < this->Points.size(); ++i)
    {
      update.Slot[this->Points[i]] = static_cast<Id>(i);
    }
    Id pieces = 0;
    for (const Id f : this->FaceFragment)
    {
      pieces = std::max(pieces, f + 1);
    }
    update.BigSibling.assign(pieces, -1);
    this->MarkMoved(x, far, update);
    return update;
  }
  // The triangles of both surfaces, by their points and the vertex behind.
  std::unordered_map<std::array<Id, 4>, Id, FaceHash> before;
  before.reserve(old.Opposite.size());
  for (std::size_t f = 0; f < old.Opposite.size(); ++f)
  {
    before.emplace(std::array<Id, 4>{ old.Faces[3 * f], old.Faces[3 * f + 1], old.Faces[3 * f + 2],
                     old.Opposite[f] },
      static_cast<Id>(f));
  }
  update.Face.assign(old.Opposite.size(), -1);
  update.Changed.assign(this->Opposite.size(), 1);
  for (std::size_t f = 0; f < this->Opposite.size(); ++f)
  {
    const auto found = before.find(std::array<Id, 4>{
      this->Faces[3 * f], this->Faces[3 * f + 1], this->Faces[3 * f + 2], this->Opposite[f] });
    if (found != before.end())
    {
      update.Face[found->second] = static_cast<Id>(f);
      update.Changed[f] = 0;
    }
  }
  // (The old surface's edge points are not this one's: their ids name other edges, or points.)
  update.Slot.assign(this->PointFragment.size(), -1);
  for (std::size_t i = 0; i < old.RealSurfacePoints; ++i)
  {
    update.Slot[old.Points[i]] = static_cast<Id>(i);
  }
  // The pieces that broke since: an old piece whose kept triangles are now in several. Its
  // largest part (most triangles) goes on as that piece: it keeps its points' pairs and adds
  // the other parts' triangles; the other parts' points search everything, as do points now
  // counted to another piece than the one their old piece goes on as (a point where two pieces
  // touch at an edge or a corner belongs to either).
  Id pieces = 0, oldPieces = 0;
  for (const Id f : this->FaceFragment)
  {
    pieces = std::max(pieces, f + 1);
  }
  std::vector<std::array<Id, 3>> parts; // old piece, new piece, triangles
  for (std::size_t f = 0; f < old.Opposite.size(); ++f)
  {
    if (update.Face[f] >= 0)
    {
      parts.push_back({ old.FaceFragment[f], this->FaceFragment[update.Face[f]], 1 });
      oldPieces = std::max(oldPieces, old.FaceFragment[f] + 1);
    }
  }
  std::sort(parts.begin(), parts.end());
  std::vector<std::array<Id, 3>> counted;
  for (const auto& part : parts)
  {
    if (!counted.empty() && counted.back()[0] == part[0] && counted.back()[1] == part[1])
    {
      ++counted.back()[2];
    }
    else
    {
      counted.push_back(part);
    }
  }
  update.BigSibling.assign(pieces, -1);
  std::vector<Id> goesOnAs(oldPieces, -1);
  for (std::size_t begin = 0, end = 0; begin < counted.size(); begin = end)
  {
    std::size_t largest = begin;
    for (end = begin + 1; end < counted.size() && counted[end][0] == counted[begin][0]; ++end)
    {
      largest = counted[end][2] > counted[largest][2] ? end : largest;
    }
    goesOnAs[counted[begin][0]] = counted[largest][1];
    for (std::size_t k = begin; k < end; ++k)
    {
      if (k != largest)
      {
        update.BigSibling[counted[k][1]] = counted[largest][1];
      }
    }
  }
  for (std::size_t i = 0; i < old.RealSurfacePoints; ++i)
  {
    const Id p = old.Points[i], was = old.PointFragment[p];
    if (was >= oldPieces || goesOnAs[was] != this->PointFragment[p])
    {
      update.Slot[p] = -1; // searches everything
    }
  }
  // The edge points of the edges both surfaces have (their lists in the edges' order) keep
  // their slots and where they were listed, as points do.
  const std::size_t edgePoints = this->EdgePointEnds.size() / 2;
  const std::size_t oldEdgePoints = old.EdgePointEnds.size() / 2;
  for (std::size_t j = 0, k = 0; j < edgePoints && k < oldEdgePoints;)
  {
    const auto now = std::tie(this->EdgePointEnds[2 * j], this->EdgePointEnds[2 * j + 1]);
    const auto then = std::tie(old.EdgePointEnds[2 * k], old.EdgePointEnds[2 * k + 1]);
    if (now != then)
    {
      ++(now < then ? j : k);
      continue;
    }
    const Id p = this->RealPoints + static_cast<Id>(j);
    const Id was = old.PointFragment[old.RealPoints + static_cast<Id>(k)];
    this->Referenced[p] = old.EdgeReferenced[k];
    std::copy(&old.EdgeReference[3 * k], &old.EdgeReference[3 * k] + 3, &this->Reference[3 * p]);
    update.Slot[p] = was < oldPieces && goesOnAs[was] == this->PointFragment[p]
      ? static_cast<Id>(old.RealSurfacePoints + k)
      : -1;
    ++j;
    ++k;
  }
  this->MarkMoved(x, far, update);
  return update;
}

// The points that moved by more than far search everything, and their triangles count as new;
// the kept points add the new triangles and those of a broken piece's smaller parts.
void SurfaceContact::MarkMoved(const std::vector<double>& x, double far, PairUpdate& update)
{
  for (const Id p : this->Points)
  {
    const V3 d = Load(x, p) - Load(this->Reference, p);
    if (this->Referenced[p] && Dot(d, d) > far * far)
    {
      this->Referenced[p] = 0;
      update.Slot[p] = -1;
    }
  }
  update.Added.assign(this->Opposite.size(), 0);
  for (std::size_t f = 0; f < this->Opposite.size(); ++f)
  {
    const Id* v = &this->Faces[3 * f];
    update.Changed[f] = update.Changed[f] ||
      !(this->Referenced[v[0]] && this->Referenced[v[1]] && this->Referenced[v[2]]);
    update.Added[f] = update.Changed[f] || update.BigSibling[this->FaceFragment[f]] >= 0;
  }
}

// The pairs to test until a point moves by more than the slack from where its pairs were
// listed. A new surface updates the pairs of the last one while no point has moved by more than
// the slack since: only the points and triangles that changed are searched, with the boxes and
// planes grown by twice that motion, so that every pair a full search would find is there.
void SurfaceContact::BuildPairs(const std::vector<double>& x)
{
  if (!(this->SmallEdge > 0.0))
  {
    return;
  }
  if (this->Listed && this->Moved(x) <= this->Slack)
  {
    return; // every triangle is still inside the boxes it was filed under
  }
  if (this->Listed)
  {
    this->KeepListing(true); // the same surface, its points moved
  }
  // (An update keeps the tracked depths it listed for: the median edge has not grown past
  // what the listings allowed for.)
  const bool update =
    this->Previous.Valid && this->IncrementalPairs && this->MedianEdge <= this->MedianCeiling;
  ++(update ? this->PairUpdates : this->PairSearches);
  PairUpdate changes;
  double grow = 0.0;
  if (update)
  {
    // The points that moved by more than half the slack are listed again; the others keep
    // their listing and may move by the slack from there.
    this->Slack = std::min(this->Slack, this->ListingSlack());
    this->MedianCeiling = std::min(this->MedianCeiling, MedianHeadroom * this->MedianEdge);
    changes = this->ComparePrevious(x, 0.5 * this->Slack);
    grow = 2.0 * (this->Slack + this->Moved(x));
  }
  else
  {
    this->Slack = this->ListingSlack();
    this->MedianCeiling = MedianHeadroom * this->MedianEdge;
    grow = 2.0 * this->Slack;
    std::fill(this->Referenced.begin(), this->Referenced.end(), 0);
  }
  for (const Id p : this->Points)
  {
    if (!this->Referenced[p])
    {
      this->Referenced[p] = 1;
      std::copy(&x[3 * p], &x[3 * p] + 3, &this->Reference[3 * p]);
    }
  }
  // A hierarchy of the triangles' grown boxes, and one of the triangles the kept points add.
  // (For the same surface the hierarchy keeps its shape; only its boxes are grown anew.)
  std::vector<BoxedFace> boxes = this->GrownBoxes(x, grow), added;
  for (const BoxedFace& b : boxes)
  {
    if (update && changes.Added[b.Face])
    {
      added.push_back(b);
    }
  }
  this->Additions.Build(std::move(added));
  if (update && this->Previous.Staying)
  {
    this->Tree.Refit(boxes);
  }
  else
  {
    this->Tree.Build(std::move(boxes));
  }
  // Each range of points lists its pairs apart; the ranges are then joined in order.
  std::vector<Id> start(1, 0), pairs;
  CollectInRanges<PairList>(
    this->ParallelFor, static_cast<Id>(this->Points.size()),
    [&](Id begin, Id end, PairList& range)
    { this->ListPairs(x, grow, changes, begin, end, range); },
    [&](const PairList& range)
    {
      const Id offset = static_cast<Id>(pairs.size());
      pairs.insert(pairs.end(), range.Faces.begin(), range.Faces.end());
      for (Id e : range.Ends)
      {
        start.push_back(offset + e);
      }
    });
  this->PairStart = std::move(start);
  this->PairFaces = std::move(pairs);
  this->Previous = Listing();
  this->Listed = true;
}

// A triangle a vertex is behind (not too deep) and over: its depth, outward normal and the
// vertex's barycentric weights on it, and whether its tet holds the vertex.
struct SurfaceContact::Candidate
{
  Id Face;
  double Depth, W[3];
  V3 Normal;
  bool Holds;
  Id Host[4]; // the tet that holds the vertex, if one does
};

// Every triangle's unit outward normal and offset (a degenerate one is never in front of a
// point), its TrackedDepth and its TriangleFrame: the planes of this pass.
void SurfaceContact::ComputePlanes(const std::vector<double>& x)
{
  this->Normals.resize(PlaneSize * this->Opposite.size());
  for (std::size_t f = 0; f < this->Opposite.size(); ++f)
  {
    const Id* v = &this->Faces[3 * f];
    const V3 a = Load(x, v[0]), b = Load(x, v[1]), cc = Load(x, v[2]);
    V3 n = Cross(b - a, cc - a);
    const double length = std::sqrt(Dot(n, n));
    n = length > 0.0 ? (1.0 / length) * n : V3{ 0, 0, 0 }; // degenerate: never behind it
    double* plane = &this->Normals[PlaneSize * f];
    plane[0] = n.X;
    plane[1] = n.Y;
    plane[2] = n.Z;
    plane[3] = length > 0.0 ? Dot(a, n) : -std::numeric_limits<double>::infinity();
    plane[4] =
      this->TrackedDepth(std::max({ Dot(b - a, b - a), Dot(cc - b, cc - b), Dot(a - cc, a - cc) }));
    static_assert(sizeof(TriangleFrame) == 13 * sizeof(double), "a frame is 13 doubles");
    const TriangleFrame frame = Frame(a, b, cc);
    std::memcpy(plane + 5, &frame, sizeof(frame));
  }
}

// The candidates of surface point i (in the order of its pairs, or of their depths once the
// corner search below has run): the pairs the last build found whose plane the point is behind
// (touching excluded) and whose nearest point is within the triangle's tracked depth.
void SurfaceContact::FindCandidates(const std::vector<double>& x, Id i, double touching,
  std::vector<Candidate>& candidates, std::vector<Id>& corners) const
{
  const Id p = this->Points[i];
  const V3 xp = Load(x, p);
  candidates.clear();
  // The listing left out the triangles of p's own tets (NearFaces): every pair is one to test.
  for (Id k = this->PairStart[i]; k < this->PairStart[i + 1]; ++k)
  {
    const Id face = this->PairFaces[k];
    const double* plane = &this->Normals[PlaneSize * face];
    const V3 n{ plane[0], plane[1], plane[2] };
    const double d = Dot(xp, n) - plane[3];
    if (!(d < -touching && -d < plane[4])) // coincident (a fresh crack) is not inside
    {
      continue;
    }
    TriangleFrame frame;
    std::memcpy(&frame, plane + 5, sizeof(frame));
    Candidate candidate;
    const double squared = ClosestOnTriangle(xp, frame, candidate.W);
    if (!(squared < plane[4] * plane[4]))
    {
      continue;
    }
    const Id* v = &this->Faces[3 * face];
    candidate.Face = face;
    candidate.Depth = std::sqrt(squared);
    // Out through the nearest point of the triangle: its normal over it, towards its nearest
    // edge or corner elsewhere (a vertex in the groove at a crack's tip).
    candidate.Normal = (1.0 / candidate.Depth) *
      (frame.A + candidate.W[1] * frame.E0 + candidate.W[2] * frame.E1 - xp);
    candidate.Holds =
      InsideWholeTet(xp, frame.A, Load(x, v[1]), Load(x, v[2]), Load(x, this->Opposite[face]));
    candidate.Host[0] = v[0];
    candidate.Host[1] = v[1];
    candidate.Host[2] = v[2];
    candidate.Host[3] = this->Opposite[face];
    candidates.push_back(candidate);
  }
  // A point may enter another piece through a tet that touches that piece's surface only at a
  // corner or an edge (a chip's apex slipping past its twin into the tets around it), which no
  // triangle has behind it: then the tets around the corner nearest to it of each candidate
  // decide.
  if (std::any_of(candidates.begin(), candidates.end(), [](const Candidate& k) { return k.Holds; }))
  {
    return;
  }
  // The shallowest candidate first (equals keep their order: an insertion sort of the few,
  // which unlike std::stable_sort allocates nothing); each corner's tets once.
  for (std::size_t i = 1; i < candidates.size(); ++i)
  {
    for (std::size_t j = i; j > 0 && candidates[j].Depth < candidates[j - 1].Depth; --j)
    {
      std::swap(candidates[j], candidates[j - 1]);
    }
  }
  corners.clear();
  for (Candidate& k : candidates)
  {
    const int nearest = static_cast<int>(std::max_element(k.W, k.W + 3) - k.W);
    const Id v = this->Faces[3 * k.Face + nearest];
    if (std::find(corners.begin(), corners.end(), v) != corners.end())
    {
      continue;
    }
    corners.push_back(v);
    for (Id j = this->StarStart[v]; j < this->StarStart[v + 1]; ++j)
    {
      const Id* t = &this->Tets[4 * this->StarTets[j]];
      if (!Skips(p, t) &&
        InsideWholeTet(xp, Load(x, t[0]), Load(x, t[1]), Load(x, t[2]), Load(x, t[3])))
      {
        k.Holds = true;
        std::copy(t, t + 4, k.Host);
        return;
      }
    }
  }
}

// The gate into a piece: the shallowest candidate of that piece whose tet holds the point (the
// first of equals), or none.
const SurfaceContact::Candidate* SurfaceContact::Gate(
  const std::vector<Candidate>& candidates, Id piece) const
{
  const Candidate* gate = nullptr;
  for (const Candidate& k : candidates)
  {
    if (k.Holds && this->FaceFragment[k.Face] == piece && (!gate || k.Depth < gate->Depth))
    {
      gate = &k;
    }
  }
  return gate;
}

// The contact of surface point i through the gate: out through the nearest point of the
// gate's piece's surface (the triangles listed for i of that piece that it is behind or on,
// within their tracked depths; the first of equals), touching ones included, so that a vertex
// beside its twin is as deep as its distance to the twin's faces, not to the far face of the
// twin's tet that holds it. Across a crack within one piece only the triangles that touch the
// tet that holds i: the nearest elsewhere may be on the vertex's own side of the crack (a glass
// vertex was pushed towards one 0.8 mm away while it sank 6 mm into the other side). In
// another piece all of them: a glass vertex flipping between two tets of a chip, one of them
// with no corner on the triangle 1.2 mm away, was 5.9 mm deep in that one and pushed out
// neither way. False if that is touching.
bool SurfaceContact::NearestOfPiece(
  const std::vector<double>& x, Id i, const Candidate& gate, double touching, Candidate& best) const
{
  const Id piece = this->FaceFragment[gate.Face];
  const V3 xp = Load(x, this->Points[i]);
  const Id* host = gate.Host;
  const auto touchesHost = [host](const Id* v)
  {
    return std::any_of(v, v + 3, [host](Id q) { return std::find(host, host + 4, q) != host + 4; });
  };
  const bool acrossCrack = piece == this->PointFragment[this->Points[i]];
  double nearest = std::numeric_limits<double>::infinity();
  for (Id k = this->PairStart[i]; k < this->PairStart[i + 1]; ++k)
  {
    const Id face = this->PairFaces[k];
    if (this->FaceFragment[face] != piece || (acrossCrack && !touchesHost(&this->Faces[3 * face])))
    {
      continue;
    }
    const double* plane = &this->Normals[PlaneSize * face];
    if (Dot(xp, V3{ plane[0], plane[1], plane[2] }) > plane[3]) // in front of it
    {
      continue;
    }
    TriangleFrame frame;
    std::memcpy(&frame, plane + 5, sizeof(frame));
    double w[3];
    const double squared = ClosestOnTriangle(xp, frame, w);
    if (squared < nearest && squared < plane[4] * plane[4]) // within its tracked depth
    {
      nearest = squared;
      best.Face = face;
      std::copy(w, w + 3, best.W);
      best.Normal = frame.A + w[1] * frame.E0 + w[2] * frame.E1 - xp;
    }
  }
  best.Depth = std::sqrt(nearest);
  if (!(best.Depth > touching))
  {
    return false;
  }
  best.Normal = (1.0 / best.Depth) * best.Normal;
  return true;
}

// Calls f(point, face, depth, unit normal out of the face's piece, barycentric weights of the
// face's point nearest the vertex) for each surface vertex inside another piece (or across a
// crack within its own): the nearest point of that piece's surface per vertex.
template <typename F>
void SurfaceContact::ForEachPenetration(const std::vector<double>& x, F&& f)
{
  if (!(this->SmallEdge > 0.0))
  {
    return;
  }
  const double touching = 1e-6 * this->SmallEdge;
  this->ComputePlanes(x);
  this->BuildPairs(x);
  // The search runs per range of points (in parallel); each range keeps its points' contacts
  // in order, and f is then called in point order: the same forces whatever the threads.
  using Hits = std::vector<std::pair<Id, Candidate>>; // point, its contact
  CollectInRanges<Hits>(
    this->ParallelFor, static_cast<Id>(this->Points.size()),
    [&](Id first, Id last, Hits& hits)
    {
      std::vector<Candidate> candidates;
      std::vector<Id> corners;
      for (Id i = first; i < last; ++i)
      {
        // Candidates: the pairs the last build found, p behind the triangle and near it; the
        // gate: one whose tet (or the tets around its corner) holds p.
        this->FindCandidates(x, i, touching, candidates, corners);
        // A contact with each piece that holds p: a chip squeezed between two pieces, held by
        // the shallower alone, was driven 9 mm into the other in 1 ms.
        for (std::size_t k = 0; k < candidates.size(); ++k)
        {
          const Id piece = this->FaceFragment[candidates[k].Face];
          const auto samePiece = [&](const Candidate& c)
          { return c.Holds && this->FaceFragment[c.Face] == piece; };
          if (!candidates[k].Holds ||
            std::any_of(candidates.begin(), candidates.begin() + k, samePiece))
          {
            continue; // not a gate, or its piece's gate was taken before
          }
          Candidate contact;
          if (this->NearestOfPiece(x, i, *this->Gate(candidates, piece), touching, contact))
          {
            hits.emplace_back(this->Points[i], contact);
          }
        }
      }
    },
    [&](const Hits& hits)
    {
      for (const auto& hit : hits)
      {
        f(hit.first, hit.second.Face, hit.second.Depth, hit.second.Normal, hit.second.W);
      }
    });
}

double SurfaceContact::DeepestPenetration(const std::vector<double>& x)
{
  double deepest = 0.0;
  this->ForEachPenetration(this->WithEdgePoints(x),
    [&](Id p, Id, double depth, const V3&, const double*)
    { deepest = p < this->RealPoints ? std::max(deepest, depth) : deepest; });
  return deepest;
}

const std::vector<double>& SurfaceContact::WithEdgePoints(const std::vector<double>& x)
{
  std::vector<double>& all = this->Extended;
  all.assign(x.begin(), x.begin() + 3 * this->RealPoints);
  const std::size_t edgePoints = this->EdgePointEnds.size() / 2;
  all.resize(3 * (this->RealPoints + edgePoints));
  for (std::size_t k = 0; k < edgePoints; ++k)
  {
    const Id a = this->EdgePointEnds[2 * k], b = this->EdgePointEnds[2 * k + 1];
    for (int i = 0; i < 3; ++i)
    {
      all[3 * (this->RealPoints + k) + i] = 0.5 * x[3 * a + i] + 0.5 * x[3 * b + i];
    }
  }
  return all;
}

namespace
{

// Neither fixed nor massless: takes a force.
bool IsMovable(const std::vector<char>& fixed, const std::vector<double>& mass, Id p)
{
  return !fixed[p] && mass[p] > 0.0;
}

// A force f at a point with weights w over some nodes accelerates that point by
// f sum w_k^2 / m_k: the inverse of the mass the contact sees there (fixed nodes: none),
// added to `inverse`.
double InverseMassAt(const std::vector<char>& fixed, const std::vector<double>& mass, const Id* ids,
  const double* w, int count, double inverse = 0.0)
{
  for (int k = 0; k < count; ++k)
  {
    inverse += IsMovable(fixed, mass, ids[k]) ? w[k] * w[k] / mass[ids[k]] : 0.0;
  }
  return inverse;
}

// The bodies' side of the contact forces: which points move, the mass a contact sees, the
// penalty force, and its spreading over the nodes (into force, 3 per point).
class ContactForces
{
public:
  ContactForces(const std::vector<double>& v, const std::vector<double>& mass,
    const std::vector<char>& fixed, const std::vector<double>& otherForce,
    const SurfaceContact::Parameters& prm, std::vector<double>& force)
    : V(v)
    , OtherForce(otherForce)
    , Mass(mass)
    , Fixed(fixed)
    , Prm(prm)
    , Force(force)
  {
  }

  bool Movable(Id p) const { return IsMovable(this->Fixed, this->Mass, p); }

  // The spring per unit of the reduced mass of the two sides keeps the explicit step's limit
  // whatever the nodes' masses.
  double InverseMass(const Id* ids, const double* w, int count) const
  {
    return InverseMassAt(this->Fixed, this->Mass, ids, w, count);
  }
  static double ReducedMass(double inverseA, double inverseB)
  {
    return inverseA + inverseB > 0.0 ? 1.0 / (inverseA + inverseB) : 0.0;
  }

  // The velocity at a point with weights w over `ids` (count of them).
  V3 Velocity(const Id* ids, const double* w, int count) const
  {
    V3 velocity{ 0, 0, 0 };
    for (int k = 0; k < count; ++k)
    {
      velocity = velocity + w[k] * Load(this->V, ids[k]);
    }
    return velocity;
  }

  // The velocity there at the step's end under the other forces alone.
  V3 VelocityAfter(const Id* ids, const double* w, int count, double dt) const
  {
    V3 velocity = this->Velocity(ids, w, count);
    for (int k = 0; k < count; ++k)
    {
      if (this->Movable(ids[k]))
      {
        velocity = velocity + (w[k] * dt / this->Mass[ids[k]]) * Load(this->OtherForce, ids[k]);
      }
    }
    return velocity;
  }

  // A force f at the point with weights w over `ids` (count of them), f's opposite on the
  // other body: the shares of fixed or massless points are dropped.
  void Spread(const Id* ids, const double* w, int count, const V3& f)
  {
    for (int k = 0; k < count; ++k)
    {
      if (this->Movable(ids[k]))
      {
        Add(this->Force, ids[k], w[k] * f);
      }
    }
  }

  // Penalty spring, damper and Coulomb friction between two bodies at one contact: mass is
  // the reduced mass there, depth > 0, n from the second body to the first, relative the
  // first's velocity minus the second's. Returns the force on the first. With a separation
  // speed, the push is at most what brings the sides' normal speed to it within the step, from
  // the normal speed (relativeAfter) that the other forces alone would give them then: a
  // piece driving a vertex into another by its own elastic force is held.
  V3 Penalty(double m, double depth, const V3& n, const V3& relative, bool damped,
    double separationSpeed = 0.0, const V3& relativeAfter = V3{ 0, 0, 0 }) const
  {
    const SurfaceContact::Parameters& prm = this->Prm;
    const double normalSpeed = Dot(relative, n);
    double push =
      m * std::max(0.0, prm.Stiffness * depth - (damped ? prm.Damping * normalSpeed : 0.0));
    if (separationSpeed > 0.0 && prm.TimeStep > 0.0)
    {
      // At least what stops the sides closing now within the step (else a piece pressed
      // against another sinks in until the spring holds its weight: an edge's tenth in the
      // glass; what the other forces add is stopped after the solve, StopClosing: their
      // explicit share over a long step, where stiff tets are solved implicitly, is far too
      // large), at most what parts them at the separation speed.
      push = std::max(push, m * std::max(0.0, -normalSpeed) / prm.TimeStep);
      push =
        std::min(push, m * std::max(0.0, separationSpeed - Dot(relativeAfter, n)) / prm.TimeStep);
    }
    V3 f = push * n;
    const V3 tangential = relative - normalSpeed * n;
    const double speed = std::sqrt(Dot(tangential, tangential));
    if (speed > 0.0 && prm.TimeStep > 0.0)
    {
      const double friction = std::min(prm.Friction * push, m * speed / prm.TimeStep);
      f = f + (-friction / speed) * tangential;
    }
    return f;
  }

  // Between pieces and across cracks: side A (a vertex, or a point of an edge: weights wa over
  // a, countA of them) at depth inside side B's piece (wb over b), n the direction A leaves it
  // along; A takes a force and B its opposite: the spring, damper and friction of a share of
  // the reduced mass (see AddForces).
  void BetweenPieces(const Id* a, const double* wa, int countA, const Id* b, const double* wb,
    int countB, double depth, const V3& n, double share)
  {
    const double m =
      share * ReducedMass(this->InverseMass(a, wa, countA), this->InverseMass(b, wb, countB));
    if (!(m > 0.0))
    {
      return;
    }
    const double dt = this->Prm.TimeStep;
    const V3 after =
      this->VelocityAfter(a, wa, countA, dt) - this->VelocityAfter(b, wb, countB, dt);
    const V3 f =
      this->Penalty(m, depth, n, this->Velocity(a, wa, countA) - this->Velocity(b, wb, countB),
        true, this->Prm.SeparationSpeed, after);
    this->Spread(a, wa, countA, f);
    this->Spread(b, wb, countB, -1.0 * f);
  }

private:
  const std::vector<double>& V;
  const std::vector<double>& OtherForce;
  const std::vector<double>& Mass;
  const std::vector<char>& Fixed;
  const SurfaceContact::Parameters& Prm;
  std::vector<double>& Force;
};

// One rigid sphere against the surface: every surface vertex inside; then the part of an
// edge or a triangle that sinks deeper than its corners (the penalty grows with the depth
// beyond the corners' own). Sums the force on the ball.
class SphereContact
{
public:
  SphereContact(const RigidSphere& ball, const std::vector<double>& x, ContactForces& forces)
    : Ball(ball)
    , Centre{ ball.Center[0], ball.Center[1], ball.Center[2] }
    , BallVelocity{ ball.Velocity[0], ball.Velocity[1], ball.Velocity[2] }
    , X(x)
    , Forces(forces)
  {
  }

  // The force on the ball so far.
  const V3& GetOnBall() const { return this->OnBall; }

  // Every surface vertex inside the ball (the first count of points; their depths are kept
  // for the corners).
  void Vertices(const std::vector<Id>& points, std::size_t count)
  {
    for (std::size_t i = 0; i < count; ++i)
    {
      const Id p = points[i];
      V3 n;
      const double depth = this->DepthAt(Load(this->X, p), n);
      if (depth > 0.0)
      {
        this->VertexDepth[p] = depth;
        const double one = 1.0;
        this->Contact(&p, &one, 1, Load(this->X, p), 0.0);
      }
    }
  }

  // Every edge (2 ids each) whose closest point to the centre sinks deeper than its corners.
  void Edges(const std::vector<Id>& edges)
  {
    const std::vector<double>& x = this->X;
    const V3& centre = this->Centre;
    for (std::size_t e = 0; e < edges.size() / 2; ++e)
    {
      const Id ids[2] = { edges[2 * e], edges[2 * e + 1] };
      if (this->Far(ids, 2))
      {
        continue;
      }
      const V3 a = Load(x, ids[0]), b = Load(x, ids[1]);
      const V3 ab = b - a;
      const double length2 = Dot(ab, ab);
      if (!(length2 > 0.0))
      {
        continue;
      }
      const double t = Dot(centre - a, ab) / length2;
      if (t <= 0.0 || t >= 1.0)
      {
        continue;
      }
      const V3 q = a + t * ab;
      V3 n;
      const double beyond = std::max(this->CornerDepth(ids[0]), this->CornerDepth(ids[1]));
      if (this->DepthAt(q, n) > beyond)
      {
        const double w[2] = { 1.0 - t, t };
        this->Contact(ids, w, 2, q, beyond);
      }
    }
  }

  // Every triangle (of faces' first count) over whose inside the centre lies, beyond the
  // deepest of its corners and edges.
  void Triangles(const std::vector<Id>& faces, std::size_t count)
  {
    const std::vector<double>& x = this->X;
    const V3& centre = this->Centre;
    for (std::size_t f = 0; f < count; ++f)
    {
      const Id* ids = &faces[3 * f];
      if (this->Far(ids, 3))
      {
        continue;
      }
      const V3 a = Load(x, ids[0]), b = Load(x, ids[1]), c = Load(x, ids[2]);
      double w[3];
      if (!Barycentric(centre, Frame(a, b, c), w) || w[0] <= 0.0 || w[1] <= 0.0 || w[2] <= 0.0)
      {
        continue;
      }
      const V3 q = w[0] * a + w[1] * b + w[2] * c;
      V3 n;
      const double depth = this->DepthAt(q, n);
      if (!(depth > 0.0))
      {
        continue;
      }
      // The deepest of its corners and of its edges' closest points.
      double beyond = std::max(
        { this->CornerDepth(ids[0]), this->CornerDepth(ids[1]), this->CornerDepth(ids[2]) });
      for (int k = 0; k < 3; ++k)
      {
        const Id p = ids[k], r = ids[(k + 1) % 3];
        const V3 pr = Load(x, r) - Load(x, p);
        const double length2 = Dot(pr, pr);
        const double t =
          length2 > 0.0 ? std::clamp(Dot(centre - Load(x, p), pr) / length2, 0.0, 1.0) : 0.0;
        V3 m;
        beyond = std::max(beyond, this->DepthAt(Load(x, p) + t * pr, m));
      }
      this->Contact(ids, w, 3, q, std::max(0.0, beyond));
    }
  }

private:
  // How deep q is inside the ball, with n the outward normal there.
  double DepthAt(const V3& q, V3& n) const
  {
    const V3 r = q - this->Centre;
    const double distance = std::sqrt(Dot(r, r));
    n = distance > 0.0 ? (1.0 / distance) * r : V3{ 0, 0, 1 };
    return this->Ball.Radius - distance;
  }

  // One contact at q with weights w over ids, `beyond` the depth already taken by corners.
  // Only the vertices' springs are damped: a node takes part in several edges and
  // triangles, and their dampers together would break the explicit step's limit.
  void Contact(const Id* ids, const double* w, int count, const V3& q, double beyond)
  {
    V3 n;
    const double depth = this->DepthAt(q, n) - beyond;
    const V3 velocity = this->Forces.Velocity(ids, w, count);
    const double m =
      ContactForces::ReducedMass(this->Forces.InverseMass(ids, w, count), 1.0 / this->Ball.Mass);
    if (!(depth > 0.0) || !(m > 0.0))
    {
      return;
    }
    const V3 f = this->Forces.Penalty(m, depth, n, velocity - this->BallVelocity, count == 1);
    this->Forces.Spread(ids, w, count, f);
    this->OnBall = this->OnBall - f;
  }

  // The depth of vertex p inside the ball (0 if outside).
  double CornerDepth(Id p) const
  {
    auto it = this->VertexDepth.find(p);
    return it == this->VertexDepth.end() ? 0.0 : it->second;
  }

  // An edge or a triangle reaches into the ball only if a corner is within the radius
  // plus its longest side (from that corner) of the centre.
  bool Far(const Id* ids, int count) const
  {
    const V3 a = Load(this->X, ids[0]);
    const V3 r = a - this->Centre;
    double side = 0.0;
    for (int k = 1; k < count; ++k)
    {
      const V3 e = Load(this->X, ids[k]) - a;
      side = std::max(side, Dot(e, e));
    }
    const double reach = this->Ball.Radius + std::sqrt(side);
    return Dot(r, r) > reach * reach;
  }

  const RigidSphere& Ball;
  const V3 Centre, BallVelocity;
  V3 OnBall{ 0, 0, 0 };
  std::unordered_map<Id, double> VertexDepth;
  const std::vector<double>& X;
  ContactForces& Forces;
};

}

void SurfaceContact::AddForces(const std::vector<double>& x, const std::vector<double>& v,
  const std::vector<double>& mass, const std::vector<char>& fixed,
  const std::vector<double>& otherForce, const std::vector<RigidSphere>& spheres,
  const Parameters& prm, std::vector<double>& force, std::vector<double>& sphereForce)
{
  ContactForces forces(v, mass, fixed, otherForce, prm, force);
  this->Hits.clear();
  // Between pieces and across cracks. Each contact's spring, and its limit on the parting
  // speed, is set for one contact, but a node may take part in several (a small piece's node
  // under the vertices of a large one, or inside several triangles), where they add up: two
  // blocks overlapping from the start then part half again faster than the limit. So a
  // contact takes the share 1 / (the largest load of its nodes, at least 1) of its reduced
  // mass: a heavy node under many light vertices holds them all at full stiffness, which
  // counting contacts alone (1 / their number) had cut, letting a sector sink into the glass's
  // frame.
  if (prm.BetweenPieces)
  {
    std::vector<Hit>& hits = this->Hits;
    this->ForEachPenetration(this->WithEdgePoints(x),
      [&](Id p, Id face, double depth, const V3& n, const double* w)
      {
        const Id* v = &this->Faces[3 * face];
        Hit h{ { p, 0, 0 }, { v[0], v[1], v[2] }, { 1.0, 0.0, 0.0 }, { w[0], w[1], w[2] }, 1, 3,
          depth, this->Normals[PlaneSize * face + 4], { n.X, n.Y, n.Z } };
        if (p >= this->RealPoints) // an edge point: on its edge's nodes by its weights
        {
          const Id k = p - this->RealPoints;
          h.A[0] = this->EdgePointEnds[2 * k];
          h.A[1] = this->EdgePointEnds[2 * k + 1];
          h.WA[0] = h.WA[1] = 0.5;
          h.CountA = 2;
          // Out across the edge: moving an edge along itself parts nothing (two ridges crossed,
          // each pushed along the other's face, slid along each other). The plane's distance
          // closes at |n across| per unit of that motion.
          V3 along = Load(x, h.A[1]) - Load(x, h.A[0]);
          along = (1.0 / std::sqrt(Dot(along, along))) * along;
          const V3 across = n - Dot(n, along) * along;
          const double sine = std::sqrt(Dot(across, across));
          if (!(sine > MinimumEdgePointSine))
          {
            return; // into the face end on: its corner's contact
          }
          h.Depth = depth / sine;
          for (int i = 0; i < 3; ++i)
          {
            h.Normal[i] = (i == 0 ? across.X : i == 1 ? across.Y : across.Z) / sine;
          }
        }
        hits.push_back(h);
      });
    // How much the contacts move each other: per node, the sum of its weights in all
    // contacts over its mass; a contact's row is its reduced mass times the sum of those over
    // its nodes, weighted as the contact weighs them (1 alone). Its share is one over that.
    std::vector<double>& load = this->NodeLoad;
    load.assign(mass.size(), 0.0);
    const auto loadSide = [&](const Id* ids, const double* w, int count)
    {
      for (int k = 0; k < count; ++k)
      {
        load[ids[k]] += forces.Movable(ids[k]) ? w[k] / mass[ids[k]] : 0.0;
      }
    };
    const auto rowOf = [&](const Id* ids, const double* w, int count, double row)
    {
      for (int k = 0; k < count; ++k)
      {
        row += w[k] * load[ids[k]];
      }
      return row;
    };
    for (const Hit& h : hits)
    {
      loadSide(h.A, h.WA, h.CountA);
      loadSide(h.B, h.WB, h.CountB);
    }
    for (const Hit& h : hits)
    {
      const double m = ContactForces::ReducedMass(
        forces.InverseMass(h.A, h.WA, h.CountA), forces.InverseMass(h.B, h.WB, h.CountB));
      const double row = rowOf(h.B, h.WB, h.CountB, rowOf(h.A, h.WA, h.CountA, 0.0));
      forces.BetweenPieces(h.A, h.WA, h.CountA, h.B, h.WB, h.CountB, h.Depth,
        V3{ h.Normal[0], h.Normal[1], h.Normal[2] }, 1.0 / std::max(1.0, m * row));
    }
  }
  // Spheres: every surface vertex inside; then the part of an edge or a triangle that sinks
  // deeper than its corners (the penalty grows with the depth beyond the corners' own).
  for (std::size_t s = 0; s < spheres.size(); ++s)
  {
    SphereContact ball(spheres[s], x, forces);
    ball.Vertices(this->Points, this->RealSurfacePoints);
    ball.Edges(this->Edges);
    ball.Triangles(this->Faces, this->Opposite.size());
    const V3& onBall = ball.GetOnBall();
    for (int i = 0; i < 3; ++i)
    {
      sphereForce[3 * s + i] += i == 0 ? onBall.X : i == 1 ? onBall.Y : onBall.Z;
    }
  }
}

double SurfaceContact::Approach(const Hit& h, const std::vector<double>& u) const
{
  V3 a{ 0, 0, 0 }, b{ 0, 0, 0 };
  for (int k = 0; k < h.CountA; ++k)
  {
    a = a + h.WA[k] * Load(u, h.A[k]);
  }
  for (int k = 0; k < h.CountB; ++k)
  {
    b = b + h.WB[k] * Load(u, h.B[k]);
  }
  return Dot(b - a, V3{ h.Normal[0], h.Normal[1], h.Normal[2] });
}

void SurfaceContact::Part(const Hit& h, double amount, std::vector<double>& u,
  const std::vector<double>& mass, const std::vector<char>& fixed) const
{
  const double inverse = InverseMassAt(
    fixed, mass, h.B, h.WB, h.CountB, InverseMassAt(fixed, mass, h.A, h.WA, h.CountA));
  if (!(inverse > 0.0))
  {
    return;
  }
  const V3 n{ h.Normal[0], h.Normal[1], h.Normal[2] };
  const double impulse = amount / inverse; // on side A, along n
  const auto spread = [&](const Id* ids, const double* w, int count, double on)
  {
    for (int k = 0; k < count; ++k)
    {
      if (IsMovable(fixed, mass, ids[k]))
      {
        Add(u, ids[k], (on * w[k] / mass[ids[k]]) * n);
      }
    }
  };
  spread(h.A, h.WA, h.CountA, impulse);
  spread(h.B, h.WB, h.CountB, -impulse);
}

void SurfaceContact::StopClosing(
  std::vector<double>& v, const std::vector<double>& mass, const std::vector<char>& fixed) const
{
  // Passes over the contacts (Gauss-Seidel) until none closes: one pass left a chip wedged
  // between two pieces closing at a third of its speed, each contact's stop undone by the
  // next sharing its nodes.
  for (int pass = 0; pass < MaximumStopPasses; ++pass)
  {
    bool stopped = false;
    for (const Hit& h : this->Hits)
    {
      const double closing = this->Approach(h, v);
      if (closing > StopTolerance)
      {
        this->Part(h, closing, v, mass, fixed);
        stopped = true;
      }
    }
    if (!stopped)
    {
      return;
    }
  }
}

void SurfaceContact::PushOut(std::vector<double>& x, const std::vector<double>& v,
  const std::vector<double>& mass, const std::vector<char>& fixed, double separationSpeed,
  double dt)
{
  std::vector<double>& start = this->StartApproach; // each contact's, before this pass moved x
  start.resize(this->Hits.size());
  for (std::size_t k = 0; k < this->Hits.size(); ++k)
  {
    start[k] = this->Approach(this->Hits[k], x);
  }
  for (std::size_t k = 0; k < this->Hits.size(); ++k)
  {
    const Hit& h = this->Hits[k];
    const double tracked = h.Tracked;
    const double approach = this->Approach(h, x);
    const double excess = approach - PushOutFrom * tracked;
    // What the sides' own parting speed leaves of the separation speed (more threw two
    // overlapping blocks apart at 3.9 m/s: a moved surface springs back), less what the moves
    // of the contacts before parted them in this pass (a vertex's and its edges' points, each
    // parting the same nodes by the whole, threw them apart at 2.3 m/s).
    const double parted = start[k] - approach;
    const double topUp = dt * (separationSpeed + this->Approach(h, v)) - parted;
    const double move = std::min({ excess, topUp, PushOutPerStep * tracked });
    if (move > 0.0)
    {
      this->Part(h, move, x, mass, fixed);
    }
  }
}

}
