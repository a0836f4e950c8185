// Surface contact of FractureSimulation against what must hold without it: two blocks thrown
// into each other stop at each other's surface (no vertex deeper than 10 % of an edge) and
// conserve momentum exactly; a small ball dropped onto the middle of one large face, between
// its vertices, bounces off it instead of sinking in; the contact search in ranges, run in any
// order (as threads do), gives the same bits as one loop; a vertex of one piece inside
// another is found whichever piece's triangles come first, and once a piece breaks, by its
// parts, and also where it entered through a tet with no face on the surface; pairs updated
// after splits give the same bits as pairs searched whole; blocks that overlap from the start
// part no faster than the contact's separation speed; heavily damped blocks stay as shallow as
// undamped ones; a vertex meets its twin's tets, as deep as its distance to the twin's faces;
// a heavy node holds many light vertices as it holds one; a closing contact is stopped; a
// vertex inside another piece is as deep as its distance to that piece's surface; two ridges
// through each other with every corner outside are pushed apart as deep as they crossed, and
// tets thrown ridge against ridge stop at each other.
#include "FractureSimulation.h"
#include "KernelTest.h"
#include "KuhnBox.h"
#include "SurfaceContact.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <vector>

using fracture::FractureSimulation;
using fracture::SimulationSettings;
using Id = FractureSimulation::Id;

namespace
{
SimulationSettings Stiff()
{
  SimulationSettings s;
  s.Material = fracture::MaterialFromYoungPoisson(1e7, 0.25);
  s.Density = 1000.0;
  s.Gravity[2] = 0.0;
  return s;
}

// A ball centred at (x, y, z) falling at speed.
fracture::RigidSphere FallingBall(
  double x, double y, double z, double radius, double mass, double speed)
{
  fracture::RigidSphere ball;
  ball.Center[0] = x;
  ball.Center[1] = y;
  ball.Center[2] = z;
  ball.Velocity[2] = -speed;
  ball.Radius = radius;
  ball.Mass = mass;
  return ball;
}

// Steps sim to the time end: the deepest penetration of a step, in median surface edges.
double DeepestUntil(FractureSimulation& sim, double end)
{
  double deepest = 0.0;
  while (sim.GetTime() < end)
  {
    FRACTURE_CHECK(sim.Step().empty());
    deepest = std::max(deepest, sim.GetDeepestPenetration());
  }
  return deepest;
}

// Two copies of a box side by side along x (the second moved by offset), closing at speed
// each: points, tets and velocities.
struct TwoBlocks
{
  std::vector<double> Points, Velocity;
  std::vector<Id> Tets;
  Id PerBlock = 0;

  TwoBlocks(const fracture_test::KuhnBox& box, const double offset[3], double speed)
    : Points(box.Points)
    , Tets(box.Tets)
    , PerBlock(static_cast<Id>(box.Points.size() / 3))
  {
    const Id n = this->PerBlock;
    for (Id p = 0; p < n; ++p)
    {
      for (int i = 0; i < 3; ++i)
      {
        this->Points.push_back(box.Points[3 * p + i] + offset[i]);
      }
    }
    for (Id id : box.Tets)
    {
      this->Tets.push_back(id + n);
    }
    this->Velocity.assign(this->Points.size(), 0.0);
    for (Id p = 0; p < 2 * n; ++p)
    {
      this->Velocity[3 * p] = p < n ? speed : -speed;
    }
  }
};

void TestBlocksCollide()
{
  // Two 4 cm cubes side by side along x, 1 mm apart and shifted by a third of a cell (so that
  // vertices meet faces), closing at 2 m/s each.
  const fracture_test::KuhnBox box(2, 2, 2, 0.02);
  const double offset[3] = { 0.041, 0.007, 0.007 };
  const TwoBlocks blocks(box, offset, 2.0);
  const Id n = blocks.PerBlock;
  for (const bool contact : { false, true })
  {
    SimulationSettings s = Stiff();
    s.FragmentContact = contact;
    FractureSimulation sim(blocks.Points, blocks.Tets, s);
    sim.SetVelocities(blocks.Velocity);
    const double deepest = DeepestUntil(sim, 0.01);
    double momentum[3];
    sim.ComputeMomentum(momentum);
    double leftSpeed = 0.0;
    for (Id p = 0; p < n; ++p)
    {
      leftSpeed += sim.GetVelocities()[3 * p] / n;
    }
    std::cout << "blocks, contact " << contact << ": deepest " << deepest
              << " edges, left block's mean x speed " << leftSpeed << " m/s" << std::endl;
    if (contact)
    {
      FRACTURE_CHECK(deepest < 0.1);
      FRACTURE_CHECK(leftSpeed < 0.0); // they bounced
      const double scale = sim.GetTotalMass() * 2.0;
      FRACTURE_CHECK(std::abs(momentum[0]) < 1e-12 * scale);
      FRACTURE_CHECK(std::abs(momentum[1]) < 1e-12 * scale);
      FRACTURE_CHECK(std::abs(momentum[2]) < 1e-12 * scale);
    }
    else
    {
      FRACTURE_CHECK(leftSpeed > 1.5); // without contact they pass through each other
    }
  }
}

// Heavily damped blocks (the implicit damping solve) closing at 2 m/s each: the solve spreads a
// contact's push over the vertex's block, which would carry the vertex on into the other;
// the velocities are stopped again after the solve, so they stay as shallow as undamped ones.
void TestDampedBlocksStayOut()
{
  const fracture_test::KuhnBox box(2, 2, 2, 0.02);
  const double offset[3] = { 0.041, 0.007, 0.007 };
  const TwoBlocks blocks(box, offset, 2.0);
  SimulationSettings s = Stiff();
  s.Material.Phi = 10000.0;
  s.Material.Psi = 20000.0;
  FractureSimulation sim(blocks.Points, blocks.Tets, s);
  sim.SetVelocities(blocks.Velocity);
  const double deepest = DeepestUntil(sim, 0.01);
  std::cout << "damped blocks: deepest " << deepest << " edges" << std::endl;
  FRACTURE_CHECK(deepest > 0.0 && deepest < 0.01);
}

void TestDeepOverlapPartsGently()
{
  // Two 4 cm cubes at rest, overlapping by 3 mm (15 % of an edge) from the start, as a split
  // or a separation can leave two pieces: the contact parts them no faster than
  // ContactSeparationSpeed (the stiff spring alone throws them apart several times faster,
  // with energy from nowhere).
  const fracture_test::KuhnBox box(2, 2, 2, 0.02);
  const double offset[3] = { 0.037, 0.007, 0.007 };
  const TwoBlocks blocks(box, offset, 0.0);
  const Id n = blocks.PerBlock;
  double parting[2] = { 0.0, 0.0 };
  for (const double limit : { 1.0, 0.0 })
  {
    SimulationSettings s = Stiff();
    s.ContactSeparationSpeed = limit;
    FractureSimulation sim(blocks.Points, blocks.Tets, s);
    while (sim.GetTime() < 0.005)
    {
      FRACTURE_CHECK(sim.Step().empty());
    }
    double speed = 0.0; // the right block's mean x speed minus the left's
    for (Id p = 0; p < 2 * n; ++p)
    {
      speed += (p < n ? -1.0 : 1.0) * sim.GetVelocities()[3 * p] / n;
    }
    parting[limit > 0.0 ? 0 : 1] = speed;
    std::cout << "overlapping blocks, separation limit " << limit << " m/s: parting at " << speed
              << " m/s, kinetic energy " << sim.ComputeEnergies().Kinetic << " J" << std::endl;
  }
  // The limit holds at the contacts; the blocks' mean speeds also carry their own spring-back
  // (compressed by the push, which the limit lets hold what that compression drives into the
  // contact), hence the margin (1.61 m/s; 7.4 without the limit).
  FRACTURE_CHECK(parting[0] > 0.1 && parting[0] < 2.0);
  FRACTURE_CHECK(parting[1] > 4.0 * parting[0]);
}

void TestBallRestsOnTheGround()
{
  // A 5 cm ball dropped from 10 cm beside a clamped tet lands on the ground and stays on it
  // (it once fell through: the ground held only the body's nodes).
  const std::vector<double> points = { 1, 0, 0, 1.1, 0, 0, 1, 0.1, 0, 1, 0, 0.1 };
  const std::vector<Id> tets = { 0, 1, 2, 3 };
  SimulationSettings s = Stiff();
  s.Gravity[2] = -9.81;
  s.Ground = true;
  s.Spheres.push_back(FallingBall(0.0, 0.0, 0.15, 0.05, 1.0, 0.0));
  FractureSimulation sim(points, tets, s);
  sim.SetFixed({ 1, 1, 1, 1 });
  double lowest = 1.0;
  while (sim.GetTime() < 0.5)
  {
    FRACTURE_CHECK(sim.Step().empty());
    lowest = std::min(lowest, sim.GetSpheres()[0].Center[2]);
  }
  const double g = -s.Gravity[2], k = sim.GetContactStiffness();
  std::cout << "ball on the ground: lowest centre " << lowest << " m, at rest "
            << sim.GetSpheres()[0].Center[2] << " m (static " << 0.05 - g / k << " m), speed "
            << sim.GetSpheres()[0].Velocity[2] << " m/s" << std::endl;
  FRACTURE_CHECK(lowest > 0.9 * 0.05);
  FRACTURE_CHECK(std::abs(sim.GetSpheres()[0].Center[2] - (0.05 - g / k)) < 1e-3 * 0.05);
  FRACTURE_CHECK(std::abs(sim.GetSpheres()[0].Velocity[2]) < 1e-3);
}

void TestBallBetweenVertices()
{
  // One flat tet with a 1 m wide top face at z = 0.1, clamped; a 5 cm ball falls onto the
  // middle of that face, far from its vertices.
  const std::vector<double> points = { -0.5, -0.5, 0.1, 0.7, -0.4, 0.1, -0.4, 0.7, 0.1, 0.0, 0.0,
    -0.2 };
  const std::vector<Id> tets = { 0, 2, 1, 3 };
  SimulationSettings s = Stiff();
  const fracture::RigidSphere ball = FallingBall(0.02, 0.01, 0.1 + 0.05 + 0.001, 0.05, 0.1, 1.0);
  s.Spheres.push_back(ball);
  s.SphereGravity = false;
  FractureSimulation sim(points, tets, s);
  sim.SetFixed({ 1, 1, 1, 1 });
  double deepest = 0.0;
  while (sim.GetTime() < 0.2)
  {
    FRACTURE_CHECK(sim.Step().empty());
    deepest = std::max(deepest, 0.1 + ball.Radius - sim.GetSpheres()[0].Center[2]);
  }
  std::cout << "ball on a face: deepest " << deepest / ball.Radius << " radii, speed after "
            << sim.GetSpheres()[0].Velocity[2] << " m/s" << std::endl;
  FRACTURE_CHECK(deepest < 0.1 * ball.Radius);
  // Bounced back up: a spring with half its critical damping returns about exp(-pi 0.5 /
  // sqrt(0.75)) = 16 % of the speed (more, as the damper never pulls).
  FRACTURE_CHECK(sim.GetSpheres()[0].Velocity[2] > 0.1);
}

void TestContactInRangesIsTheSame()
{
  // Two blocks of 8 x 8 x 8 cubes (772 surface points together, so that the contact search
  // is split) pressed into each other, once in one loop and once in ranges of 37 items run
  // last first.
  const fracture_test::KuhnBox box(8, 8, 8, 0.005);
  const double offset[3] = { 0.0402, 0.0017, 0.0017 };
  const TwoBlocks blocks(box, offset, 2.0);
  std::vector<double> end[2];
  for (int ranges = 0; ranges < 2; ++ranges)
  {
    FractureSimulation sim(blocks.Points, blocks.Tets, Stiff());
    if (ranges)
    {
      sim.SetParallelFor(
        [](Id count, const std::function<void(Id, Id)>& body)
        {
          for (Id begin = (count - 1) / 37 * 37; begin >= 0; begin -= 37)
          {
            body(begin, std::min(count, begin + 37));
          }
        });
    }
    sim.SetVelocities(blocks.Velocity);
    double deepest = 0.0;
    while (sim.GetTime() < 0.002)
    {
      FRACTURE_CHECK(sim.Step().empty());
      deepest = std::max(deepest, sim.GetDeepestPenetration());
    }
    FRACTURE_CHECK(deepest > 0.0); // they met
    end[ranges] = sim.GetWorldPoints();
  }
  FRACTURE_CHECK(end[0] == end[1]);
}
// Two tets apart: tet 0, a unit tet whose apex pokes 5 cm up into tet 1, a large tet whose
// bottom face lies at z = 0.95.
const std::vector<double> PokedTets = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.2, 1.0, //
  -1, -1, 0.95, 2, -1, 0.95, -1, 2, 0.95, 0.2, 0.2, 3.0 };
const std::vector<Id> PokedCanonical = { 0, 1, 2, 3, 4, 5, 6, 7 };

struct TwoTetSurface
{
  std::vector<Id> Faces, Opposite, FaceFragment, PointFragment;

  // Their outward triangles, tet first's first; tet t in piece pieces[t].
  TwoTetSurface(Id first, const Id pieces[2])
  {
    // The outward triangles of tet (0, 1, 2, 3), and the vertex opposite each.
    const Id local[4][4] = { { 0, 2, 1, 3 }, { 0, 1, 3, 2 }, { 1, 2, 3, 0 }, { 0, 3, 2, 1 } };
    for (const Id tet : { first, 1 - first })
    {
      for (const auto& f : local)
      {
        for (int k = 0; k < 3; ++k)
        {
          this->Faces.push_back(4 * tet + f[k]);
        }
        this->Opposite.push_back(4 * tet + f[3]);
        this->FaceFragment.push_back(pieces[tet]);
      }
    }
    for (Id p = 0; p < 8; ++p)
    {
      this->PointFragment.push_back(pieces[p / 4]);
    }
  }

  void SetOn(fracture::SurfaceContact& contact) const
  {
    contact.SetSurface(this->Faces, this->Opposite, this->FaceFragment,
      std::vector<char>(this->Opposite.size(), 0), this->PointFragment, PokedCanonical,
      { 0, 1, 2, 3, 4, 5, 6, 7 }, PokedTets);
  }
};

// A vertex of one piece inside another is found whichever piece's triangles come first: the
// hierarchy's root then holds both pieces' boxes, and must not be skipped as if it held only
// one (a node knows its fragment only when every box below it is that fragment's).
void TestEveryPieceIsSearched()
{
  const std::vector<double>& x = PokedTets;
  const Id apart[2] = { 0, 1 };
  for (const Id first : { 0, 1 })
  {
    fracture::SurfaceContact contact;
    TwoTetSurface(first, apart).SetOn(contact);
    const double depth = contact.DeepestPenetration(x);
    fracture::SurfaceContact::Parameters p;
    p.Stiffness = 1.0;
    std::vector<double> force(x.size(), 0.0), sphereForce;
    contact.AddForces(x, std::vector<double>(x.size(), 0.0), std::vector<double>(8, 1.0),
      std::vector<char>(8, 0), std::vector<double>(x.size(), 0.0), {}, p, force, sphereForce);
    std::cout << "piece " << first << "'s triangles first: deepest " << depth
              << " m, force on the apex " << force[3 * 3 + 2] << std::endl;
    FRACTURE_CHECK(std::abs(depth - 0.05) < 1e-12);
    FRACTURE_CHECK(force[3 * 3 + 2] < 0.0); // pushed back down, out of piece 1
    double total = 0.0;
    for (std::size_t i = 2; i < force.size(); i += 3)
    {
      total += force[i];
    }
    FRACTURE_CHECK(std::abs(total) < 1e-12 * std::abs(force[3 * 3 + 2]));
  }
}

// Contact parameters with a spring of the given stiffness, parting at 1 m/s, a 1 ms step.
fracture::SurfaceContact::Parameters PartingAtOneMeterPerSecond(double stiffness)
{
  fracture::SurfaceContact::Parameters p;
  p.Stiffness = stiffness;
  p.SeparationSpeed = 1.0;
  p.TimeStep = 1e-3;
  return p;
}

// The limit on the parting speed counts the other forces on the nodes: a vertex that its own
// piece drives into another (the glass's sectors springing back into the rim, through a few
// vertices) is held by as much more push as that force gives in a step; capped at the contact
// alone, such vertices sank a third of an edge deep.
void TestPartingLimitHoldsADrivenVertex()
{
  const std::vector<double>& x = PokedTets;
  const Id apart[2] = { 0, 1 };
  fracture::SurfaceContact contact;
  TwoTetSurface(0, apart).SetOn(contact);
  const fracture::SurfaceContact::Parameters p =
    PartingAtOneMeterPerSecond(1e12); // the limit, not the spring, sets the push
  double push[2];
  for (const int driven : { 0, 1 })
  {
    std::vector<double> other(x.size(), 0.0), force(x.size(), 0.0), sphereForce;
    other[3 * 3 + 2] = driven ? 1000.0 : 0.0; // up into tet 1: 1 m/s more per step
    contact.AddForces(x, std::vector<double>(x.size(), 0.0), std::vector<double>(8, 1.0),
      std::vector<char>(8, 0), other, {}, p, force, sphereForce);
    push[driven] = -force[3 * 3 + 2];
  }
  std::cout << "parting limit: push on the apex " << push[0] << " N, driven in by 1 kN " << push[1]
            << " N" << std::endl;
  FRACTURE_CHECK(push[0] > 0.0 && std::abs(push[1] / push[0] - 2.0) < 1e-12);
}

// With a separation speed the contact acts on velocities: a soft spring's push still stops
// the apex closing on tet 1 at 2 m/s within the step (m v / dt), and StopClosing stops the
// sides closing once more after the step's velocities are solved (a solve that spread the
// push), momentum exact.
void TestContactStopsClosing()
{
  const std::vector<double>& x = PokedTets;
  const Id apart[2] = { 0, 1 };
  fracture::SurfaceContact contact;
  TwoTetSurface(0, apart).SetOn(contact);
  const fracture::SurfaceContact::Parameters p =
    PartingAtOneMeterPerSecond(1.0); // far too soft to stop anything
  std::vector<double> v(x.size(), 0.0), force(x.size(), 0.0), sphereForce;
  v[3 * 3 + 2] = 2.0; // the apex, up into tet 1
  const std::vector<double> mass(8, 1.0);
  const std::vector<char> fixed(8, 0);
  contact.AddForces(
    x, v, mass, fixed, std::vector<double>(x.size(), 0.0), {}, p, force, sphereForce);
  // The apex against the middle of tet 1's bottom face: reduced mass 1 / (1 + sum w^2).
  double sumW2 = 0.0;
  const double w[3] = { 0.2, 0.4, 0.4 }; // of (0.2, 0.2) on (-1, -1), (2, -1), (-1, 2)
  for (const double wk : w)
  {
    sumW2 += wk * wk;
  }
  const double stop = 2.0 / (1.0 + sumW2) / p.TimeStep;
  std::cout << "closing at 2 m/s: push on the apex " << -force[3 * 3 + 2]
            << " N (stops it: " << stop << " N)" << std::endl;
  FRACTURE_CHECK(std::abs(-force[3 * 3 + 2] - stop) < 1e-9 * stop);
  // A solve that spread the push away: the apex still closing at 2 m/s, tet 1 still.
  contact.StopClosing(v, mass, fixed);
  double closing = v[3 * 3 + 2], momentum = 0.0;
  for (Id q = 4; q < 7; ++q)
  {
    closing -= w[q - 4] * v[3 * q + 2];
  }
  for (Id q = 0; q < 8; ++q)
  {
    momentum += v[3 * q + 2];
  }
  std::cout << "after StopClosing: closing at " << closing << " m/s, momentum " << momentum
            << " kg m/s" << std::endl;
  FRACTURE_CHECK(std::abs(closing) < 1e-12 && std::abs(momentum - 2.0) < 1e-12);
}

// Listed first for surface `before` at positions x0, where nothing meets, then at x1 (for
// surface `after`, if given): tet 0's apex 5 cm inside tet 1, with the pairs updated as with
// them searched whole.
void CheckSecondListing(const char* what, const TwoTetSurface& before,
  const std::vector<double>& x0, const TwoTetSurface* after, const std::vector<double>& x1)
{
  for (const bool incremental : { false, true })
  {
    fracture::SurfaceContact contact;
    contact.SetIncrementalPairs(incremental);
    before.SetOn(contact);
    FRACTURE_CHECK(contact.DeepestPenetration(x0) == 0.0);
    if (after)
    {
      after->SetOn(contact);
    }
    const double depth = contact.DeepestPenetration(x1);
    std::cout << what << ", pairs " << (incremental ? "updated" : "searched whole") << ": deepest "
              << depth << " m, " << contact.GetNumberOfPairUpdates() << " updates" << std::endl;
    FRACTURE_CHECK(std::abs(depth - 0.05) < 1e-12);
    FRACTURE_CHECK(contact.GetNumberOfPairUpdates() == (incremental ? 1 : 0));
  }
}

// A piece that breaks in two (tet 0, the apex's, breaks off): its parts meet where the last
// listing skipped them as one piece's own surface.
void TestBrokenPieceMeetsItsParts()
{
  const Id whole[2] = { 0, 0 }, broken[2] = { 1, 0 };
  const TwoTetSurface after(0, broken);
  CheckSecondListing("broken piece", TwoTetSurface(0, whole), PokedTets, &after, PokedTets);
}

// A piece that moved far since the pairs were listed (tet 1 comes down a metre onto tet 0's
// apex) meets one that stayed: the moved points' triangles are searched again.
void TestMovedPieceMeetsAStillOne()
{
  const Id apart[2] = { 0, 1 };
  std::vector<double> lifted = PokedTets;
  for (std::size_t i = 3 * 4 + 2; i < lifted.size(); i += 3)
  {
    lifted[i] += 1.0;
  }
  CheckSecondListing("moved piece", TwoTetSurface(0, apart), lifted, nullptr, PokedTets);
}

// Tet A (0, 2, 1, 3) under the triangle z = 0 and tet B (4, 5, 6, 7) over it, across a crack
// (4, 5, 6 are the other side of 0, 1, 2), at the positions x, B in A's piece (0) or in
// another (1): the deepest penetration.
double CrackPairDepth(const std::vector<double>& x, Id pieceOfB, bool crack = true)
{
  const std::vector<Id> faces = { 0, 1, 2, 0, 2, 3, 2, 1, 3, 0, 3, 1, //
    4, 6, 5, 4, 5, 7, 5, 6, 7, 4, 7, 6 };
  const std::vector<Id> opposite = { 3, 1, 0, 2, 7, 6, 4, 5 };
  const std::vector<char> isCrack = { crack, 0, 0, 0, crack, 0, 0, 0 };
  const std::vector<Id> canonical = { 0, 1, 2, 3, 0, 1, 2, 7 };
  const std::vector<Id> pieces = { 0, 0, 0, 0, pieceOfB, pieceOfB, pieceOfB, pieceOfB };
  fracture::SurfaceContact contact;
  contact.SetSurface(
    faces, opposite, pieces, isCrack, pieces, canonical, { 0, 2, 1, 3, 4, 5, 6, 7 }, x);
  return contact.DeepestPenetration(x);
}

// The two sides of a crack within one piece (not yet through) meet, as those of two pieces
// do; a piece's own outer triangles are never searched for its own points.
void TestCrackSidesMeet()
{
  // A's apex pushed 5 cm up into B.
  const std::vector<double> x = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.2, 0.05, //
    0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.2, 1.0 };
  for (const Id pieceOfB : { 0, 1 })
  {
    const double depth = CrackPairDepth(x, pieceOfB);
    std::cout << "crack sides, " << (pieceOfB ? "two pieces" : "one piece") << ": deepest " << depth
              << " m" << std::endl;
    FRACTURE_CHECK(std::abs(depth - 0.05) < 1e-12);
  }
  // Without the crack (the same triangles as one piece's outer surface), nothing to meet.
  FRACTURE_CHECK(CrackPairDepth(x, 0, false) == 0.0);
}

// Within one piece, a vertex may enter the other side of a crack through that side's outer
// surface at the crack's mouth: A's apex 2 cm inside B's side face (4, 5, 7), which touches the
// crack, half a metre over the crack face (beyond its tracked depth), is found there, as it is
// when A and B are two pieces (a glass vertex went 1 cm into its own piece that way, unseen
// until the crack cut the piece in two).
void TestEntersAtTheCracksMouth()
{
  const std::vector<double> x = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.3, 0.12, 0.5, //
    0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.2, 1.0 };
  const double expected = 0.02 / std::sqrt(1.04); // to the plane y = 0.2 z of (4, 5, 7)
  for (const Id pieceOfB : { 0, 1 })
  {
    const double depth = CrackPairDepth(x, pieceOfB);
    std::cout << "at the crack's mouth, " << (pieceOfB ? "two pieces" : "one piece") << ": deepest "
              << depth << " m" << std::endl;
    FRACTURE_CHECK(std::abs(depth - expected) < 1e-12);
  }
}

// A vertex meets the tets around its twin (the other side of a crack), within one piece as
// across two: a vertex 5 cm into B meets it at 5 cm. A vertex at its twin's place (a fresh
// crack) is not inside B, though it is at the corner of B's tet, whose far face lies 5 cm over
// it (a flat B): its depth is its distance to B's surface (the twin's faces), not to that face
// (the wall blew up at 17 ms on such a push).
void TestTwinsMeet()
{
  for (const Id pieceOfB : { 0, 1 })
  {
    // A's vertex 0 (the twin of B's 4) pushed 5 cm up into B.
    const std::vector<double> x = { 0.3, 0.3, 0.05, 1, 0, 0, 0, 1, 0, 0.2, 0.2, -1.0, //
      0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.2, 1.0 };
    const double into = CrackPairDepth(x, pieceOfB);
    // A flat B (its far face over its corner 4), A's vertex 0 at its twin's place and then
    // 1 mm into B.
    std::vector<double> flat = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.2, -1.0, //
      0, 0, 0, 1, 0, 0, 0, 1, 0, -0.5, -0.5, 0.1 };
    const double atTwin = CrackPairDepth(flat, pieceOfB);
    flat[0] = flat[1] = 0.05;
    flat[2] = 0.001;
    const double beside = CrackPairDepth(flat, pieceOfB);
    std::cout << "twins, " << (pieceOfB ? "two pieces" : "one piece") << ": deepest " << into
              << " m; at the twin " << atTwin << " m, 1 mm from it into B " << beside << " m"
              << std::endl;
    FRACTURE_CHECK(std::abs(into - 0.05) < 1e-12);
    FRACTURE_CHECK(atTwin == 0.0);
    FRACTURE_CHECK(std::abs(beside - 0.001) < 1e-12);
  }
}

// Within one piece a vertex is pushed out of the side of the crack it entered, through the
// surface around the tet that holds it, not through a nearer face of its own side: A's vertex
// 0, 5 cm up into B across their crack, lies 1 cm under a crack face of its own side (tet C,
// whose other side D is the same piece too, and which has sunk into B as well), which it would
// be pushed towards, deeper into B.
void TestPushedOutOfTheSideItEntered()
{
  const std::vector<double> x = { 0.3, 0.3, 0.05, 1, 0, 0, 0, 1, 0, 0.2, 0.2, -1.0, // A
    0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.2, 1.0,                                       // B
    0.1, 0.1, 0.06, 0.6, 0.1, 0.06, 0.1, 0.6, 0.06, 0.25, 0.25, 0.055,              // C
    0.1, 0.1, 0.06, 0.6, 0.1, 0.06, 0.1, 0.6, 0.06, 0.25, 0.25, 0.5 };              // D
  std::vector<Id> faces, opposite;
  std::vector<char> isCrack;
  for (const Id first : { 0, 8 }) // A and C: their crack face on top
  {
    const Id local[4][4] = { { 0, 1, 2, 3 }, { 0, 2, 3, 1 }, { 2, 1, 3, 0 }, { 0, 3, 1, 2 } };
    for (const auto& f : local)
    {
      faces.insert(faces.end(), { first + f[0], first + f[1], first + f[2] });
      opposite.push_back(first + f[3]);
      isCrack.push_back(&f == &local[0]);
    }
  }
  for (const Id first : { 4, 12 }) // B and D: their crack face below
  {
    const Id local[4][4] = { { 0, 2, 1, 3 }, { 0, 1, 3, 2 }, { 1, 2, 3, 0 }, { 0, 3, 2, 1 } };
    for (const auto& f : local)
    {
      faces.insert(faces.end(), { first + f[0], first + f[1], first + f[2] });
      opposite.push_back(first + f[3]);
      isCrack.push_back(&f == &local[0]);
    }
  }
  const std::vector<Id> canonical = { 0, 1, 2, 3, 0, 1, 2, 7, 8, 9, 10, 11, 8, 9, 10, 15 };
  const std::vector<Id> pieces(16, 0);
  fracture::SurfaceContact contact;
  contact.SetSurface(faces, opposite, std::vector<Id>(opposite.size(), 0), isCrack, pieces,
    canonical, { 0, 2, 1, 3, 4, 5, 6, 7, 8, 10, 9, 11, 12, 13, 14, 15 }, x);
  fracture::SurfaceContact::Parameters prm;
  prm.Stiffness = 1e6;
  prm.TimeStep = 1e-4;
  std::vector<double> force(x.size(), 0.0), sphereForce;
  contact.AddForces(x, std::vector<double>(x.size(), 0.0), std::vector<double>(16, 1.0),
    std::vector<char>(16, 0), std::vector<double>(x.size(), 0.0), {}, prm, force, sphereForce);
  std::cout
    << "vertex 5 cm into the crack's other side, 1 cm under its own side's face: pushed by ("
    << force[0] << ", " << force[1] << ", " << force[2] << ") N" << std::endl;
  // Down, out of B through its bottom (the spring k m 5 cm of a unit mass against B's three
  // nodes, 5e4 / (1 + 1/3) at most, shared with the points of A's edges from it that are in B
  // too, whose way out across their edges tilts a little): not up towards C.
  FRACTURE_CHECK(force[2] < -5e3 && std::abs(force[0]) + std::abs(force[1]) < 0.05 * -force[2]);
}

// Tets given by their corners, each its own piece, node masses `masses` per tet: their
// contact.
struct LooseTets
{
  std::vector<double> X, Mass;
  std::vector<Id> Tets;
  fracture::SurfaceContact Contact;

  LooseTets(const std::vector<std::array<double, 12>>& corners, const std::vector<double>& masses)
  {
    for (std::size_t t = 0; t < corners.size(); ++t)
    {
      const Id first = static_cast<Id>(this->X.size() / 3);
      this->X.insert(this->X.end(), corners[t].begin(), corners[t].end());
      this->Tets.insert(this->Tets.end(), { first, first + 1, first + 2, first + 3 });
      this->Mass.insert(this->Mass.end(), 4, masses[t]);
    }
    std::vector<Id> faces, opposite, faceFragment, pointFragment, canonical;
    const int local[4][4] = { { 0, 2, 1, 3 }, { 0, 1, 3, 2 }, { 1, 2, 3, 0 }, { 0, 3, 2, 1 } };
    for (std::size_t t = 0; 4 * t < this->Tets.size(); ++t)
    {
      Id* v = &this->Tets[4 * t];
      const auto at = [&](int k, int i) { return this->X[3 * v[k] + i] - this->X[3 * v[0] + i]; };
      const double volume = at(1, 0) * (at(2, 1) * at(3, 2) - at(2, 2) * at(3, 1)) -
        at(1, 1) * (at(2, 0) * at(3, 2) - at(2, 2) * at(3, 0)) +
        at(1, 2) * (at(2, 0) * at(3, 1) - at(2, 1) * at(3, 0));
      if (volume < 0.0)
      {
        std::swap(v[1], v[2]);
      }
      for (const auto& f : local)
      {
        faces.insert(faces.end(), { v[f[0]], v[f[1]], v[f[2]] });
        opposite.push_back(v[f[3]]);
        faceFragment.push_back(static_cast<Id>(t));
      }
      pointFragment.insert(pointFragment.end(), 4, static_cast<Id>(t));
    }
    for (Id p = 0; p < static_cast<Id>(this->Mass.size()); ++p)
    {
      canonical.push_back(p);
    }
    this->Contact.SetSurface(faces, opposite, faceFragment, std::vector<char>(opposite.size(), 0),
      pointFragment, canonical, this->Tets, this->X);
  }

  // The forces (stiffness 1e6, time step 1e-4 s) at velocities v (at rest if empty).
  std::vector<double> Forces(std::vector<double> v = {})
  {
    fracture::SurfaceContact::Parameters prm;
    prm.Stiffness = 1e6;
    prm.TimeStep = 1e-4;
    prm.SeparationSpeed = 1.0;
    v.resize(this->X.size(), 0.0);
    std::vector<double> force(this->X.size(), 0.0), sphereForce;
    this->Contact.AddForces(this->X, v, this->Mass, std::vector<char>(this->Mass.size(), 0),
      std::vector<double>(this->X.size(), 0.0), {}, prm, force, sphereForce);
    return force;
  }
};

// A base tet (its top face z = 0, its apex below, mass `baseMass` per node) and light tets
// (unit masses, given by their corners), each tet its own piece.
struct TetsOnABase : LooseTets
{
  static std::vector<std::array<double, 12>> WithBase(std::vector<std::array<double, 12>> light)
  {
    light.insert(light.begin(), { -1, -1, 0, 3, -1, 0, -1, 3, 0, 0, 0, -2 });
    return light;
  }

  // A light tet whose apex is `depth` under the base's top face at (x, y), its top 2 dm above.
  static std::array<double, 12> ApexAt(double x, double y, double depth = 0.001)
  {
    return { x, y, -depth, x - 0.1, y - 0.1, 0.2, x + 0.1, y - 0.1, 0.2, x, y + 0.1, 0.2 };
  }

  // The depth of the first light tet's apex (point 4) at (0.2, 0.2) under the base's top face
  // (weights 0.4, 0.3, 0.3 at nodes 0, 1, 2) in u, positions or velocities.
  static double ApexDepth(const std::vector<double>& u)
  {
    return 0.4 * u[2] + 0.3 * u[5] + 0.3 * u[8] - u[3 * 4 + 2];
  }

  TetsOnABase(const std::vector<std::array<double, 12>>& lightTets, double baseMass)
    : LooseTets(WithBase(lightTets),
        [&]
        {
          std::vector<double> masses(lightTets.size() + 1, 1.0);
          masses[0] = baseMass;
          return masses;
        }())
  {
  }
};

// A heavy node under many light vertices holds each of them as it holds one: four light tets'
// apexes 1 mm inside a heavy tet's top face take the push one alone takes (a share counted by
// contacts, 1/4 at the face's nodes, let the glass's sectors sink into its frame).
void TestHeavyNodeHoldsManyVertices()
{
  const std::vector<std::array<double, 12>> apexes = { TetsOnABase::ApexAt(0.2, 0.2),
    TetsOnABase::ApexAt(0.7, 0.2), TetsOnABase::ApexAt(0.2, 0.7), TetsOnABase::ApexAt(0.5, 0.5) };
  double push[2] = { 0.0, 0.0 };
  for (const std::size_t count : { 1, 4 })
  {
    TetsOnABase surface({ apexes.begin(), apexes.begin() + count }, 1000.0);
    const std::vector<double> force = surface.Forces();
    push[count == 4] = force[3 * 4 + 2]; // on the first apex (point 4), upwards
    double total = 0.0;
    for (std::size_t i = 2; i < force.size(); i += 3)
    {
      total += force[i];
    }
    FRACTURE_CHECK(std::abs(total) < 1e-9 * push[count == 4]);
  }
  std::cout << "heavy node: push on an apex alone " << push[0] << " N, beside three others "
            << push[1] << " N" << std::endl;
  // One light apex on a heavy face: the spring k m d of about the apex's mass.
  FRACTURE_CHECK(std::abs(push[0] - 1e6 * 0.001) < 0.01 * 1e6 * 0.001);
  FRACTURE_CHECK(push[1] > 0.99 * push[0]);
}

// A chip resting 1 mm deep in the base's top face while a third piece drives into the base's
// side face (0, 1, 3) at 2 m/s: stopping that contact lifts the top face into the chip, so
// StopClosing must pass again (one pass left a glass chip wedged between two pieces closing).
void TestWedgedContactsStop()
{
  const double s5 = std::sqrt(5.0);
  const double inward[3] = { 0.0, 2.0 / s5, 1.0 / s5 }; // the face (0, 1, 3)'s, into the base
  const double along[3] = { 0.0, 1.0 / s5, -2.0 / s5 }; // in that face, across its x edge
  double q[3] = { 2.0 / 3.0, -2.0 / 3.0, -2.0 / 3.0 };  // the face's centroid, then 1 mm in
  std::array<double, 12> driver;
  const double spread[3][2] = { { -1, -1 }, { 1, -1 }, { 0, 1 } };
  for (int i = 0; i < 3; ++i)
  {
    q[i] += 0.001 * inward[i];
    driver[i] = q[i];
    for (int c = 0; c < 3; ++c)
    {
      driver[3 + 3 * c + i] =
        q[i] - 0.2 * inward[i] + 0.1 * (spread[c][0] * (i == 0) + spread[c][1] * along[i]);
    }
  }
  TetsOnABase surface({ TetsOnABase::ApexAt(0.2, 0.2), driver }, 1.0);
  std::vector<double> v(surface.X.size(), 0.0);
  for (Id p = 8; p < 12; ++p)
  {
    for (int i = 0; i < 3; ++i)
    {
      v[3 * p + i] = 2.0 * inward[i];
    }
  }
  surface.Forces(v);
  surface.Contact.StopClosing(v, surface.Mass, std::vector<char>(surface.Mass.size(), 0));
  // The chip's apex (point 4) against the top face under it (weights 0.4, 0.3, 0.3 at nodes
  // 0, 1, 2), and the driver's apex (point 8) against the side face's centroid.
  const double chip = TetsOnABase::ApexDepth(v);
  double driven = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    driven += (v[3 * 8 + i] - (v[i] + v[3 + i] + v[9 + i]) / 3.0) * inward[i];
  }
  std::cout << "wedged contacts: the chip closing at " << chip << " m/s, the driver at " << driven
            << " m/s after StopClosing" << std::endl;
  FRACTURE_CHECK(chip < 1e-5 && driven < 1e-5);
  FRACTURE_CHECK(std::abs(v[3 * 8 + 1] - 2.0 * inward[1]) > 0.1); // the driver was stopped
}

// A vertex held by two pieces meets both: a light tet's apex 1 mm under the base's top face
// and 0.5 mm above the flat bottom of a third tet around it is pushed up by the base more than
// down by the third (held by the shallower alone, a glass chip squeezed between two pieces was
// driven 9 mm into the other in 1 ms).
void TestHeldByTwoPieces()
{
  // (Flat, 5.5 mm high: the light tet's edges leave it below their points that meet pieces.)
  const std::array<double, 12> third = { 0.1, 0.1, -0.0015, 0.35, 0.15, -0.0015, 0.15, 0.35,
    -0.0015, 0.2, 0.2, 0.004 };
  TetsOnABase surface({ TetsOnABase::ApexAt(0.2, 0.2), third }, 1000.0);
  const std::vector<double> force = surface.Forces();
  std::cout << "held by two pieces: force on the apex (" << force[12] << ", " << force[13] << ", "
            << force[14] << ") N" << std::endl;
  FRACTURE_CHECK(force[3 * 4 + 2] > 100.0); // up, out of the base
}

// PushOut moves a vertex still deep in another piece out as far as parting at the separation
// speed would in the step (less the sides' own parting speed), the centre of mass kept.
void TestPushOut()
{
  for (const double parting : { 0.0, 0.6 })
  {
    TetsOnABase surface({ TetsOnABase::ApexAt(0.2, 0.2, 0.1) }, 1.0);
    std::vector<double> v(surface.X.size(), 0.0);
    v[3 * 4 + 2] = parting; // the apex rises out of the base
    surface.Forces(v);
    std::vector<double> x = surface.X;
    surface.Contact.PushOut(
      x, v, surface.Mass, std::vector<char>(surface.Mass.size(), 0), 1.0, 1e-3);
    const double moved = TetsOnABase::ApexDepth(surface.X) - TetsOnABase::ApexDepth(x);
    double shift[3] = { 0.0, 0.0, 0.0 }; // of the centre of mass, times the total mass
    for (std::size_t i = 0; i < x.size(); ++i)
    {
      shift[i % 3] += surface.Mass[i / 3] * (x[i] - surface.X[i]);
    }
    std::cout << "pushed out, parting at " << parting << " m/s: by " << moved << " m" << std::endl;
    FRACTURE_CHECK(std::abs(moved - 1e-3 * (1.0 - parting)) < 1e-12);
    FRACTURE_CHECK(std::abs(shift[0]) + std::abs(shift[1]) + std::abs(shift[2]) < 1e-15);
  }
}

// The contacts of one pass that share nodes count what the others parted them: a
// light tet sunk apex first 30 cm into a heavy base, the middles of its three ridges from the
// apex 14 cm deep too (flat enough to be pushed out across them), is not pushed out by the
// whole once per contact (which parted overlapping blocks at 2.3 m/s).
void TestPushOutSharedNodes()
{
  TetsOnABase surface({ { 0.5, 0.5, -0.3, 0.0, 0.0, 0.02, 1.0, 0.0, 0.02, 0.5, 1.0, 0.02 } }, 1e6);
  std::vector<double> v(surface.X.size(), 0.0);
  surface.Forces(v);
  std::vector<double> x = surface.X;
  surface.Contact.PushOut(x, v, surface.Mass, std::vector<char>(surface.Mass.size(), 0), 1.0, 1e-3);
  double rise = 0.0; // of the light tet's nodes, the most
  for (Id p = 4; p < 8; ++p)
  {
    rise = std::max(rise, x[3 * p + 2] - surface.X[3 * p + 2]);
  }
  std::cout << "pushed out, a vertex and its ridges' middles: the light tet rises by at most "
            << rise << " m" << std::endl;
  // Each contact parts by at most dt times the separation speed along its own normal, less
  // what the others already parted it: 2.1 mm (3.7 mm when each parts by the whole).
  FRACTURE_CHECK(rise > 0.5e-3 && rise < 2.5e-3);
}

// A vertex may enter another piece through a tet that has no face on that piece's surface: a
// chip's apex 1 cm inside the corner of a cube cut into five tets lies in the middle tet, which
// touches the cube's surface only at its corners and edges (as a chip's apex slips past its
// twin into the tets around it: the glass's chips sank into the slab at 7 m/s, unseen). It is
// found, and pushed out.
void TestVertexEntersAtACorner()
{
  const double inside = 0.01;
  std::vector<double> x;
  for (int k = 0; k < 8; ++k)
  {
    x.insert(x.end(), { double(k & 1), double((k >> 1) & 1), double((k >> 2) & 1) });
  }
  // The chip reaches in from x < 0 (no corner of the cube inside it).
  x.insert(x.end(), { inside, inside, inside, -1, 0.05, 0.3, -1, 0.3, 0.05, -1, 0.3, 0.3 });
  const std::vector<Id> tets = { 0, 5, 3, 6, 1, 3, 0, 5, 2, 6, 0, 3, 4, 5, 0, 6, 7, 6, 3, 5, //
    8, 9, 11, 10 };
  FractureSimulation sim(x, tets, Stiff());
  const double depth = sim.GetDeepestPenetration() * sim.GetContact().GetMedianEdge();
  while (sim.GetTime() < 0.02)
  {
    FRACTURE_CHECK(sim.Step().empty());
  }
  // Out of the cube: the apex beyond one of the faces at the corner (which has moved, too).
  const double* apex = &sim.GetWorldPoints()[3 * 8];
  const double* corner = &sim.GetWorldPoints()[0];
  const double out = std::min({ apex[0] - corner[0], apex[1] - corner[1], apex[2] - corner[2] });
  std::cout << "apex in a cube's corner: deepest " << depth << " m; after 20 ms "
            << (out < 0.0 ? "out" : "still in") << " (" << out << " m)" << std::endl;
  FRACTURE_CHECK(std::abs(depth - inside) < 1e-12);
  FRACTURE_CHECK(out < 0.0 && sim.GetDeepestPenetration() == 0.0);
}

// A vertex inside another piece is as deep as its distance to that piece's surface, whichever
// tet holds it: a chip's apex 6 cm under the top of a slab of two layers (15 and 5 cm thick),
// in a tet of the lower layer, whose own corners lie 14 cm above the bottom. Taken from the
// triangles around that tet alone, as across a crack within one piece, it was 14 cm deep (a
// glass vertex flipping between two tets of a chip was 1.2 mm deep in one and 5.9 mm in the
// other, and pushed out neither way).
void TestDepthIsToTheNearestSurface()
{
  fracture_test::KuhnBox box(3, 3, 2);
  std::vector<double> x = box.Points;
  for (std::size_t p = 2; p < x.size(); p += 3)
  {
    x[p] = x[p] == 1.0 ? 0.15 : x[p] == 2.0 ? 0.2 : 0.0;
  }
  std::vector<Id> tets(box.Tets.begin(), box.Tets.end());
  const Id apex = static_cast<Id>(x.size() / 3);
  x.insert(x.end(), { 1.37, 1.58, 0.14, 1.2, 1.4, 0.5, 1.6, 1.4, 0.5, 1.4, 1.8, 0.5 });
  tets.insert(tets.end(), { apex, apex + 1, apex + 2, apex + 3 });
  FractureSimulation sim(x, tets, Stiff());
  const double depth = sim.GetDeepestPenetration() * sim.GetContact().GetMedianEdge();
  std::cout << "apex 6 cm under a slab's top, 14 cm over its bottom: " << depth << " m deep"
            << std::endl;
  FRACTURE_CHECK(std::abs(depth - 0.06) < 1e-12);
}

// Two tets, their ridges crossed at right angles, `depth` into each other with every corner
// outside the other: tet A above (its bottom ridge along x at z = 0), tet B below (its top ridge
// along y at z = depth), as a chip's edge passes through a piece's.
std::vector<std::array<double, 12>> CrossedRidges(double depth)
{
  return { { -1, 0, 0, 1, 0, 0, 0, -0.5, 1, 0, 0.5, 1 },
    { 0, -1, depth, 0, 1, depth, -0.5, 0, depth - 1, 0.5, 0, depth - 1 } };
}

// How far the ridges of CrossedRidges (nodes 0-1 and 4-5 of x) have passed each other at their
// closest points, along z (negative: apart).
double RidgesCrossed(const std::vector<double>& x)
{
  // A's ridge runs along x, B's along y: the closest points are at B's x and A's y.
  const double s = (x[12] - x[0]) / (x[3] - x[0]), t = (x[1] - x[13]) / (x[16] - x[13]);
  return (x[14] + t * (x[17] - x[14])) - (x[2] + s * (x[5] - x[2]));
}

// Ridges that pass through each other with every corner outside the other piece, which no
// vertex sees, are pushed apart as deep as they crossed: their points inside the other piece
// take the spring k m d across their edges, on both ridges' nodes by their weights, momentum
// exact.
void TestRidgesCross()
{
  LooseTets tets(CrossedRidges(0.005), { 1.0, 1.0 });
  const double vertexDepth = tets.Contact.DeepestPenetration(tets.X);
  const std::vector<double> force = tets.Forces();
  double total[3] = { 0.0, 0.0, 0.0 };
  for (std::size_t i = 0; i < force.size(); ++i)
  {
    total[i % 3] += force[i];
  }
  const double onA = force[2] + force[5], onB = force[14] + force[17];
  std::cout << "ridges 5 mm through each other: deepest vertex " << vertexDepth
            << " m; push on A's ridge " << onA << " N, on B's " << onB << " N" << std::endl;
  FRACTURE_CHECK(vertexDepth == 0.0);
  // Each ridge's middle point is in the other tet, out across its ridge as deep as they crossed;
  // the two contacts share the nodes: together about one spring of the reduced mass 1 kg (each
  // ridge's point weighs half of two 1 kg nodes), 1e6 * 1 * 0.005, straight up.
  FRACTURE_CHECK_NEAR(onA, 5000.0, 50.0);
  FRACTURE_CHECK_NEAR(force[2], force[5], 1e-6);
  FRACTURE_CHECK_NEAR(onB, -onA, 1e-6);
  FRACTURE_CHECK(std::abs(force[0] + force[3]) + std::abs(force[1] + force[4]) < 1e-6 * onA);
  FRACTURE_CHECK(std::abs(total[0]) + std::abs(total[1]) + std::abs(total[2]) < 1e-9);
}

// Two tets thrown ridge against ridge at 5 m/s each stop at each other (crossed by less than a
// tenth of an edge); without contact they pass through each other.
void TestRidgesStayOut()
{
  const auto corners = CrossedRidges(-0.01);
  std::vector<double> x;
  for (const auto& tet : corners)
  {
    x.insert(x.end(), tet.begin(), tet.end());
  }
  const std::vector<Id> tets = { 0, 2, 1, 3, 4, 6, 5, 7 }; // positive volumes
  double crossed[2] = { 0.0, 0.0 };
  for (const bool contact : { false, true })
  {
    SimulationSettings s = Stiff();
    s.FragmentContact = contact;
    FractureSimulation sim(x, tets, s);
    std::vector<double> v(x.size(), 0.0);
    for (Id p = 0; p < 8; ++p)
    {
      v[3 * p + 2] = p < 4 ? -5.0 : 5.0;
    }
    sim.SetVelocities(v);
    while (sim.GetTime() < 0.05)
    {
      FRACTURE_CHECK(sim.Step().empty());
      crossed[contact] = std::max(crossed[contact], RidgesCrossed(sim.GetWorldPoints()));
    }
    const double edge = contact ? sim.GetContact().GetMedianEdge() : 1.0;
    crossed[contact] /= edge;
    std::cout << "ridges thrown at each other, contact " << contact << ": crossed by "
              << crossed[contact] << (contact ? " median edges" : " m") << std::endl;
  }
  FRACTURE_CHECK(crossed[0] > 0.2);
  FRACTURE_CHECK(crossed[1] < 0.1);
}

// The contact's pairs updated where splits changed the surface give the same bits as pairs
// searched whole after every split.
void TestUpdatedPairsAreTheSame()
{
  // A 12 x 12 x 6 cm block on the ground shattered by a 2 kg ball at 10 m/s from above, for
  // 300 steps: pieces pressed into each other, into the ground and against the ball while they
  // keep breaking.
  const fracture_test::KuhnBox box(6, 6, 3, 0.02);
  std::vector<double> end[2];
  long updates[2], searches[2], events[2];
  double deepest[2] = { 0.0, 0.0 };
  for (int incremental = 0; incremental < 2; ++incremental)
  {
    SimulationSettings s = Stiff();
    s.Toughness = 20.0;
    s.Ground = true;
    s.IncrementalContactPairs = incremental == 1;
    s.Spheres.push_back(FallingBall(0.061, 0.058, 0.06 + 0.04 + 0.001, 0.04, 2.0, 10.0));
    FractureSimulation sim(box.Points, box.Tets, s);
    for (int step = 0; step < 300; ++step)
    {
      sim.Step();
      deepest[incremental] = std::max(deepest[incremental], sim.GetDeepestPenetration());
    }
    end[incremental] = sim.GetWorldPoints();
    updates[incremental] = sim.GetContact().GetNumberOfPairUpdates();
    searches[incremental] = sim.GetContact().GetNumberOfPairSearches();
    events[incremental] = sim.GetNumberOfFractureEvents();
    std::cout << "shattered block, pairs " << (incremental ? "updated" : "searched whole") << ": "
              << events[incremental] << " fracture events, " << searches[incremental]
              << " searches, " << updates[incremental] << " updates, deepest "
              << deepest[incremental] << " edges" << std::endl;
  }
  FRACTURE_CHECK(events[0] > 20);
  FRACTURE_CHECK(deepest[0] > 0.0); // pieces met
  FRACTURE_CHECK(updates[0] == 0 && updates[1] > 10 && searches[1] < searches[0]);
  FRACTURE_CHECK(end[0] == end[1]);
}
}

int main()
{
  TestBlocksCollide();
  TestDampedBlocksStayOut();
  TestDeepOverlapPartsGently();
  TestEntersAtTheCracksMouth();
  TestTwinsMeet();
  TestPushedOutOfTheSideItEntered();
  TestDepthIsToTheNearestSurface();
  TestHeavyNodeHoldsManyVertices();
  TestWedgedContactsStop();
  TestHeldByTwoPieces();
  TestPushOut();
  TestPushOutSharedNodes();
  TestRidgesCross();
  TestRidgesStayOut();
  TestBallRestsOnTheGround();
  TestBallBetweenVertices();
  TestContactInRangesIsTheSame();
  TestEveryPieceIsSearched();
  TestBrokenPieceMeetsItsParts();
  TestMovedPieceMeetsAStillOne();
  TestCrackSidesMeet();
  TestVertexEntersAtACorner();
  TestPartingLimitHoldsADrivenVertex();
  TestContactStopsClosing();
  TestUpdatedPairsAreTheSame();
  return FRACTURE_TEST_RESULT();
}
