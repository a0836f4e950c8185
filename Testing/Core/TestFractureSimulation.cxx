// The explicit simulation kernel against numbers known without it: free fall, an undamped
// vibrating bar keeps its energy and zero momentum and rings at the period 2 L / sqrt(E / rho)
// (within the mesh's closed-form error, falling like h^2), a step wave arrives along a bar at
// d / sqrt(E / rho), the ground stops a dropped block, a block sliding on it stops after
// Coulomb's v0^2 / (2 mu g), a crack from a notch never runs faster than the Rayleigh speed,
// a uniform push never fractures, the fracture test agrees with the exact separation tensor,
// splits conserve mass, volume and momentum, a notched bar pulled apart breaks in two at the
// notch, and a too large time step is reported as a blow-up.
#include "FractureSimulation.h"
#include "KernelTest.h"
#include "KuhnBox.h"
#include "SplitInvariants.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <numeric>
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
  const fracture::FractureSplit& mesh = sim.GetMesh();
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

// The first longitudinal mode of a free-free bar (nx x n x n cubes of edge h, undamped, no
// gravity, fracture off), Lame constants lambda and mu, density rho: set into the thin-bar
// mode shape u_x = A cos(pi X / L), u_y,z = -nu (dA cos / dX) (Y, Z - centre) (A = 1e-6 L:
// linear to 1e-6) and let go; its period is measured from the up-crossings of the modal
// coordinate q(t) = sum_p m_p u_x,p cos(pi X_p / L) (the projection on the mode, blind to the
// other longitudinal modes), linear interpolation between steps, averaged over `periods`
// periods after the first crossing.
struct BarPeriod
{
  double Period = -1.0, Courant = 0.0;
  long Steps = 0;
};

BarPeriod MeasureBarPeriod(
  int nx, int n, double h, double lambda, double mu, double density, int periods)
{
  const fracture_test::KuhnBox box(nx, n, n, h);
  SimulationSettings s;
  s.Material.Lambda = lambda; // Phi = Psi = 0: undamped
  s.Material.Mu = mu;
  s.Density = density;
  s.Gravity[2] = 0.0;
  s.Toughness = 0.0; // fracture off
  FractureSimulation sim(box.Points, box.Tets, s);
  const double length = nx * h, centre = 0.5 * n * h, pi = std::acos(-1.0);
  const double amplitude = 1e-6 * length, nu = lambda / (2.0 * (lambda + mu));
  std::vector<double> x = box.Points;
  for (std::size_t p = 0; p < x.size() / 3; ++p)
  {
    const double X = box.Points[3 * p];
    const double strain = -amplitude * pi / length * std::sin(pi * X / length);
    x[3 * p] += amplitude * std::cos(pi * X / length);
    x[3 * p + 1] -= nu * strain * (box.Points[3 * p + 1] - centre);
    x[3 * p + 2] -= nu * strain * (box.Points[3 * p + 2] - centre);
  }
  sim.SetWorldPoints(x);
  auto modal = [&]()
  {
    double q = 0.0;
    const std::vector<double>& w = sim.GetWorldPoints();
    for (std::size_t p = 0; p < w.size() / 3; ++p)
    {
      const double X = box.Points[3 * p];
      q += sim.GetMasses()[p] * (w[3 * p] - X) * std::cos(pi * X / length);
    }
    return q;
  };
  const double guess =
    2.0 * length / std::sqrt(mu * (3.0 * lambda + 2.0 * mu) / (lambda + mu) / density);
  std::vector<double> ups;
  double before = modal(), then = 0.0;
  while (static_cast<int>(ups.size()) <= periods && sim.GetTime() < (periods + 2) * guess)
  {
    FRACTURE_CHECK(sim.Step().empty());
    const double now = modal();
    if (before < 0.0 && now >= 0.0)
    {
      ups.push_back(then + (sim.GetTime() - then) * -before / (now - before));
    }
    before = now;
    then = sim.GetTime();
  }
  BarPeriod result;
  FRACTURE_CHECK(static_cast<int>(ups.size()) == periods + 1);
  if (static_cast<int>(ups.size()) == periods + 1)
  {
    result.Period = (ups.back() - ups.front()) / periods;
  }
  result.Courant =
    std::sqrt(mu * (3.0 * lambda + 2.0 * mu) / (lambda + mu) / density) * sim.GetTimeStep() / h;
  result.Steps = sim.GetNumberOfSteps();
  return result;
}

void TestVibratingBarPeriod()
{
  // A free-free bar L = 0.24 m long, 4 x 4 cm across, rings in its first longitudinal mode at
  // the period T0 = 2 L / c0, c0 = sqrt(E / rho), E = mu (3 lambda + 2 mu) / (lambda + mu).
  //
  // nu = 0 (lambda = 0): the thin-bar mode is then an exact solution of 3D elasticity (no
  // lateral contraction, no Love correction), so the whole error is the mesh's. For long
  // waves, linear elements with lumped masses and the leapfrog step give
  // omega_h = c0 k (1 - (k h)^2 (1 - C^2) / 24), C = c0 dt / h (the closed form quoted in
  // TestWaveArrival): the period is long by (k h)^2 (1 - C^2) / 24, k = pi / L. Two meshes,
  // h = 2 cm (12 x 2 x 2) and 1 cm (24 x 4 x 4): the error within 25 % of that estimate, under
  // 0.4 % and 0.1 %, and falling like h^2 (order within [1.6, 2.6]). The coarse mesh beats
  // a little with a nearby mode (its period wanders by 1e-3 over the window), hence 25 %.
  const double E = 1e8, rho = 2500.0, pi = std::acos(-1.0), length = 0.24;
  auto youngs = [](double lambda, double mu)
  { return mu * (3.0 * lambda + 2.0 * mu) / (lambda + mu); };
  double error[2] = { 0.0, 0.0 };
  for (int refine : { 1, 2 })
  {
    const double h = 0.02 / refine, k = pi / length;
    const BarPeriod bar = MeasureBarPeriod(12 * refine, 2 * refine, h, 0.0, 0.5 * E, rho, 6);
    const double expected = 2.0 * length / std::sqrt(youngs(0.0, 0.5 * E) / rho);
    const double estimate = k * h * k * h * (1.0 - bar.Courant * bar.Courant) / 24.0;
    error[refine - 1] = bar.Period / expected - 1.0;
    std::cout << "vibrating bar, nu = 0, h = " << h << " m: period " << bar.Period
              << " s, 2 L / c0 = " << expected << " s, error " << error[refine - 1]
              << " (discretisation estimate " << estimate << ", C = " << bar.Courant << ", "
              << bar.Steps << " steps)" << std::endl;
    FRACTURE_CHECK_NEAR(error[refine - 1] / estimate, 1.0, 0.25);
    FRACTURE_CHECK(std::abs(error[refine - 1]) < (refine == 1 ? 4e-3 : 1e-3));
  }
  const double order = std::log2(error[0] / error[1]);
  std::cout << "vibrating bar, nu = 0: the error falls with order " << order << " in h (2 expected)"
            << std::endl;
  FRACTURE_CHECK(order > 1.6 && order < 2.6);
  // nu = 0.25 (lambda = mu = 4e7 Pa: E = 1e8 Pa from the formula), the finer mesh. The bar's
  // lateral inertia lengthens the period by Love's factor sqrt(1 + nu^2 r^2 k^2) (r^2 = a^2 / 6,
  // a the side of the section): 1.43e-3 here. The period within the mesh's estimate above
  // (6.8e-4) of 2 L / c0 times Love's factor; the modulus of a bar held laterally,
  // lambda + 2 mu, would be 4.6 % short, the shear modulus alone 37 % long.
  {
    const double lambda = 4e7, mu = 4e7, h = 0.01, a = 0.04, k = pi / length;
    const double nu = lambda / (2.0 * (lambda + mu));
    const BarPeriod bar = MeasureBarPeriod(24, 4, h, lambda, mu, rho, 6);
    const double thin = 2.0 * length / std::sqrt(youngs(lambda, mu) / rho);
    const double love = thin * std::sqrt(1.0 + nu * nu * a * a / 6.0 * k * k);
    const double estimate = k * h * k * h * (1.0 - bar.Courant * bar.Courant) / 24.0;
    std::cout << "vibrating bar, nu = 0.25, h = 0.01 m: period " << bar.Period
              << " s, 2 L / c0 = " << thin << " s (E = " << youngs(lambda, mu)
              << " Pa), with Love's lateral inertia " << love << " s: error "
              << bar.Period / love - 1.0 << " (" << bar.Period / thin - 1.0
              << " of 2 L / c0; discretisation estimate " << estimate << ")" << std::endl;
    FRACTURE_CHECK_NEAR(bar.Period / love, 1.0, estimate);
  }
  // Scale: the period goes as sqrt(rho): four times the density, twice the period. The
  // automatic step scales with it, so the discrete motion is the same in units of the step and
  // the ratio is 2 to round-off.
  const BarPeriod base = MeasureBarPeriod(12, 2, 0.02, 4e7, 4e7, rho, 6);
  const BarPeriod dense = MeasureBarPeriod(12, 2, 0.02, 4e7, 4e7, 4.0 * rho, 6);
  std::cout << "vibrating bar: four times the density, " << std::setprecision(12)
            << dense.Period / base.Period << std::setprecision(6) << " times the period (2)"
            << std::endl;
  FRACTURE_CHECK_NEAR(dense.Period / base.Period, 2.0, 1e-9);
}

// When the x velocity of the cross-section at distance `d` from the driven end of a bar
// (nx x n x n cubes of edge h, fracture off, no gravity), averaged over its nodes, first
// reaches 1/3 and 1/2 of the velocity v0 = 1e-4 c0 imposed on the end x = 0 from t = 0
// (linear interpolation between steps).
struct WaveArrival
{
  double Third = -1.0, Half = -1.0, TimeStep = 0.0;
};

WaveArrival MeasureWaveArrival(
  int nx, int n, double h, double d, double youngModulus, double density)
{
  const fracture_test::KuhnBox box(nx, n, n, h);
  SimulationSettings s;
  s.Material = fracture::MaterialFromYoungPoisson(youngModulus, 0.25); // undamped
  s.Density = density;
  s.Gravity[2] = 0.0;
  s.Toughness = 0.0; // fracture off
  FractureSimulation sim(box.Points, box.Tets, s);
  const double v0 = 1e-4 * std::sqrt(youngModulus / density); // strain 1e-4 behind the front
  std::vector<double> v(box.Points.size(), 0.0);
  std::vector<char> fixed(box.Points.size() / 3, 0);
  std::vector<Id> section;
  for (std::size_t p = 0; p < fixed.size(); ++p)
  {
    const double X = box.Points[3 * p];
    if (X < 1e-9)
    {
      fixed[p] = 1; // the driven end: pushed at v0 along x
      v[3 * p] = v0;
    }
    if (std::abs(X - d) < 1e-9)
    {
      section.push_back(static_cast<Id>(p));
    }
  }
  sim.SetFixed(fixed);
  sim.SetVelocities(v);
  WaveArrival arrival;
  arrival.TimeStep = sim.GetTimeStep();
  double before = 0.0, then = 0.0;
  const double end = 3.0 * d * std::sqrt(density / youngModulus);
  while (sim.GetTime() < end && arrival.Half < 0.0)
  {
    FRACTURE_CHECK(sim.Step().empty());
    double now = 0.0;
    for (Id p : section)
    {
      now += sim.GetVelocities()[3 * p] / static_cast<double>(section.size());
    }
    for (const auto& level :
      { std::make_pair(1.0 / 3.0, &arrival.Third), std::make_pair(0.5, &arrival.Half) })
    {
      if (*level.second < 0.0 && now >= level.first * v0)
      {
        *level.second =
          then + (sim.GetTime() - then) * (level.first * v0 - before) / (now - before);
      }
    }
    before = now;
    then = sim.GetTime();
  }
  return arrival;
}

void TestWaveArrival()
{
  // A bar 0.4 m long, 2 x 2 cm across, its end x = 0 pushed at constant speed from t = 0: a
  // step in velocity runs along it. Its sides are free, and the wavelengths that carry the
  // front are long against the cross-section, so the front runs at the thin-bar speed
  // c0 = sqrt(E / rho), not at sqrt((lambda + 2 mu) / rho), 9.5 % faster at nu = 0.25 (that is
  // the speed of a bar whose lateral sides are held, in uniaxial strain; only a weak precursor
  // runs at it here).
  //
  // The discretisation error is known in closed form. For long waves both the mesh (lumped
  // masses and the leapfrog step, gamma_h = c0 h^2 (1 - C^2) / 24, C = c0 dt / h) and the bar's
  // lateral inertia (Love: gamma_L = c0 nu^2 r^2 / 2, r^2 = a^2 / 6 the polar radius of
  // gyration of an a x a section) bend the dispersion to omega = c0 k - gamma k^3. A step
  // front then becomes an integrated Airy function of (x - c0 t) / (3 gamma t)^(1/3): it
  // passes 1/3 of its height exactly at x = c0 t whatever gamma (the integral of Ai over
  // z > 0), and half its height 0.4096 (3 gamma t)^(1/3) / c0 later (the integral of Ai over
  // z > -0.4096 is 1/2). So: the 1/3 crossing within 1 % of d / c0 on two meshes (measured
  // 0.3-0.4 % early, the precursor and higher orders), which a 2 % error in the speed, or the
  // constrained bar's speed, fails; the 1/2 crossing later by the Airy lag within 30 %
  // (measured 0.84 of it on both meshes), the lag shrinking with h.
  const double E = 1e8, rho = 2500.0, c0 = std::sqrt(E / rho), d = 0.3, a = 0.02, nu = 0.25;
  double lastLag = 1.0;
  for (int refine : { 1, 2 })
  {
    const double h = 0.01 / refine;
    const WaveArrival arrival = MeasureWaveArrival(40 * refine, 2 * refine, h, d, E, rho);
    const double expected = d / c0;
    const double courant = c0 * arrival.TimeStep / h;
    const double gamma = c0 * (nu * nu * a * a / 12.0 + h * h * (1.0 - courant * courant) / 24.0);
    const double airyLag = 0.4096 * std::cbrt(3.0 * gamma * expected) / c0;
    const double lag = arrival.Half - expected;
    std::cout << "wave arrival, h = " << h << " m: 1/3 of the step at t = " << arrival.Third
              << " s, d / sqrt(E / rho) = " << expected << " s (ratio " << arrival.Third / expected
              << "; d / sqrt((lambda + 2 mu) / rho) would be ratio "
              << std::sqrt((1 + nu) * (1 - 2 * nu) / (1 - nu)) << "); 1/2 of it " << lag
              << " s later, the Airy lag " << airyLag << " s" << std::endl;
    FRACTURE_CHECK_NEAR(arrival.Third / expected, 1.0, 0.01);
    FRACTURE_CHECK_NEAR(lag / airyLag, 1.0, 0.3);
    FRACTURE_CHECK(lag < lastLag);
    lastLag = lag;
  }
  // Scale: the arrival time goes as sqrt(rho / E). With the automatic step (a fixed fraction
  // of the stable step, itself h / c) the discrete problem is the same in units of h / c, so
  // the ratios hold to round-off; 1e-3 would still pass a step that did not scale exactly.
  const WaveArrival base = MeasureWaveArrival(40, 2, 0.01, d, E, rho);
  const WaveArrival dense = MeasureWaveArrival(40, 2, 0.01, d, E, 2.0 * rho);
  const WaveArrival stiff = MeasureWaveArrival(40, 2, 0.01, d, 4.0 * E, rho);
  std::cout << "wave arrival: twice the density " << dense.Third / base.Third
            << " times later (sqrt(2) = " << std::sqrt(2.0) << "), four times the stiffness "
            << stiff.Third / base.Third << " (0.5)" << std::endl;
  FRACTURE_CHECK_NEAR(dense.Third / base.Third, std::sqrt(2.0), 1e-3);
  FRACTURE_CHECK_NEAR(stiff.Third / base.Third, 0.5, 1e-3);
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

// A 2 cm block (undamped glass) set down on the ground and left 0.02 s to settle, then
// launched at v0 along the unit horizontal `direction`: how far its centre of mass slides,
// and when its velocity along `direction` first reaches zero (linear interpolation between
// steps). `across` is how far it went sideways; `after` the largest speed of its centre
// after that.
struct Slide
{
  double Distance = 0.0, Across = 0.0, StopTime = -1.0, After = 0.0;
};

Slide SlideBlock(double friction, double density, double v0, const double direction[2])
{
  const fracture_test::KuhnBox box(2, 2, 2, 0.01);
  SimulationSettings s = Glass();
  s.Density = density;
  s.Ground = true;
  s.Friction = friction;
  FractureSimulation sim(box.Points, box.Tets, s);
  auto centre = [&](double c[2])
  {
    c[0] = c[1] = 0.0;
    const std::vector<double>& x = sim.GetWorldPoints();
    for (std::size_t p = 0; p < x.size() / 3; ++p)
    {
      c[0] += sim.GetMasses()[p] * x[3 * p] / sim.GetTotalMass();
      c[1] += sim.GetMasses()[p] * x[3 * p + 1] / sim.GetTotalMass();
    }
  };
  auto speed = [&]()
  {
    double momentum[3];
    sim.ComputeMomentum(momentum);
    return (momentum[0] * direction[0] + momentum[1] * direction[1]) / sim.GetTotalMass();
  };
  while (sim.GetTime() < 0.02)
  {
    FRACTURE_CHECK(sim.Step().empty());
  }
  std::vector<double> v = sim.GetVelocities();
  for (std::size_t p = 0; p < v.size() / 3; ++p)
  {
    v[3 * p] += v0 * direction[0];
    v[3 * p + 1] += v0 * direction[1];
  }
  sim.SetVelocities(v);
  double start[2];
  centre(start);
  const double launch = sim.GetTime(), duration = v0 / (friction * 9.81);
  Slide slide;
  double before = speed(), then = launch;
  while (sim.GetTime() < launch + 1.3 * duration)
  {
    FRACTURE_CHECK(sim.Step().empty());
    const double now = speed();
    if (slide.StopTime < 0.0 && now <= 0.0)
    {
      slide.StopTime = then + (sim.GetTime() - then) * before / (before - now) - launch;
    }
    else if (slide.StopTime >= 0.0)
    {
      slide.After = std::max(slide.After, std::abs(now));
    }
    before = now;
    then = sim.GetTime();
  }
  double end[2];
  centre(end);
  slide.Distance = (end[0] - start[0]) * direction[0] + (end[1] - start[1]) * direction[1];
  slide.Across = (end[1] - start[1]) * direction[0] - (end[0] - start[0]) * direction[1];
  return slide;
}

void TestSlidingBlockStops()
{
  // A block resting on the ground, launched sideways: Coulomb friction decelerates it at
  // mu g, so it stops after v0 / (mu g) and v0^2 / (2 mu g), whatever its mass (density) or
  // direction. Tolerance 0.3 %: the friction impulse is mu times the normal impulse, which over
  // the slide is m g t up to the change of the vertical momentum (zero: the block starts
  // resting, the penalty contact settled); what is left is the step (dt / T = 1e-4, the stop
  // found between two steps) and the block's elastic shear under the friction
  // (mu rho g H / G = 6e-6 of its height, not 1e-4 of the distance). Measured: 1e-4.
  const double g = 9.81, v0 = 0.5, alongX[2] = { 1.0, 0.0 }, diagonal[2] = { 0.6, 0.8 };
  struct Case
  {
    double Friction, Density;
    const double* Direction;
  };
  double distanceAtGlassDensity = 0.0;
  for (const Case& c :
    { Case{ 0.5, 2500.0, alongX }, Case{ 0.5, 10000.0, alongX }, Case{ 0.25, 2500.0, diagonal } })
  {
    const Slide slide = SlideBlock(c.Friction, c.Density, v0, c.Direction);
    const double distance = v0 * v0 / (2.0 * c.Friction * g), time = v0 / (c.Friction * g);
    std::cout << "sliding block (mu = " << c.Friction << ", rho = " << c.Density << ", direction "
              << c.Direction[0] << " " << c.Direction[1] << "): stops after " << slide.Distance
              << " m (v0^2 / (2 mu g) = " << distance << "), " << slide.Across
              << " m sideways, at t = " << slide.StopTime << " s (v0 / (mu g) = " << time
              << "), then at most " << slide.After << " m/s" << std::endl;
    FRACTURE_CHECK_NEAR(slide.Distance / distance, 1.0, 3e-3);
    FRACTURE_CHECK_NEAR(slide.StopTime / time, 1.0, 3e-3);
    FRACTURE_CHECK(std::abs(slide.Across) < 3e-3 * distance);
    FRACTURE_CHECK(slide.After < 0.01 * v0); // it stays: static friction holds it
    if (c.Density == 10000.0)
    {
      // Four times the mass, the same distance (the step changed with the density).
      std::cout << "sliding block: four times the density slides "
                << slide.Distance / distanceAtGlassDensity << " times as far" << std::endl;
      FRACTURE_CHECK_NEAR(slide.Distance / distanceAtGlassDensity, 1.0, 3e-3);
    }
    if (c.Density == 2500.0 && c.Direction == alongX)
    {
      distanceAtGlassDensity = slide.Distance;
    }
  }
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
  auto neighboursBothCracked = [&](const FractureSimulation& sim)
  {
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

void TestCrackRunsBelowRayleighSpeed()
{
  // A bar held stretched by 0.3 % between clamped ends, notched across its top at mid-length
  // (the cells of one column in the top quarter removed) and relaxed (damped, fracture off) to
  // its static state, the stress concentrated at the notch root. Fracture then turns on with a
  // toughness halfway between the largest separation away from the notch and the one at its
  // root: a crack starts at the root and the stored energy drives it down through the bar.
  // Measured from the crack times of the nodes it opens: the crack reached every node it
  // opened after the first step's from a node it had opened before, at most at c_R, the
  // Rayleigh speed (Viktorov's closed form for nu = 0.25, computed here): some cracked b with
  // t_b < t_a and |X_a - X_b| <= c_R (t_a - t_b + dt). The dt: crack times are known only to
  // the step they fall in, so a crack tip at c_R may appear to have run one step's travel,
  // c_R dt (0.7 mm, an eighth of an edge), further. (Not every pair: the front across the bar's
  // two cells of thickness runs obliquely, its nodes 1.1 cm apart may open in one step.)
  // Without a limit the same crack runs several times faster than c_R: the check can fail.
  const int nx = 16, ny = 2, nz = 8;
  const double h = 0.005, length = nx * h, stretch = 0.003;
  const fracture_test::KuhnBox box(nx, ny, nz, h);
  std::vector<Id> tets;
  for (std::size_t t = 0; t < box.Tets.size() / 4; ++t)
  {
    const int cell = static_cast<int>(t / 6), i = cell % nx, k = cell / (nx * ny);
    if (i == nx / 2 && k >= nz - 2)
    {
      continue; // the notch, 1 cm deep in a 4 cm bar
    }
    tets.insert(tets.end(), &box.Tets[4 * t], &box.Tets[4 * t] + 4);
  }
  std::vector<char> fixed(box.Points.size() / 3, 0);
  for (std::size_t p = 0; p < fixed.size(); ++p)
  {
    fixed[p] = box.Points[3 * p] < 1e-9 || box.Points[3 * p] > length - 1e-9;
  }
  SimulationSettings s = WeightlessGlass();
  SimulationSettings damped = s;
  damped.Material.Psi = 1.5e4; // about critical for the bar's lowest stretching mode
  FractureSimulation relax(box.Points, tets, damped);
  relax.SetWorldPoints(StretchedAlongX(box.Points, 1.0 + stretch));
  relax.SetFixed(fixed);
  for (int i = 0; i < 300; ++i)
  {
    FRACTURE_CHECK(relax.Step().empty());
  }
  const std::vector<double> x = relax.GetWorldPoints();
  FRACTURE_CHECK(relax.ComputeEnergies().Kinetic < 1e-5 * relax.ComputeEnergies().Elastic);
  FractureSimulation probe(box.Points, tets, s);
  probe.SetWorldPoints(x);
  const std::vector<double> separation = NodeSeparations(probe);
  double away = 0.0, root = 0.0;
  for (std::size_t p = 0; p < separation.size(); ++p)
  {
    root = std::max(root, separation[p]);
    if (std::abs(box.Points[3 * p] - 0.5 * length) > 1.5 * h && !fixed[p])
    {
      away = std::max(away, separation[p]);
    }
  }
  s.Toughness = 0.5 * (away + root);
  const double mu = s.Material.Mu, cs = std::sqrt(mu / s.Density);
  const double rayleigh = cs * (0.862 + 1.14 * 0.25) / 1.25;
  for (double limit : { 0.0, std::numeric_limits<double>::infinity() })
  {
    s.MaximumCrackSpeed = limit; // 0: the default, the Rayleigh speed
    FractureSimulation sim(box.Points, tets, s);
    sim.SetWorldPoints(x);
    sim.SetFixed(fixed);
    std::vector<Id> fragments;
    double step = 0.0; // the longest step (it shrinks as cracked tets stretch)
    for (int i = 0; i < 400 &&
         (sim.GetNumberOfFractureEvents() == 0 || sim.GetMesh().ComputeFragments(fragments) < 2);
         ++i)
    {
      FRACTURE_CHECK(sim.Step().empty());
      step = std::max(step, sim.GetTimeStep());
    }
    const std::vector<double>& X = sim.GetMesh().GetMaterialPoints();
    std::vector<Id> cracked;
    std::vector<double> times;
    for (Id p = 0; p < sim.GetMesh().GetNumberOfPoints(); ++p)
    {
      if (std::isfinite(sim.GetCrackTime(p)))
      {
        cracked.push_back(p);
        times.push_back(sim.GetCrackTime(p));
      }
    }
    std::sort(times.begin(), times.end());
    const long distinct = std::unique(times.begin(), times.end()) - times.begin();
    // Per node the slowest way the crack could have come (the fastest is the speed it needed),
    // and how far below the root the crack ran.
    double fastest = 0.0, depth = 0.0;
    long violations = 0;
    for (Id a : cracked)
    {
      depth = std::max(depth, (nz - 2) * h - X[3 * a + 2]);
      if (sim.GetCrackTime(a) == times.front())
      {
        continue; // where the crack started
      }
      double slowest = std::numeric_limits<double>::infinity();
      bool reached = false;
      for (Id b : cracked)
      {
        const double dt = sim.GetCrackTime(a) - sim.GetCrackTime(b);
        const double distance = std::sqrt((X[3 * a] - X[3 * b]) * (X[3 * a] - X[3 * b]) +
          (X[3 * a + 1] - X[3 * b + 1]) * (X[3 * a + 1] - X[3 * b + 1]) +
          (X[3 * a + 2] - X[3 * b + 2]) * (X[3 * a + 2] - X[3 * b + 2]));
        if (dt > 0.0)
        {
          slowest = std::min(slowest, distance / dt);
          reached = reached || distance <= rayleigh * (dt + step) * (1.0 + 1e-12);
        }
      }
      fastest = std::max(fastest, slowest);
      violations += !reached;
    }
    std::cout << "crack from a notch, crack speed limit " << (limit > 0.0 ? "none" : "default")
              << " (" << sim.GetCrackSpeed() << " m/s): " << cracked.size() << " nodes cracked at "
              << distinct << " times, " << depth << " m below the root; the fastest node "
              << fastest << " m/s, Rayleigh speed " << rayleigh << " m/s, " << violations
              << " nodes reached faster (with one step's travel)" << std::endl;
    if (limit == 0.0)
    {
      FRACTURE_CHECK_NEAR(sim.GetCrackSpeed() / rayleigh, 1.0, 1e-12);
      FRACTURE_CHECK(violations == 0);
      FRACTURE_CHECK(distinct >= 4); // not vacuous: the crack ran over several steps
      FRACTURE_CHECK(depth >= 3.0 * h);
    }
    else
    {
      FRACTURE_CHECK(violations > 0);
      FRACTURE_CHECK(fastest > 2.0 * rayleigh);
    }
  }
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
  auto stress = [&](const fracture::ElasticMaterial& m)
  { return (1.0 + eps) * (m.Lambda + 2.0 * m.Mu) * 0.5 * ((1.0 + eps) * (1.0 + eps) - 1.0); };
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
              << "): " << cracked << " nodes cracked, " << crackedOnlyRight
              << " right of the interface" << std::endl;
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
  // Pieces the splits left joined at a node or along an edge came apart there: no node of
  // the mesh is pinched any more (a copy of it has none to separate).
  fracture::FractureSplit copy = sim.GetMesh();
  std::vector<Id> all(copy.GetNumberOfPoints());
  std::iota(all.begin(), all.end(), Id{ 0 });
  const std::size_t left = copy.SeparatePinchedNodes(all).size();
  std::cout << "torn bar: " << sim.GetNumberOfPinchedNodes() << " pinched nodes separated, " << left
            << " left" << std::endl;
  FRACTURE_CHECK(sim.GetNumberOfPinchedNodes() > 0);
  FRACTURE_CHECK(left == 0);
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
  std::cout << "notched bar: first crack at t = " << run.FirstCrackTime
            << " s, x = " << run.FirstCrackX << ", apart at t = " << run.BreakTime << " s, "
            << run.Events << " fracture events, " << run.Fragments << " fragments" << std::endl;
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
  auto throwsWith = [&](const SimulationSettings& s, const std::vector<Id>& tets, const char* text)
  {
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
  s = Glass();
  s.StiffStepFraction = std::numeric_limits<double>::quiet_NaN();
  FRACTURE_CHECK(throwsWith(s, box.Tets, "stiff step fraction"));
  s = Glass();
  s.ContactSeparationSpeed = -1.0;
  FRACTURE_CHECK(throwsWith(s, box.Tets, "contact separation speed"));
  std::vector<Id> inverted = box.Tets;
  std::swap(inverted[0], inverted[1]);
  FRACTURE_CHECK(throwsWith(Glass(), inverted, "tet 0 has negative volume"));
}
}

int main()
{
  TestFreeFall();
  TestVibratingBar();
  TestVibratingBarPeriod();
  TestWaveArrival();
  TestGround();
  TestSlidingBlockStops();
  TestUniformPushNeverFractures();
  TestFractureTestIsExact();
  TestCrackSpeedIsLimited();
  TestCrackRunsBelowRayleighSpeed();
  TestHeterogeneousBar();
  TestSplitsConserve();
  TestBrokenBridgesAreRemoved();
  TestNotchedBarBreaksInTwo();
  TestBlowUpIsReported();
  TestBadSettings();
  return FRACTURE_TEST_RESULT();
}
