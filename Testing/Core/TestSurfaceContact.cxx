// Surface contact of FractureSimulation against what must hold without it: two blocks thrown
// into each other stop at each other's surface (no vertex deeper than 10 % of an edge) and
// conserve momentum exactly; a small ball dropped onto the middle of one large face, between
// its vertices, bounces off it instead of sinking in; the contact search in ranges, run in any
// order (as threads do), gives the same bits as one loop; a vertex of one piece inside
// another is found whichever piece's triangles come first.
#include "FractureSimulation.h"
#include "KernelTest.h"
#include "KuhnBox.h"
#include "SurfaceContact.h"

#include <algorithm>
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
    double deepest = 0.0;
    while (sim.GetTime() < 0.01)
    {
      FRACTURE_CHECK(sim.Step().empty());
      deepest = std::max(deepest, sim.GetDeepestPenetration());
    }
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

void TestBallBetweenVertices()
{
  // One flat tet with a 1 m wide top face at z = 0.1, clamped; a 5 cm ball falls onto the
  // middle of that face, far from its vertices.
  const std::vector<double> points = { -0.5, -0.5, 0.1, 0.7, -0.4, 0.1, -0.4, 0.7, 0.1, 0.0, 0.0,
    -0.2 };
  const std::vector<Id> tets = { 0, 2, 1, 3 };
  SimulationSettings s = Stiff();
  fracture::RigidSphere ball;
  ball.Center[0] = 0.02;
  ball.Center[1] = 0.01;
  ball.Center[2] = 0.1 + 0.05 + 0.001;
  ball.Velocity[2] = -1.0;
  ball.Radius = 0.05;
  ball.Mass = 0.1;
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
// A vertex of one piece inside another is found whichever piece's triangles come first: the
// hierarchy's root then holds both pieces' boxes, and must not be skipped as if it held only
// one (a node knows its fragment only when every box below it is that fragment's).
void TestEveryPieceIsSearched()
{
  // Piece 0: a unit tet whose apex pokes 5 cm up into piece 1, a large tet whose bottom face
  // lies at z = 0.95.
  const std::vector<double> x = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.2, 1.0, //
    -1, -1, 0.95, 2, -1, 0.95, -1, 2, 0.95, 0.2, 0.2, 3.0 };
  // The outward triangles of tet (0, 1, 2, 3), and the vertex opposite each.
  const Id local[4][4] = { { 0, 2, 1, 3 }, { 0, 1, 3, 2 }, { 1, 2, 3, 0 }, { 0, 3, 2, 1 } };
  for (const Id first : { 0, 1 })
  {
    std::vector<Id> faces, opposite, faceFragment;
    for (const Id piece : { first, 1 - first })
    {
      for (const auto& f : local)
      {
        for (int k = 0; k < 3; ++k)
        {
          faces.push_back(4 * piece + f[k]);
        }
        opposite.push_back(4 * piece + f[3]);
        faceFragment.push_back(piece);
      }
    }
    const std::vector<Id> canonical = { 0, 1, 2, 3, 4, 5, 6, 7 };
    fracture::SurfaceContact contact;
    contact.SetSurface(faces, opposite, faceFragment, std::vector<char>(8, 0),
      { 0, 0, 0, 0, 1, 1, 1, 1 }, canonical, x);
    const double depth = contact.DeepestPenetration(x);
    fracture::SurfaceContact::Parameters p;
    p.Stiffness = 1.0;
    std::vector<double> force(x.size(), 0.0), sphereForce;
    contact.AddForces(x, std::vector<double>(x.size(), 0.0), std::vector<double>(8, 1.0),
      std::vector<char>(8, 0), {}, p, force, sphereForce);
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
}

int main()
{
  TestBlocksCollide();
  TestBallBetweenVertices();
  TestContactInRangesIsTheSame();
  TestEveryPieceIsSearched();
  return FRACTURE_TEST_RESULT();
}
