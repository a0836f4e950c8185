// The explicit simulation kernel against numbers known without it: free fall, an undamped
// vibrating bar keeps its energy and zero momentum, the ground stops a dropped block, a
// uniform push never fractures, the fracture test agrees with the exact separation tensor,
// splits conserve mass, volume and momentum, a notched bar pulled apart breaks in two at the
// notch, and a too large time step is reported as a blow-up.
#include "FractureSimulation.h"
#include "KernelTest.h"
#include "KuhnBox.h"
#include "RemesherInvariants.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>

using fracture::FractureSimulation;
using fracture::SimulationSettings;
using Id = FractureSimulation::Id;

namespace
{
SimulationSettings Glass()
{
  SimulationSettings s;
  s.Material = fracture::MaterialFromYoungPoisson(1e8, 0.25);
  s.Density = 2500.0;
  return s;
}

double MinimumZ(const FractureSimulation& sim)
{
  double z = 1e300;
  const std::vector<double>& x = sim.GetWorldPoints();
  for (std::size_t p = 0; p < x.size() / 3; ++p)
  {
    z = std::min(z, x[3 * p + 2]);
  }
  return z;
}

// The largest eigenvalue of the exact separation tensor at every node, from EvaluateTet.
std::vector<double> NodeSeparations(const FractureSimulation& sim)
{
  const fracture::CrackRemesher& mesh = sim.GetMesh();
  const std::vector<double>& X = mesh.GetMaterialPoints();
  const std::vector<double>& x = mesh.GetWorldPoints();
  const std::vector<Id>& tets = mesh.GetTets();
  const Id n = mesh.GetNumberOfPoints();
  std::vector<double> plus(3 * n, 0.0), minus(3 * n, 0.0), m(6 * n, 0.0);
  for (Id t = 0; t < mesh.GetNumberOfTets(); ++t)
  {
    const Id* v = &tets[4 * t];
    fracture::Matrix3 DmInv;
    double V0;
    fracture::ReferenceShape(&X[3 * v[0]], &X[3 * v[1]], &X[3 * v[2]], &X[3 * v[3]], DmInv, V0);
    const double* xs[4] = { &x[3 * v[0]], &x[3 * v[1]], &x[3 * v[2]], &x[3 * v[3]] };
    const std::vector<double>& vel = sim.GetVelocities();
    const double* vs[4] = { &vel[3 * v[0]], &vel[3 * v[1]], &vel[3 * v[2]], &vel[3 * v[3]] };
    fracture::TetStress s;
    fracture::EvaluateTet(DmInv, V0, xs, vs, sim.GetSettings().Material, sim.GetSettings().Law, s);
    for (int k = 0; k < 4; ++k)
    {
      for (int i = 0; i < 3; ++i)
      {
        plus[3 * v[k] + i] += s.Tensile(i, k);
        minus[3 * v[k] + i] += s.Compressive(i, k);
      }
      const fracture::Vector3 fp = s.Tensile.col(k), fm = s.Compressive.col(k);
      fracture::AddOuterOverNorm(fp.data(), 1.0, &m[6 * v[k]]);
      fracture::AddOuterOverNorm(fm.data(), -1.0, &m[6 * v[k]]);
    }
  }
  std::vector<double> largest(n);
  for (Id p = 0; p < n; ++p)
  {
    double sep[6];
    fracture::SeparationTensor(&plus[3 * p], &minus[3 * p], &m[6 * p], sep);
    fracture::Vector3 values;
    fracture::Matrix3 vectors;
    fracture::SymmetricEigen(fracture::LoadSymmetric(sep), values, vectors);
    largest[p] = values(0);
  }
  return largest;
}

// Their largest over all nodes.
double LargestSeparation(const FractureSimulation& sim)
{
  const std::vector<double> all = NodeSeparations(sim);
  return *std::max_element(all.begin(), all.end());
}

// The points with x scaled by `factor`: a uniform stretch along x.
std::vector<double> StretchedAlongX(std::vector<double> x, double factor)
{
  for (std::size_t p = 0; p < x.size() / 3; ++p)
  {
    x[3 * p] *= factor;
  }
  return x;
}

// Glass without gravity, and no cap on the splits of a step.
SimulationSettings WeightlessGlass()
{
  SimulationSettings s = Glass();
  s.Gravity[2] = 0.0;
  s.MaxSplitsPerStep = 100000;
  return s;
}

// A bar along x whose points move with v_x = rate * (x - centre): stretching at `rate`.
std::vector<double> StretchVelocity(const std::vector<double>& X, double centre, double rate)
{
  std::vector<double> v(X.size(), 0.0);
  for (std::size_t p = 0; p < X.size() / 3; ++p)
  {
    v[3 * p] = rate * (X[3 * p] - centre);
  }
  return v;
}

void TestFreeFall()
{
  const fracture_test::KuhnBox box(2, 2, 2, 0.05);
  SimulationSettings s = Glass();
  s.Toughness = 1.0;
  FractureSimulation sim(box.Points, box.Tets, s);
  while (sim.GetTime() < 0.05)
  {
    FRACTURE_CHECK(sim.Step().empty());
  }
  // Symplectic Euler: z = z0 - g t^2 / 2 - g dt t / 2, for every node alike.
  const double t = sim.GetTime(), dt = sim.GetTimeStep(), g = 9.81;
  const double expected = -0.5 * g * t * t - 0.5 * g * dt * t;
  const std::vector<double>& x = sim.GetWorldPoints();
  for (std::size_t p = 0; p < x.size() / 3; ++p)
  {
    FRACTURE_CHECK_NEAR(x[3 * p + 2] - box.Points[3 * p + 2], expected, 1e-9);
    FRACTURE_CHECK_NEAR(x[3 * p], box.Points[3 * p], 1e-12);
  }
  FRACTURE_CHECK(sim.GetNumberOfFractureEvents() == 0);
  FRACTURE_CHECK(sim.ComputeEnergies().Elastic < 1e-12);
}

void TestVibratingBar()
{
  // Undamped bar set into its first free-free longitudinal mode, u = A cos(pi x / L), and
  // let go: it rings, its energy stays, its momentum stays zero.
  const fracture_test::KuhnBox box(12, 2, 2, 0.02);
  SimulationSettings s = Glass();
  s.Gravity[2] = 0.0;
  FractureSimulation sim(box.Points, box.Tets, s);
  std::vector<double> x = box.Points;
  const double length = 12 * 0.02, pi = std::acos(-1.0);
  for (std::size_t p = 0; p < x.size() / 3; ++p)
  {
    x[3 * p] += 1e-4 * length * std::cos(pi * x[3 * p] / length);
  }
  sim.SetWorldPoints(x);
  // Leapfrog (symplectic Euler) exactly conserves, for a linear system, the staggered energy
  // U(x_n) + 1/2 sum m v_{n-1/2} . v_{n+1/2}; StVK at this amplitude is nearly linear.
  const FractureSimulation::Energies start = sim.ComputeEnergies();
  const double initial = start.Total();
  FRACTURE_CHECK(initial > 0.0);
  const double period = 2.0 * length / std::sqrt(1e8 / 2500.0);
  double lowest = initial, highest = initial, lowestElastic = initial;
  while (sim.GetTime() < 10.0 * period)
  {
    const double elastic = sim.ComputeEnergies().Elastic;
    const std::vector<double> before = sim.GetVelocities();
    FRACTURE_CHECK(sim.Step().empty());
    double kinetic = 0.0;
    for (std::size_t p = 0; p < before.size() / 3; ++p)
    {
      for (int i = 0; i < 3; ++i)
      {
        kinetic += 0.5 * sim.GetMasses()[p] * before[3 * p + i] * sim.GetVelocities()[3 * p + i];
      }
    }
    lowest = std::min(lowest, elastic + kinetic);
    highest = std::max(highest, elastic + kinetic);
    lowestElastic = std::min(lowestElastic, elastic);
  }
  std::cout << "vibrating bar: " << sim.GetNumberOfSteps() << " steps, staggered energy in ["
            << lowest / initial << ", " << highest / initial << "] of the initial" << std::endl;
  FRACTURE_CHECK(lowest > 0.995 * initial);
  FRACTURE_CHECK(highest < 1.005 * initial);
  FRACTURE_CHECK(lowestElastic < 0.05 * initial); // it did ring: energy went into motion
  double momentum[3];
  sim.ComputeMomentum(momentum);
  FRACTURE_CHECK(std::abs(momentum[0]) + std::abs(momentum[1]) + std::abs(momentum[2]) < 1e-12);
}

void TestGround()
{
  // A block dropped from 5 cm lands, bounces a little and rests on the ground.
  fracture_test::KuhnBox box(3, 3, 2, 0.02);
  for (std::size_t p = 0; p < box.Points.size() / 3; ++p)
  {
    box.Points[3 * p + 2] += 0.05;
  }
  SimulationSettings s = Glass();
  s.Material.Psi = 2e4; // damping, so that it settles
  s.Ground = true;
  s.ContactDamping = 1.0;
  FractureSimulation sim(box.Points, box.Tets, s);
  double deepest = 0.0;
  while (sim.GetTime() < 0.3)
  {
    FRACTURE_CHECK(sim.Step().empty());
    deepest = std::min(deepest, MinimumZ(sim));
  }
  std::cout << "ground: deepest penetration " << -deepest << " m" << std::endl;
  FRACTURE_CHECK(deepest > -0.002); // under a tenth of an element
  double momentum[3];
  sim.ComputeMomentum(momentum);
  const double speed = std::abs(momentum[2]) / sim.GetTotalMass();
  std::cout << "ground: speed " << speed << ", lowest point " << MinimumZ(sim) << std::endl;
  FRACTURE_CHECK(speed < 0.01); // at rest (free fall would be 2.9 m/s by now)
  FRACTURE_CHECK(MinimumZ(sim) > -1e-4 && MinimumZ(sim) < 1e-3);
}

void TestUniformPushNeverFractures()
{
  // A body pushed as a whole (uniform velocity, no gravity) has no separation, even with a
  // toughness near zero.
  const fracture_test::KuhnBox box(3, 3, 3, 0.02);
  SimulationSettings s = Glass();
  s.Gravity[2] = 0.0;
  s.Toughness = 1e-6;
  FractureSimulation sim(box.Points, box.Tets, s);
  std::vector<double> v(box.Points.size());
  for (std::size_t p = 0; p < v.size() / 3; ++p)
  {
    v[3 * p] = 3.0;
    v[3 * p + 1] = -1.0;
    v[3 * p + 2] = 2.0;
  }
  sim.SetVelocities(v);
  for (int i = 0; i < 200; ++i)
  {
    FRACTURE_CHECK(sim.Step().empty());
  }
  FRACTURE_CHECK(sim.GetNumberOfFractureEvents() == 0);
}

void TestFractureTestIsExact()
{
  // Fracture happens in the next step exactly when the toughness is below the largest
  // separation eigenvalue computed independently, whatever the bound skips: a stretched and
  // bent bar (balanced interior nodes), and a box whose points are all jiggled (mixed tension
  // and compression, unbalanced nodes), and a box with its top pushed in at one node (squeezed
  // from several sides, unbalanced: there the |f| / 2 term of the bound decides).
  const fracture_test::KuhnBox box(8, 2, 2, 0.02);
  SimulationSettings s = Glass();
  s.Gravity[2] = 0.0;
  std::vector<double> bent = box.Points, jiggled = box.Points, dented = box.Points;
  dented[3 * box.Node(4, 1, 2) + 2] -= 0.002; // the middle of the top face pushed in
  std::mt19937 random(19);
  for (std::size_t p = 0; p < bent.size() / 3; ++p)
  {
    bent[3 * p] *= 1.002;
    bent[3 * p + 1] += 0.001 * bent[3 * p] * bent[3 * p] / 0.16; // a little bending too
    for (int i = 0; i < 3; ++i)
    {
      jiggled[3 * p + i] += 2e-4 * (static_cast<double>(random()) / random.max() - 0.5);
    }
  }
  for (const std::vector<double>* x : { &bent, &jiggled, &dented })
  {
    FractureSimulation probe(box.Points, box.Tets, s);
    probe.SetWorldPoints(*x);
    const double largest = LargestSeparation(probe);
    FRACTURE_CHECK(largest > 0.0);
    // The bound that spares the exact test holds at every node (an unbreakable run).
    const std::vector<double> exact = NodeSeparations(probe);
    s.Toughness = 1e30;
    FractureSimulation bounded(box.Points, box.Tets, s);
    bounded.SetWorldPoints(*x);
    FRACTURE_CHECK(bounded.Step().empty());
    int violations = 0;
    for (std::size_t p = 0; p < exact.size(); ++p)
    {
      violations += bounded.GetSeparationBound(static_cast<Id>(p)) < exact[p] - 1e-12 * largest;
    }
    FRACTURE_CHECK(violations == 0);
    for (double factor : { 0.999, 1.001 })
    {
      s.Toughness = factor * largest;
      FractureSimulation sim(box.Points, box.Tets, s);
      sim.SetWorldPoints(*x);
      FRACTURE_CHECK(sim.Step().empty());
      FRACTURE_CHECK((sim.GetNumberOfFractureEvents() > 0) == (factor < 1.0));
    }
  }
}

void TestCrackSpeedIsLimited()
{
  // A bar stretched beyond its toughness everywhere: without a limit, neighbouring nodes split
  // in the same step (a crack crosses elements as fast as the steps go). With a crack speed
  // far too slow to reach a neighbour within the run, no two nodes that shared a tet both split.
  const fracture_test::KuhnBox box(8, 3, 3, 0.01);
  SimulationSettings s = WeightlessGlass();
  const std::vector<double> x = StretchedAlongX(box.Points, 1.01);
  FractureSimulation probe(box.Points, box.Tets, s);
  probe.SetWorldPoints(x);
  s.Toughness = 0.2 * LargestSeparation(probe);
  const Id original = static_cast<Id>(box.Points.size() / 3);
  auto neighboursBothCracked = [&](const FractureSimulation& sim) {
    int pairs = 0;
    for (std::size_t t = 0; t < box.Tets.size() / 4; ++t)
    {
      for (int a = 0; a < 4; ++a)
      {
        for (int b = a + 1; b < 4; ++b)
        {
          pairs += std::isfinite(sim.GetCrackTime(box.Tets[4 * t + a])) &&
            std::isfinite(sim.GetCrackTime(box.Tets[4 * t + b]));
        }
      }
    }
    return pairs;
  };
  for (double speed : { std::numeric_limits<double>::infinity(), 1e-6 })
  {
    s.MaximumCrackSpeed = speed;
    FractureSimulation sim(box.Points, box.Tets, s);
    sim.SetWorldPoints(x);
    for (int i = 0; i < 5; ++i)
    {
      FRACTURE_CHECK(sim.Step().empty());
    }
    Id cracked = 0;
    for (Id p = 0; p < original; ++p)
    {
      cracked += std::isfinite(sim.GetCrackTime(p));
    }
    const int pairs = neighboursBothCracked(sim);
    std::cout << "crack speed " << speed << " m/s: " << sim.GetNumberOfFractureEvents()
              << " fracture events, " << cracked << " nodes cracked, " << pairs
              << " neighbouring pairs cracked" << std::endl;
    FRACTURE_CHECK(cracked > 1);
    FRACTURE_CHECK(std::isfinite(speed) ? pairs == 0 : pairs > 0);
  }
  // The default is the Rayleigh wave speed: Viktorov's c_s (0.862 + 1.14 nu) / (1 + nu).
  const double cs = std::sqrt(s.Material.Mu / s.Density);
  FRACTURE_CHECK_NEAR(probe.GetCrackSpeed() / (cs * (0.862 + 1.14 * 0.25) / 1.25), 1.0, 1e-12);
}

void TestHeterogeneousBar()
{
  // Two materials (bricks and mortar), given per tet: a soft dense left half, a stiff light
  // right half. Uniformly stretched by eps and released, the nodes at the interface are pulled
  // right by the jump of P_xx = (1 + eps)(lambda + 2 mu) e, e = ((1 + eps)^2 - 1) / 2, across
  // it times the cross-section; after one step their momentum is dt times that force.
  const int nx = 8;
  const double h = 0.01, length = nx * h, area = 4 * h * h, eps = 1e-3;
  const fracture_test::KuhnBox box(nx, 2, 2, h);
  const Id tets = static_cast<Id>(box.Tets.size() / 4);
  const fracture::ElasticMaterial soft = fracture::MaterialFromYoungPoisson(1e8, 0.25),
                                  stiff = fracture::MaterialFromYoungPoisson(4e8, 0.3);
  SimulationSettings s = Glass();
  s.Gravity[2] = 0.0;
  s.TimeStep = 1e-8;
  std::vector<char> left(tets);
  for (Id t = 0; t < tets; ++t)
  {
    double x = 0.0;
    for (int k = 0; k < 4; ++k)
    {
      x += 0.25 * box.Points[3 * box.Tets[4 * t + k]];
    }
    left[t] = x < 0.5 * length;
    s.TetMaterials.push_back(left[t] ? soft : stiff);
    s.TetDensities.push_back(left[t] ? 3000.0 : 1000.0);
  }
  FractureSimulation sim(box.Points, box.Tets, s);
  FRACTURE_CHECK_NEAR(sim.GetTotalMass() / (0.5 * length * area * (3000.0 + 1000.0)), 1.0, 1e-12);
  const std::vector<double> x = StretchedAlongX(box.Points, 1.0 + eps);
  sim.SetWorldPoints(x);
  FRACTURE_CHECK(sim.Step().empty());
  auto stress = [&](const fracture::ElasticMaterial& m) {
    return (1.0 + eps) * (m.Lambda + 2.0 * m.Mu) * 0.5 * ((1.0 + eps) * (1.0 + eps) - 1.0);
  };
  double interface = 0.0, leftEnd = 0.0;
  for (std::size_t p = 0; p < x.size() / 3; ++p)
  {
    const double X = box.Points[3 * p];
    const double momentum = sim.GetMasses()[p] * sim.GetVelocities()[3 * p];
    interface += std::abs(X - 0.5 * length) < 1e-9 ? momentum : 0.0;
    leftEnd += X < 1e-9 ? momentum : 0.0;
  }
  const double jump = (stress(stiff) - stress(soft)) * area * s.TimeStep;
  std::cout << "two materials: interface momentum " << interface << ", expected " << jump
            << std::endl;
  FRACTURE_CHECK_NEAR(interface / jump, 1.0, 1e-9);
  FRACTURE_CHECK_NEAR(leftEnd / (stress(soft) * area * s.TimeStep), 1.0, 1e-9);

  // Toughness per tet: with the right half unbreakable only nodes touching the left half
  // split; with one toughness everywhere the right half breaks too.
  SimulationSettings f = WeightlessGlass();
  const std::vector<double> stretched = StretchedAlongX(box.Points, 1.01);
  FractureSimulation probe(box.Points, box.Tets, f);
  probe.SetWorldPoints(stretched);
  const double weak = 0.2 * LargestSeparation(probe);
  for (bool rightUnbreakable : { true, false })
  {
    f.TetToughnesses.clear();
    for (Id t = 0; t < tets; ++t)
    {
      f.TetToughnesses.push_back(
        left[t] || !rightUnbreakable ? weak : std::numeric_limits<double>::infinity());
    }
    FractureSimulation broken(box.Points, box.Tets, f);
    broken.SetWorldPoints(stretched);
    FRACTURE_CHECK(broken.Step().empty());
    int cracked = 0, crackedOnlyRight = 0;
    for (Id p = 0; p < static_cast<Id>(box.Points.size() / 3); ++p)
    {
      if (!std::isfinite(broken.GetCrackTime(p)))
      {
        continue;
      }
      ++cracked;
      crackedOnlyRight += box.Points[3 * p] > 0.5 * length + 1e-9;
    }
    std::cout << "two toughnesses (right half " << (rightUnbreakable ? "unbreakable" : "as weak")
              << "): " << cracked << " nodes cracked, " << crackedOnlyRight << " right of the interface"
              << std::endl;
    FRACTURE_CHECK(cracked > 0);
    FRACTURE_CHECK(rightUnbreakable ? crackedOnlyRight == 0 : crackedOnlyRight > 0);
  }
}

void TestSplitsConserve()
{
  // A bar torn apart fast, no gravity: many splits; mass and material volume (with what
  // removed tets held) stay exactly, momentum stays zero, and the mesh keeps the remesher's
  // invariants.
  const fracture_test::KuhnBox box(10, 2, 2, 0.02);
  SimulationSettings s = Glass();
  s.Gravity[2] = 0.0;
  s.Toughness = 5.0;
  FractureSimulation sim(box.Points, box.Tets, s);
  const double length = 0.2;
  sim.SetVelocities(StretchVelocity(box.Points, 0.5 * length, 20.0));
  const double mass = sim.GetTotalMass();
  for (int i = 0; i < 150; ++i)
  {
    FRACTURE_CHECK(sim.Step().empty());
  }
  std::cout << "torn bar: " << sim.GetNumberOfFractureEvents() << " fracture events, "
            << sim.GetMesh().GetNumberOfTets() << " tets" << std::endl;
  FRACTURE_CHECK(sim.GetNumberOfFractureEvents() > 10);
  FRACTURE_CHECK_NEAR(sim.GetTotalMass(), mass, 1e-12 * mass);
  double volume = 0.0;
  for (double v : sim.GetReferenceVolumes())
  {
    volume += v;
  }
  // Tets removed as slivers or broken bridges take their volume along, not their mass.
  const double initial = 0.2 * 0.04 * 0.04;
  std::cout << "torn bar: " << sim.GetNumberOfRemovedTets() << " tets removed, "
            << sim.GetRemovedVolumeFraction() << " of the volume" << std::endl;
  FRACTURE_CHECK_NEAR(volume + sim.GetRemovedVolumeFraction() * initial, initial, 1e-15);
  FRACTURE_CHECK(sim.GetRemovedVolumeFraction() < 1e-2);
  double momentum[3];
  sim.ComputeMomentum(momentum);
  // Round-off against the momentum's scale: mass times the largest speed.
  double fastest = 0.0;
  for (double v : sim.GetVelocities())
  {
    fastest = std::max(fastest, std::abs(v));
  }
  std::cout << "torn bar: momentum " << momentum[0] << " " << momentum[1] << " " << momentum[2]
            << " kg m/s, scale " << mass * fastest << std::endl;
  for (double p : momentum)
  {
    FRACTURE_CHECK(std::abs(p) < 1e-12 * mass * fastest);
  }
  fracture_test::MeshMeasures measures;
  const std::string problem = fracture_test::Measure(sim.GetMesh(), measures);
  if (!problem.empty())
  {
    std::cerr << "torn bar: " << problem << std::endl;
  }
  FRACTURE_CHECK(problem.empty());
}

void TestBrokenBridgesAreRemoved()
{
  // A corner of a block pulled 5 cm out (its tets stretched far past MaximumStretch, which no
  // brittle solid survives): with fracture on, those tets are removed at the next step, the
  // mass stays exactly, and the rest is untouched; with fracture off nothing is removed.
  const fracture_test::KuhnBox box(2, 2, 2, 0.01);
  std::vector<double> x = box.Points;
  x[2] += 0.05; // point 0, the corner at the origin, pulled along z
  for (const double toughness : { 0.0, 1e30 })
  {
    SimulationSettings s = Glass();
    s.Gravity[2] = 0.0;
    s.Toughness = toughness;
    FractureSimulation sim(box.Points, box.Tets, s);
    sim.SetWorldPoints(x);
    const double mass = sim.GetTotalMass();
    std::vector<Id> cornerTets;
    for (std::size_t t = 0; t < box.Tets.size() / 4; ++t)
    {
      if (std::count(&box.Tets[4 * t], &box.Tets[4 * t] + 4, 0) > 0)
      {
        cornerTets.push_back(static_cast<Id>(t));
      }
    }
    sim.Step();
    sim.Step();
    std::cout << "pulled corner, toughness " << toughness << ": " << sim.GetNumberOfRemovedTets()
              << " of its " << cornerTets.size() << " tets removed" << std::endl;
    if (toughness > 0.0)
    {
      FRACTURE_CHECK(sim.GetNumberOfRemovedTets() == static_cast<long>(cornerTets.size()));
      FRACTURE_CHECK(sim.GetMesh().GetPointTets(0).empty());
      FRACTURE_CHECK_NEAR(sim.GetRemovedVolumeFraction(), cornerTets.size() / 48.0, 1e-12);
    }
    else
    {
      FRACTURE_CHECK(sim.GetNumberOfRemovedTets() == 0);
    }
    FRACTURE_CHECK_NEAR(sim.GetTotalMass(), mass, 1e-12 * mass);
  }
}

// A bar with a notch cut across its top at mid-length, its ends clamped and pulled apart
// slowly. Returns the fragments after it broke (or after 0.05 s), with when and where the first
// crack opened and when the bar came apart.
struct NotchedBarRun
{
  Id Fragments = 1;
  long Events = 0;
  double FirstCrackTime = -1.0, FirstCrackX = -1.0, BreakTime = -1.0;
};

NotchedBarRun PullNotchedBar(double maximumCrackSpeed)
{
  const int nx = 20;
  const double h = 0.01, pull = 0.05; // m/s at each end
  const fracture_test::KuhnBox box(nx, 3, 4, h);
  std::vector<Id> tets;
  for (std::size_t t = 0; t < box.Tets.size() / 4; ++t)
  {
    const std::size_t cell = t / 6;
    const int i = static_cast<int>(cell % nx), k = static_cast<int>(cell / (nx * 3));
    if (i == nx / 2 && k >= 2)
    {
      continue; // the notch: the cells of column 10 in the top half
    }
    tets.insert(tets.end(), &box.Tets[4 * t], &box.Tets[4 * t] + 4);
  }
  SimulationSettings s = Glass();
  s.Gravity[2] = 0.0;
  s.Material.Psi = 2000.0;
  s.Toughness = 30.0;
  s.MaximumCrackSpeed = maximumCrackSpeed;
  FractureSimulation sim(box.Points, tets, s);
  std::vector<double> v(box.Points.size(), 0.0);
  std::vector<char> fixed(box.Points.size() / 3, 0);
  for (std::size_t p = 0; p < fixed.size(); ++p)
  {
    const double X = box.Points[3 * p];
    if (X < 1e-9 || X > nx * h - 1e-9)
    {
      fixed[p] = 1;
      v[3 * p] = X < 1e-9 ? -pull : pull;
    }
  }
  sim.SetFixed(fixed);
  sim.SetVelocities(v);
  NotchedBarRun run;
  std::vector<Id> fragments;
  while (sim.GetTime() < 0.05 && run.Fragments < 2)
  {
    FRACTURE_CHECK(sim.Step().empty());
    if (run.FirstCrackX < 0.0 && sim.GetNumberOfFractureEvents() > 0)
    {
      for (Id p = 0; p < sim.GetMesh().GetNumberOfPoints(); ++p)
      {
        if (std::isfinite(sim.GetCrackTime(p)))
        {
          run.FirstCrackX = sim.GetMesh().GetMaterialPoints()[3 * p];
          run.FirstCrackTime = sim.GetCrackTime(p);
        }
      }
    }
    if (sim.GetNumberOfFractureEvents() > 0)
    {
      run.Fragments = sim.GetMesh().ComputeFragments(fragments);
    }
  }
  run.BreakTime = sim.GetTime();
  // Let the pieces fly apart a little: no more breaking.
  for (int i = 0; i < 200; ++i)
  {
    FRACTURE_CHECK(sim.Step().empty());
  }
  run.Fragments = sim.GetMesh().ComputeFragments(fragments);
  run.Events = sim.GetNumberOfFractureEvents();
  return run;
}

void TestNotchedBarBreaksInTwo()
{
  // One crack from the notch, two fragments.
  const NotchedBarRun run = PullNotchedBar(0.0);
  std::cout << "notched bar: first crack at t = " << run.FirstCrackTime << " s, x = "
            << run.FirstCrackX << ", apart at t = " << run.BreakTime << " s, " << run.Events
            << " fracture events, " << run.Fragments << " fragments" << std::endl;
  FRACTURE_CHECK(run.Fragments == 2);
  FRACTURE_CHECK(std::abs(run.FirstCrackX - 0.1) <= 0.011);
}

void TestBlowUpIsReported()
{
  const fracture_test::KuhnBox box(4, 2, 2, 0.02);
  SimulationSettings s = Glass();
  s.Gravity[2] = 0.0;
  FractureSimulation probe(box.Points, box.Tets, s);
  s.TimeStep = 5.0 * probe.GetStableTimeStep();
  FractureSimulation sim(box.Points, box.Tets, s);
  std::vector<double> x = box.Points;
  x[0] -= 0.002;
  sim.SetWorldPoints(x);
  std::string message;
  for (int i = 0; i < 2000 && message.empty(); ++i)
  {
    message = sim.Step();
  }
  std::cout << "blow-up: " << message << std::endl;
  FRACTURE_CHECK(message.find("time step") != std::string::npos);
  FRACTURE_CHECK(message.find("step ") == 0);
}

void TestBadSettings()
{
  const fracture_test::KuhnBox box(1, 1, 1);
  // Whether constructing throws std::invalid_argument with `text` in its message.
  auto throwsWith = [&](const SimulationSettings& s, const std::vector<Id>& tets, const char* text) {
    try
    {
      FractureSimulation sim(box.Points, tets, s);
    }
    catch (const std::invalid_argument& e)
    {
      return std::string(e.what()).find(text) != std::string::npos;
    }
    return false;
  };
  SimulationSettings s = Glass();
  s.Density = -1.0;
  FRACTURE_CHECK(throwsWith(s, box.Tets, "density"));
  s = Glass();
  s.MaximumCrackSpeed = -1.0;
  FRACTURE_CHECK(throwsWith(s, box.Tets, "crack speed"));
  s = Glass();
  s.TetDensities.assign(box.Tets.size() / 4 - 1, 1000.0);
  FRACTURE_CHECK(throwsWith(s, box.Tets, "one value per tet"));
  s = Glass();
  s.TetToughnesses.assign(box.Tets.size() / 4, 10.0);
  s.TetToughnesses[2] = -1.0;
  FRACTURE_CHECK(throwsWith(s, box.Tets, "toughness of tet 2"));
  s = Glass();
  s.TetMaterials.assign(box.Tets.size() / 4, s.Material);
  s.TetMaterials[3].Mu = -1.0;
  FRACTURE_CHECK(throwsWith(s, box.Tets, "Lame constants of tet 3"));
  s = Glass();
  s.InversionStretch = 1.2;
  FRACTURE_CHECK(throwsWith(s, box.Tets, "inversion stretch"));
  s = Glass();
  s.MaximumStretch = 0.5;
  FRACTURE_CHECK(throwsWith(s, box.Tets, "maximum stretch"));
  s = Glass();
  s.SliverQuality = -0.1;
  FRACTURE_CHECK(throwsWith(s, box.Tets, "sliver quality"));
  s = Glass();
  s.DampingTolerance = 0.0;
  FRACTURE_CHECK(throwsWith(s, box.Tets, "damping solve"));
  std::vector<Id> inverted = box.Tets;
  std::swap(inverted[0], inverted[1]);
  FRACTURE_CHECK(throwsWith(Glass(), inverted, "tet 0 has negative volume"));
}
}

int main()
{
  TestFreeFall();
  TestVibratingBar();
  TestGround();
  TestUniformPushNeverFractures();
  TestFractureTestIsExact();
  TestCrackSpeedIsLimited();
  TestHeterogeneousBar();
  TestSplitsConserve();
  TestBrokenBridgesAreRemoved();
  TestNotchedBarBreaksInTwo();
  TestBlowUpIsReported();
  TestBadSettings();
  return FRACTURE_TEST_RESULT();
}
