#include "SurfaceContact.h"

#include "FractureSimulation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fracture
{
using Id = SurfaceContact::Id;

namespace
{
// Penetrations are tracked up to this fraction of the triangle's longest edge.
constexpr double MaxDepthFraction = 0.3;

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

// Barycentric weights of the projection of q onto triangle (a, b, c); false for a
// degenerate triangle.
bool Barycentric(const V3& q, const V3& a, const V3& b, const V3& c, double w[3])
{
  const V3 e0 = b - a, e1 = c - a, r = q - a;
  const double d00 = Dot(e0, e0), d01 = Dot(e0, e1), d11 = Dot(e1, e1);
  const double d20 = Dot(r, e0), d21 = Dot(r, e1);
  const double det = d00 * d11 - d01 * d01;
  if (!(det > 0.0))
  {
    return false;
  }
  w[1] = (d11 * d20 - d01 * d21) / det;
  w[2] = (d00 * d21 - d01 * d20) / det;
  w[0] = 1.0 - w[1] - w[2];
  return true;
}

std::int64_t CellKey(long i, long j, long k)
{
  const std::int64_t offset = 1 << 20, mask = (1 << 21) - 1;
  return ((i + offset) & mask) | (((j + offset) & mask) << 21) | (((k + offset) & mask) << 42);
}
}

void SurfaceContact::SetSurface(std::vector<Id> faces, std::vector<Id> opposite,
  std::vector<Id> faceFragment, std::vector<char> isCrack, std::vector<Id> pointFragment,
  const std::vector<Id>& canonical, const std::vector<double>& x)
{
  this->IsCrack = std::move(isCrack);
  this->Faces = std::move(faces);
  this->Opposite = std::move(opposite);
  this->FaceFragment = std::move(faceFragment);
  this->PointFragment = std::move(pointFragment);
  this->Canonical = canonical;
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
  // The median edge, not the mean: cracks refine the surface locally, and a cell sized by
  // the coarse outer faces would hold hundreds of the crack's small ones.
  this->MedianEdge = this->SmallEdge = 0.0;
  if (!lengths.empty())
  {
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    this->MedianEdge = lengths[lengths.size() / 2];
    // The finest grid level and the slack: the tenth percentile, the crack's small faces.
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 10, lengths.end());
    this->SmallEdge = lengths[lengths.size() / 10];
  }
  this->GridStale = true;
}

void SurfaceContact::BuildGrid(const std::vector<double>& x)
{
  const double slack = 0.1 * this->SmallEdge;
  if (!(this->SmallEdge > 0.0))
  {
    return;
  }
  if (!this->GridStale)
  {
    double moved = 0.0;
    for (std::size_t i = 0; i < this->Points.size(); ++i)
    {
      const V3 d = Load(x, this->Points[i]) - Load(this->GridPositions, static_cast<Id>(i));
      moved = std::max(moved, Dot(d, d));
    }
    if (moved <= slack * slack)
    {
      return; // every triangle is still inside the boxes it was filed under
    }
  }
  this->GridStale = false;
  this->GridPositions.resize(3 * this->Points.size());
  for (std::size_t i = 0; i < this->Points.size(); ++i)
  {
    std::copy(&x[3 * this->Points[i]], &x[3 * this->Points[i]] + 3, &this->GridPositions[3 * i]);
  }
  // One grid per size class: a triangle goes to the level whose cells are at least as large
  // as its box, so it lands in at most 8 cells and small crack faces do not crowd the cells
  // of large outer ones.
  this->Levels.clear();
  for (std::size_t f = 0; f < this->Opposite.size(); ++f)
  {
    double lo[3], hi[3];
    for (int i = 0; i < 3; ++i)
    {
      lo[i] = std::numeric_limits<double>::infinity();
      hi[i] = -lo[i];
    }
    double longest = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const V3 e = Load(x, this->Faces[3 * f + k]) - Load(x, this->Faces[3 * f + (k + 1) % 3]);
      longest = std::max(longest, Dot(e, e));
    }
    // A point and a triangle may each move by the slack before the next build.
    const double margin = MaxDepthFraction * std::sqrt(longest) + 2.0 * slack;
    for (int k = 0; k < 3; ++k)
    {
      for (int i = 0; i < 3; ++i)
      {
        const double c = x[3 * this->Faces[3 * f + k] + i];
        lo[i] = std::min(lo[i], c - margin);
        hi[i] = std::max(hi[i], c + margin);
      }
    }
    const double extent = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] });
    const std::size_t level =
      static_cast<std::size_t>(std::max(0.0, std::ceil(std::log2(extent / this->SmallEdge))));
    if (this->Levels.size() <= level)
    {
      this->Levels.resize(level + 1);
    }
    const double h = this->SmallEdge * std::ldexp(1.0, static_cast<int>(level));
    GridEntry entry{ {}, {}, static_cast<Id>(f), this->FaceFragment[f], this->IsCrack[f] != 0 };
    for (int i = 0; i < 3; ++i)
    {
      constexpr float inf = std::numeric_limits<float>::infinity();
      entry.Lo[i] = std::nextafter(static_cast<float>(lo[i]), -inf);
      entry.Hi[i] = std::nextafter(static_cast<float>(hi[i]), inf);
    }
    for (long i = std::lround(std::floor(lo[0] / h)); i <= std::lround(std::floor(hi[0] / h)); ++i)
    {
      for (long j = std::lround(std::floor(lo[1] / h)); j <= std::lround(std::floor(hi[1] / h)); ++j)
      {
        for (long k = std::lround(std::floor(lo[2] / h)); k <= std::lround(std::floor(hi[2] / h)); ++k)
        {
          this->Levels[level][CellKey(i, j, k)].push_back(entry);
        }
      }
    }
  }
  // A cell holding only one piece's outer surface has nothing for that piece's vertices:
  // mark it by a leading entry holding the piece's id (or -1: mixed, or crack faces in it).
  for (auto& grid : this->Levels)
  {
    for (auto& [key, entries] : grid)
    {
      Id only = entries[0].Fragment;
      for (const GridEntry& e : entries)
      {
        if (e.Fragment != only || e.Crack)
        {
          only = -1;
          break;
        }
      }
      entries.insert(entries.begin(), GridEntry{ {}, {}, -1, only, false });
    }
  }
  // The pairs to test until the next build: per surface point, the triangles of its cells at
  // every level that are not its own piece's outer surface nor hold its canonical point, and
  // whose plane it is near (it and they may move by the slack meanwhile).
  this->PairStart.assign(1, 0);
  this->PairFaces.clear();
  for (Id p : this->Points)
  {
    const V3 xp = Load(x, p);
    const Id own = this->PointFragment[p], c = this->Canonical[p];
    for (std::size_t level = 0; level < this->Levels.size(); ++level)
    {
      const double cellSize = this->SmallEdge * std::ldexp(1.0, static_cast<int>(level));
      auto cell = this->Levels[level].find(CellKey(std::lround(std::floor(xp.X / cellSize)),
        std::lround(std::floor(xp.Y / cellSize)), std::lround(std::floor(xp.Z / cellSize))));
      if (cell == this->Levels[level].end() || cell->second[0].Fragment == own)
      {
        continue; // nothing here, or only its own piece's outer surface around
      }
      for (auto it = cell->second.begin() + 1; it != cell->second.end(); ++it)
      {
        if (it->Fragment == own && !it->Crack)
        {
          continue;
        }
        // Within the triangle's grown box (the cell is up to twice as large), and near its
        // plane; not one of its own tets.
        if (xp.X < it->Lo[0] || xp.Y < it->Lo[1] || xp.Z < it->Lo[2] || xp.X > it->Hi[0] ||
          xp.Y > it->Hi[1] || xp.Z > it->Hi[2])
        {
          continue;
        }
        const double* plane = &this->Normals[5 * it->Face];
        const double d = Dot(xp, V3{ plane[0], plane[1], plane[2] }) - plane[3];
        if (!(d < 2.0 * slack && -d < plane[4] + 2.0 * slack))
        {
          continue;
        }
        const Id* v = &this->Faces[3 * it->Face];
        if (this->Canonical[v[0]] != c && this->Canonical[v[1]] != c &&
          this->Canonical[v[2]] != c && this->Canonical[this->Opposite[it->Face]] != c)
        {
          this->PairFaces.push_back(it->Face);
        }
      }
    }
    this->PairStart.push_back(static_cast<Id>(this->PairFaces.size()));
  }
  this->Levels.clear(); // rebuilt with the pairs
}

// Calls f(point, face, depth, unit outward normal of the face, barycentric weights) for each
// surface vertex inside another piece's surface triangle (behind it by less than
// MaxDepthFraction of the triangle's longest edge, its projection inside the triangle): the
// nearest such triangle per vertex.
template <typename F>
void SurfaceContact::ForEachPenetration(const std::vector<double>& x, F&& f)
{
  if (!(this->SmallEdge > 0.0))
  {
    return;
  }
  const double touching = 1e-6 * this->SmallEdge;
  this->Normals.resize(5 * this->Opposite.size());
  for (std::size_t f = 0; f < this->Opposite.size(); ++f)
  {
    const Id* v = &this->Faces[3 * f];
    const V3 a = Load(x, v[0]), b = Load(x, v[1]), cc = Load(x, v[2]);
    V3 n = Cross(b - a, cc - a);
    const double length = std::sqrt(Dot(n, n));
    n = length > 0.0 ? (1.0 / length) * n : V3{ 0, 0, 0 }; // degenerate: never behind it
    double* plane = &this->Normals[5 * f];
    plane[0] = n.X;
    plane[1] = n.Y;
    plane[2] = n.Z;
    plane[3] = length > 0.0 ? Dot(a, n) : -std::numeric_limits<double>::infinity();
    plane[4] = MaxDepthFraction *
      std::sqrt(std::max({ Dot(b - a, b - a), Dot(cc - b, cc - b), Dot(a - cc, a - cc) }));
  }
  this->BuildGrid(x);
  struct Candidate
  {
    Id Face;
    double Depth, W[3];
    V3 Normal;
    bool Holds;
  };
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < this->Points.size(); ++i)
  {
    const Id p = this->Points[i];
    const V3 xp = Load(x, p);
    const Id c = this->Canonical[p];
    candidates.clear();
    // Candidates: the pairs the grid found, p behind (not too deep) and over the triangle;
    // the gate: one whose tet holds p.
    for (Id k = this->PairStart[i]; k < this->PairStart[i + 1]; ++k)
    {
      const Id face = this->PairFaces[k];
      const double* plane = &this->Normals[5 * face];
      const V3 n{ plane[0], plane[1], plane[2] };
      const double d = Dot(xp, n) - plane[3];
      if (!(d < -touching && -d < plane[4])) // coincident (a fresh crack) is not inside
      {
        continue;
      }
    const Id* v = &this->Faces[3 * face];
    const Id o = this->Opposite[face];
    if (this->Canonical[v[0]] == c || this->Canonical[v[1]] == c || this->Canonical[v[2]] == c ||
      this->Canonical[o] == c)
    {
      continue; // one of its own tets, or the tet of its other side across a crack
    }
    const V3 a = Load(x, v[0]), b = Load(x, v[1]), cc = Load(x, v[2]);
    Candidate candidate;
    // Over the triangle, its edges included (a vertex may meet one exactly).
    const double edge = -1e-3; // in barycentric units: a vertex at a (bent) edge meets both sides
    if (!Barycentric(xp, a, b, cc, candidate.W) || candidate.W[0] < edge || candidate.W[1] < edge || candidate.W[2] < edge)
    {
      continue;
    }
    double sum = 0.0;
    for (double& w : candidate.W)
    {
      sum += (w = std::max(w, 0.0));
    }
    for (double& w : candidate.W)
    {
      w /= sum; // weights of one, so that the two sides' forces cancel exactly
    }
    // Inside the tet behind the face: on the inner side of its three other faces too.
    const V3 to = Load(x, o);
    const V3 corners[3] = { a, b, cc };
    bool inside = true;
    for (int k = 0; k < 3 && inside; ++k)
    {
      const V3& e0 = corners[k];
      const V3& e1 = corners[(k + 1) % 3];
      const V3 side = Cross(e1 - e0, to - e0); // a face (e0, e1, o)
      const V3& other = corners[(k + 2) % 3];
      const double scale = std::sqrt(Dot(side, side));
      inside = Dot(side, other - e0) >= 0.0 ? Dot(side, xp - e0) >= -1e-9 * this->SmallEdge * scale
                                            : Dot(side, xp - e0) <= 1e-9 * this->SmallEdge * scale;
    }
    candidate.Face = face;
    candidate.Depth = -d;
    candidate.Normal = n;
    candidate.Holds = inside;
    candidates.push_back(candidate);
    }
    const Candidate* gate = nullptr;
    for (const Candidate& k : candidates)
    {
      if (k.Holds && (!gate || k.Depth < gate->Depth))
      {
        gate = &k;
      }
    }
    if (!gate)
    {
      continue;
    }
    const Id piece = this->FaceFragment[gate->Face];
    const Candidate* best = gate;
    if (piece != this->PointFragment[p])
    {
      for (const Candidate& k : candidates) // out through that piece's nearest triangle
      {
        if (this->FaceFragment[k.Face] == piece && k.Depth < best->Depth)
        {
          best = &k;
        }
      }
    }
    f(p, best->Face, best->Depth, best->Normal, best->W);
  }
}

double SurfaceContact::DeepestPenetration(const std::vector<double>& x)
{
  double deepest = 0.0;
  this->ForEachPenetration(x, [&](Id, Id, double depth, const V3&, const double*) {
    deepest = std::max(deepest, depth);
  });
  return deepest;
}

void SurfaceContact::AddForces(const std::vector<double>& x, const std::vector<double>& v,
  const std::vector<double>& mass, const std::vector<char>& fixed,
  const std::vector<RigidSphere>& spheres, const Parameters& prm, std::vector<double>& force,
  std::vector<double>& sphereForce)
{
  auto movable = [&](Id p) { return !fixed[p] && mass[p] > 0.0; };
  // A force f at a point with weights w over some nodes accelerates that point by
  // f sum w_k^2 / m_k: the inverse of the mass the contact sees there (fixed nodes: none).
  // The spring per unit of the reduced mass of the two sides then keeps the explicit step's
  // limit whatever the nodes' masses.
  auto InverseMass = [&](const Id* ids, const double* w, int count) {
    double inverse = 0.0;
    for (int k = 0; k < count; ++k)
    {
      inverse += movable(ids[k]) ? w[k] * w[k] / mass[ids[k]] : 0.0;
    }
    return inverse;
  };
  auto ReducedMass = [](double inverseA, double inverseB) {
    return inverseA + inverseB > 0.0 ? 1.0 / (inverseA + inverseB) : 0.0;
  };
  // A force f at the point with weights w over `ids` (count of them), f's opposite on the
  // other body: the shares of fixed or massless points are dropped.
  auto spread = [&](const Id* ids, const double* w, int count, const V3& f) {
    for (int k = 0; k < count; ++k)
    {
      if (movable(ids[k]))
      {
        Add(force, ids[k], w[k] * f);
      }
    }
  };
  // Penalty spring, damper and Coulomb friction between two bodies at one contact: mass is
  // the reduced mass there, depth > 0, n from the second body to the first, relative the
  // first's velocity minus the second's. Returns the force on the first.
  auto penalty = [&](double m, double depth, const V3& n, const V3& relative, bool damped) {
    const double normalSpeed = Dot(relative, n);
    const double push =
      m * std::max(0.0, prm.Stiffness * depth - (damped ? prm.Damping * normalSpeed : 0.0));
    V3 f = push * n;
    const V3 tangential = relative - normalSpeed * n;
    const double speed = std::sqrt(Dot(tangential, tangential));
    if (speed > 0.0 && prm.TimeStep > 0.0)
    {
      const double friction = std::min(prm.Friction * push, m * speed / prm.TimeStep);
      f = f + (-friction / speed) * tangential;
    }
    return f;
  };

  // Between pieces and across cracks.
  auto betweenPieces = [&](Id p, Id face, double depth, const V3& n, const double* w) {
    const Id* ids = &this->Faces[3 * face];
    V3 faceVelocity{ 0, 0, 0 };
    for (int k = 0; k < 3; ++k)
    {
      faceVelocity = faceVelocity + w[k] * Load(v, ids[k]);
    }
    const double one = 1.0;
    const double m = ReducedMass(InverseMass(&p, &one, 1), InverseMass(ids, w, 3));
    if (!(m > 0.0))
    {
      return;
    }
    const V3 f = penalty(m, depth, n, Load(v, p) - faceVelocity, true);
    if (movable(p))
    {
      Add(force, p, f);
    }
    spread(ids, w, 3, -1.0 * f);
  };
  if (prm.BetweenPieces)
  {
    this->ForEachPenetration(x, betweenPieces);
  }

  // Spheres: every surface vertex inside; then the part of an edge or a triangle that sinks
  // deeper than its corners (the penalty grows with the depth beyond the corners' own).
  for (std::size_t s = 0; s < spheres.size(); ++s)
  {
    const RigidSphere& ball = spheres[s];
    const V3 centre{ ball.Center[0], ball.Center[1], ball.Center[2] };
    const V3 ballVelocity{ ball.Velocity[0], ball.Velocity[1], ball.Velocity[2] };
    V3 onBall{ 0, 0, 0 };
    auto depthAt = [&](const V3& q, V3& n) {
      const V3 r = q - centre;
      const double distance = std::sqrt(Dot(r, r));
      n = distance > 0.0 ? (1.0 / distance) * r : V3{ 0, 0, 1 };
      return ball.Radius - distance;
    };
    // One contact at q with weights w over ids, `beyond` the depth already taken by corners.
    // Only the vertices' springs are damped: a node takes part in several edges and
    // triangles, and their dampers together would break the explicit step's limit.
    auto contact = [&](const Id* ids, const double* w, int count, const V3& q, double beyond) {
      V3 n;
      const double depth = depthAt(q, n) - beyond;
      V3 velocity{ 0, 0, 0 };
      for (int k = 0; k < count; ++k)
      {
        velocity = velocity + w[k] * Load(v, ids[k]);
      }
      const double m = ReducedMass(InverseMass(ids, w, count), 1.0 / ball.Mass);
      if (!(depth > 0.0) || !(m > 0.0))
      {
        return;
      }
      const V3 f = penalty(m, depth, n, velocity - ballVelocity, count == 1);
      spread(ids, w, count, f);
      onBall = onBall - f;
      };
    std::unordered_map<Id, double> vertexDepth;
    for (Id p : this->Points)
    {
      V3 n;
      const double depth = depthAt(Load(x, p), n);
      if (depth > 0.0)
      {
        vertexDepth[p] = depth;
        const double one = 1.0;
        contact(&p, &one, 1, Load(x, p), 0.0);
      }
    }
    auto cornerDepth = [&](Id p) {
      auto it = vertexDepth.find(p);
      return it == vertexDepth.end() ? 0.0 : it->second;
    };
    // An edge or a triangle reaches into the ball only if a corner is within the radius
    // plus its longest side (from that corner) of the centre.
    auto far = [&](const Id* ids, int count) {
      const V3 a = Load(x, ids[0]);
      const V3 r = a - centre;
      double side = 0.0;
      for (int k = 1; k < count; ++k)
      {
        const V3 e = Load(x, ids[k]) - a;
        side = std::max(side, Dot(e, e));
      }
      const double reach = ball.Radius + std::sqrt(side);
      return Dot(r, r) > reach * reach;
    };
    for (std::size_t e = 0; e < this->Edges.size() / 2; ++e)
    {
      const Id ids[2] = { this->Edges[2 * e], this->Edges[2 * e + 1] };
      if (far(ids, 2))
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
      const double beyond = std::max(cornerDepth(ids[0]), cornerDepth(ids[1]));
      if (depthAt(q, n) > beyond)
      {
        const double w[2] = { 1.0 - t, t };
        contact(ids, w, 2, q, beyond);
      }
    }
    for (std::size_t f = 0; f < this->Opposite.size(); ++f)
    {
      const Id* ids = &this->Faces[3 * f];
      if (far(ids, 3))
      {
        continue;
      }
      const V3 a = Load(x, ids[0]), b = Load(x, ids[1]), c = Load(x, ids[2]);
      double w[3];
      if (!Barycentric(centre, a, b, c, w) || w[0] <= 0.0 || w[1] <= 0.0 || w[2] <= 0.0)
      {
        continue;
      }
      const V3 q = w[0] * a + w[1] * b + w[2] * c;
      V3 n;
      const double depth = depthAt(q, n);
      if (!(depth > 0.0))
      {
        continue;
      }
      // The deepest of its corners and of its edges' closest points.
      double beyond = std::max({ cornerDepth(ids[0]), cornerDepth(ids[1]), cornerDepth(ids[2]) });
      for (int k = 0; k < 3; ++k)
      {
        const Id p = ids[k], r = ids[(k + 1) % 3];
        const V3 pr = Load(x, r) - Load(x, p);
        const double length2 = Dot(pr, pr);
        const double t = length2 > 0.0 ? std::clamp(Dot(centre - Load(x, p), pr) / length2, 0.0, 1.0) : 0.0;
        V3 m;
        beyond = std::max(beyond, depthAt(Load(x, p) + t * pr, m));
      }
      contact(ids, w, 3, q, std::max(0.0, beyond));
    }
    for (int i = 0; i < 3; ++i)
    {
      sphereForce[3 * s + i] += i == 0 ? onBall.X : i == 1 ? onBall.Y : onBall.Z;
    }
  }
}

}
