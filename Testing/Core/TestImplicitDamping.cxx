// The implicit damping of FractureSimulation against numbers known without it: a damped bar's
// first mode decays at the analytic rate at steps 10 and 50 times the explicit viscous limit,
// halving the solve's tolerance changes nothing visible, the energy never grows, rigid motion
// is not damped (a stretching motion is), undamped runs are symplectic Euler bit for bit, and
// the contact's spring is the same whichever way the damping is integrated; stiff tets
// integrated implicitly follow backward Euler.
#include "FractureSimulation.h"
#include "KernelTest.h"
#include "KuhnBox.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

using fracture::FractureSimulation;
using fracture::SimulationSettings;

namespace
{
const double Pi = std::acos(-1.0);

// A thin bar along x (n cubes of 1 cm) with lambda = 0 and phi = 0, so that a longitudinal
// motion stays uniaxial with no lateral stress: rho u_tt = E u_xx + 2 psi u_xxt, E = 2 mu.
struct DampedBar
{
  static constexpr int Cells = 50;
  static constexpr double H = 0.01, Rho = 1000.0, Young = 1e6, Psi = 3000.0;
  fracture_test::KuhnBox Box{ Cells, 1, 1, H };
  double Length() const { return Cells * H; }

  SimulationSettings Settings(bool implicit, double step) const
  {
    SimulationSettings s;
    s.Material.Lambda = 0.0;
    s.Material.Mu = 0.5 * Young;
    s.Material.Psi = Psi;
    s.Density = Rho;
    s.Gravity[2] = 0.0;
    s.MinimumStepFraction = 0.0;
    s.ImplicitDamping = implicit;
    s.TimeStep = step;
    return s;
  }

  // Set into its first free-free mode u = A cos(pi x / L), at rest.
  void Excite(FractureSimulation& sim, double amplitude) const
  {
    std::vector<double> x = this->Box.Points;
    for (std::size_t p = 0; p < x.size() / 3; ++p)
    {
      x[3 * p] += amplitude * std::cos(Pi * x[3 * p] / this->Length());
    }
    sim.SetWorldPoints(x);
  }

  // The mode's amplitude: the mass-weighted projection of u_x on cos(pi x / L).
  double Mode(const FractureSimulation& sim) const
  {
    const std::vector<double>& x = sim.GetWorldPoints();
    double projection = 0.0, norm = 0.0;
    for (std::size_t p = 0; p < x.size() / 3; ++p)
    {
      const double c = std::cos(Pi * this->Box.Points[3 * p] / this->Length());
      projection += sim.GetMasses()[p] * (x[3 * p] - this->Box.Points[3 * p]) * c;
      norm += sim.GetMasses()[p] * c * c;
    }
    return projection / norm;
  }
};

// Staggered energy U(x_n) + 1/2 sum m v_{n-1/2} . v_{n+1/2}, which leapfrog keeps exactly for
// a linear undamped system: one step, returning it at the step's start.
double StepWithStaggeredEnergy(FractureSimulation& sim)
{
  const double elastic = sim.ComputeEnergies().Elastic;
  const std::vector<double> before = sim.GetVelocities();
  FRACTURE_CHECK(sim.Step().empty());
  double kinetic = 0.0;
  for (std::size_t i = 0; i < before.size(); ++i)
  {
    kinetic += 0.5 * sim.GetMasses()[i / 3] * before[i] * sim.GetVelocities()[i];
  }
  return elastic + kinetic;
}

void TestDampedBarDecaysAtTheAnalyticRate()
{
  const DampedBar bar;
  // The explicit scheme's viscous limit and the elastic limit of the implicit one.
  const double viscous =
    FractureSimulation(bar.Box.Points, bar.Box.Tets, bar.Settings(false, 0.0)).GetStableTimeStep();
  const double elastic =
    FractureSimulation(bar.Box.Points, bar.Box.Tets, bar.Settings(true, 0.0)).GetStableTimeStep();
  std::cout << "damped bar: viscous limit " << viscous << " s, elastic limit " << elastic << " s ("
            << elastic / viscous << "x)" << std::endl;
  FRACTURE_CHECK(50.0 * viscous < 0.9 * elastic); // both steps below are stable elastically

  const double k = Pi / bar.Length();
  const double omega0 = k * std::sqrt(DampedBar::Young / DampedBar::Rho);
  const double gamma = DampedBar::Psi * k * k / DampedBar::Rho; // (2 psi) k^2 / (2 rho)
  const double omegaD = std::sqrt(omega0 * omega0 - gamma * gamma);
  const double amplitude = 1e-4 * bar.Length();
  std::vector<double> endPositions[2];
  for (const double factor : { 10.0, 50.0 })
  {
    for (const double tolerance : { 1e-4, 5e-5 })
    {
      SimulationSettings s = bar.Settings(true, factor * viscous);
      s.DampingTolerance = tolerance;
      FractureSimulation sim(bar.Box.Points, bar.Box.Tets, s);
      bar.Excite(sim, amplitude);
      // Extremes of q(t) lie at t_n = n pi / omega_d, |q(t_n)| = A exp(-gamma t_n): fit
      // log |q| at the sampled extremes (refined by a parabola through three samples).
      std::vector<double> t, q;
      double previousEnergy = StepWithStaggeredEnergy(sim), highestRise = 0.0;
      const double initialEnergy = previousEnergy;
      while (sim.GetTime() < 2.5 * Pi / omegaD)
      {
        t.push_back(sim.GetTime());
        q.push_back(bar.Mode(sim));
        const double energy = StepWithStaggeredEnergy(sim);
        highestRise = std::max(highestRise, energy - previousEnergy);
        previousEnergy = energy;
      }
      double sumT = 0.0, sumL = 0.0, sumTT = 0.0, sumTL = 0.0;
      int extremes = 0;
      for (std::size_t i = 1; i + 1 < q.size(); ++i)
      {
        if ((q[i] - q[i - 1]) * (q[i + 1] - q[i]) < 0.0)
        {
          const double a = 0.5 * (q[i + 1] - 2.0 * q[i] + q[i - 1]),
                       b = 0.5 * (q[i + 1] - q[i - 1]);
          const double shift = -b / (2.0 * a); // in steps, within (-1, 1)
          const double dt = t[i + 1] - t[i];
          const double te = t[i] + shift * dt, qe = q[i] + b * shift + a * shift * shift;
          sumT += te;
          sumL += std::log(std::abs(qe));
          sumTT += te * te;
          sumTL += te * std::log(std::abs(qe));
          ++extremes;
        }
      }
      const double slope = (extremes * sumTL - sumT * sumL) / (extremes * sumTT - sumT * sumT);
      std::cout << "  step " << factor << "x viscous limit, tolerance " << tolerance << ": "
                << sim.GetNumberOfSteps() << " steps, " << sim.GetDampingIterations()
                << " CG iterations, " << extremes << " extremes, decay rate " << -slope
                << " (analytic " << gamma << "), largest energy rise per step "
                << highestRise / initialEnergy << " of the initial" << std::endl;
      FRACTURE_CHECK(extremes >= 2);
      FRACTURE_CHECK_NEAR(-slope, gamma, 0.02 * gamma);
      FRACTURE_CHECK(highestRise <= 1e-9 * initialEnergy); // the energy never grows
      FRACTURE_CHECK(previousEnergy < 0.01 * initialEnergy);
      if (factor == 50.0)
      {
        endPositions[tolerance < 1e-4 ? 1 : 0] = sim.GetWorldPoints();
      }
    }
  }
  // Halving the tolerance changes nothing visible: positions agree to a tiny fraction of the
  // vibration's amplitude.
  double largest = 0.0;
  for (std::size_t i = 0; i < endPositions[0].size(); ++i)
  {
    largest = std::max(largest, std::abs(endPositions[0][i] - endPositions[1][i]));
  }
  std::cout << "  tolerance halved: positions move by " << largest / amplitude
            << " of the amplitude" << std::endl;
  FRACTURE_CHECK(largest < 1e-4 * amplitude);
}

void TestRigidMotionIsNotDamped()
{
  // A cube spinning about z and drifting, heavily damped, no gravity: the damping stress
  // vanishes for rigid motion (F^T dF/dt skew), so the kinetic energy stays; the same cube
  // stretching at the same kinetic energy loses most of it.
  const fracture_test::KuhnBox box(4, 4, 4, 0.025);
  SimulationSettings s;
  s.Material = fracture::MaterialFromYoungPoisson(1e8, 0.25);
  s.Material.Psi = 2e5;
  s.Material.Phi = 1e5;
  s.Density = 2500.0;
  s.Gravity[2] = 0.0;
  const std::size_t n = box.Points.size() / 3;
  std::vector<double> spin(3 * n), stretch(3 * n);
  const double omega = 20.0, centre = 0.05;
  for (std::size_t p = 0; p < n; ++p)
  {
    const double x = box.Points[3 * p] - centre, y = box.Points[3 * p + 1] - centre;
    spin[3 * p] = -omega * y + 0.3;
    spin[3 * p + 1] = omega * x;
    spin[3 * p + 2] = 0.1;
    stretch[3 * p] = omega * x;
    stretch[3 * p + 1] = omega * y;
  }
  double kept[2];
  for (int motion = 0; motion < 2; ++motion)
  {
    FractureSimulation sim(box.Points, box.Tets, s);
    sim.SetVelocities(motion == 0 ? spin : stretch);
    const double start = sim.ComputeEnergies().Kinetic;
    while (sim.GetTime() < 0.25 * Pi / omega) // a quarter turn
    {
      FRACTURE_CHECK(sim.Step().empty());
    }
    const FractureSimulation::Energies e = sim.ComputeEnergies();
    kept[motion] = (e.Kinetic + e.Elastic) / start;
    double momentum[3];
    sim.ComputeMomentum(momentum);
    if (motion == 0)
    {
      const double mass = sim.GetTotalMass();
      FRACTURE_CHECK_NEAR(momentum[0], 0.3 * mass, 1e-9 * mass);
      FRACTURE_CHECK_NEAR(momentum[2], 0.1 * mass, 1e-9 * mass);
    }
    std::cout << (motion == 0 ? "spinning" : "stretching") << " cube: " << sim.GetNumberOfSteps()
              << " steps, keeps " << kept[motion] << " of its energy" << std::endl;
  }
  FRACTURE_CHECK(kept[0] > 0.999);
  FRACTURE_CHECK(kept[1] < 0.5);
}

void TestUndampedIsSymplecticEuler()
{
  // Without damping, implicit or explicit damping take the same path: bit for bit.
  const fracture_test::KuhnBox box(6, 2, 2, 0.02);
  SimulationSettings s;
  s.Material = fracture::MaterialFromYoungPoisson(1e8, 0.25);
  s.Density = 2500.0;
  std::vector<double> x = box.Points;
  for (std::size_t p = 0; p < x.size() / 3; ++p)
  {
    x[3 * p + 2] += 1e-4 * std::sin(20.0 * x[3 * p]);
  }
  std::vector<double> end[2];
  for (int implicit = 0; implicit < 2; ++implicit)
  {
    s.ImplicitDamping = implicit == 1;
    FractureSimulation sim(box.Points, box.Tets, s);
    sim.SetWorldPoints(x);
    for (int i = 0; i < 200; ++i)
    {
      FRACTURE_CHECK(sim.Step().empty());
    }
    FRACTURE_CHECK(sim.GetDampingIterations() == 0);
    end[implicit] = sim.GetWorldPoints();
  }
  FRACTURE_CHECK(end[0] == end[1]);
}

void TestFixedTetsDoNotSetTheStep()
{
  // A bar whose first cube is squashed flat (a stiff, tiny-step region) and clamped: once its
  // nodes are fixed, the step is the rest of the bar's.
  fracture_test::KuhnBox box(6, 1, 1, 0.02);
  std::vector<char> fixed(box.Points.size() / 3, 0);
  for (std::size_t p = 0; p < fixed.size(); ++p)
  {
    if (box.Points[3 * p] < 0.03)
    {
      box.Points[3 * p] *= 0.1; // the first cube 2 mm long, the second 2.8 cm
      fixed[p] = box.Points[3 * p] < 0.005;
    }
  }
  SimulationSettings s;
  s.Material = fracture::MaterialFromYoungPoisson(1e8, 0.25);
  s.Density = 2500.0;
  s.MinimumStepFraction = 0.0;
  FractureSimulation sim(box.Points, box.Tets, s);
  const double free = sim.GetStableTimeStep();
  sim.SetFixed(fixed);
  const double clamped = sim.GetStableTimeStep();
  std::cout << "squashed bar: step " << free << " s free, " << clamped << " s clamped" << std::endl;
  FRACTURE_CHECK(clamped > 5.0 * free);
  FRACTURE_CHECK_NEAR(sim.GetTimeStep(), s.CourantNumber * clamped, 1e-15);
  FRACTURE_CHECK(clamped >= sim.GetMinimumTetStep()); // at least the smallest moving tet's
  FRACTURE_CHECK(sim.Step().empty());
  FRACTURE_CHECK(sim.GetTimeStep() > 5.0 * s.CourantNumber * free); // the step kept it
}
}

// A thin layer among thick tets, as splits leave them: the second cubes along x 1 mm long,
// the others 1 cm.
fracture_test::KuhnBox ThinLayer(double cube = 0.01)
{
  fracture_test::KuhnBox box(5, 2, 2, cube);
  for (std::size_t p = 0; p < box.Points.size() / 3; ++p)
  {
    double& x = box.Points[3 * p];
    x = x < 1.5 * cube ? x : x - (cube - 0.001); // x = 2 cube -> cube + 1 mm, the others follow
  }
  return box;
}

SimulationSettings ThinLayerSettings()
{
  SimulationSettings s;
  s.Material = fracture::MaterialFromYoungPoisson(1e8, 0.3);
  s.Density = 2500.0;
  s.Gravity[2] = 0.0;
  s.CourantNumber = 0.99;
  s.FragmentContact = false; // no penalty spring in the bound: elasticity alone
  return s;
}

// An isotropic form at the reference shape, assembled: K_ij = V (a lambda b^T + mu b a^T +
// mu (a . b) I) per tet with a, b the gradients of N_i, N_j: the linear elastic stiffness for
// (lambda, mu), the damping matrix for (phi, psi). Also the lumped masses rho V / 4.
Eigen::MatrixXd AssembleIsotropic(
  const fracture_test::KuhnBox& box, double lambda, double mu, double rho, Eigen::VectorXd& mass)
{
  const int n = static_cast<int>(box.Points.size() / 3);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  mass = Eigen::VectorXd::Zero(3 * n);
  for (std::size_t t = 0; t < box.Tets.size() / 4; ++t)
  {
    const std::int64_t* v = &box.Tets[4 * t];
    Eigen::Matrix3d Dm;
    for (int c = 0; c < 3; ++c)
    {
      for (int i = 0; i < 3; ++i)
      {
        Dm(i, c) = box.Points[3 * v[c + 1] + i] - box.Points[3 * v[0] + i];
      }
    }
    const double volume = Dm.determinant() / 6.0;
    const Eigen::Matrix3d inverse = Dm.inverse();
    Eigen::Vector3d grad[4];
    grad[0] = -inverse.colwise().sum().transpose();
    for (int k = 1; k < 4; ++k)
    {
      grad[k] = inverse.row(k - 1).transpose();
    }
    for (int i = 0; i < 4; ++i)
    {
      mass.segment<3>(3 * v[i]).array() += rho * volume / 4.0;
      for (int j = 0; j < 4; ++j)
      {
        K.block<3, 3>(3 * v[i], 3 * v[j]) += volume *
          (lambda * grad[i] * grad[j].transpose() + mu * grad[j] * grad[i].transpose() +
            mu * grad[i].dot(grad[j]) * Eigen::Matrix3d::Identity());
      }
    }
  }
  return K;
}

void TestStepBoundsTheHighestFrequency()
{
  // The step's frequency bound must hold (the step at most 2 / omega_max of the assembled
  // M^-1 K, by Eigen) and must not be the thin tets' own: their nodes also carry the thick
  // neighbours' mass.
  const fracture_test::KuhnBox box = ThinLayer();
  const SimulationSettings s = ThinLayerSettings();
  FractureSimulation sim(box.Points, box.Tets, s);
  const int n = static_cast<int>(box.Points.size() / 3);
  Eigen::VectorXd mass;
  const Eigen::MatrixXd K =
    AssembleIsotropic(box, s.Material.Lambda, s.Material.Mu, s.Density, mass);
  const Eigen::VectorXd scale = mass.cwiseSqrt().cwiseInverse();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> modes(scale.asDiagonal() * K * scale.asDiagonal());
  const double omega = std::sqrt(modes.eigenvalues().maxCoeff());
  // Gershgorin's bound by blocks of the assembled matrix, max_i (1/m_i) sum_j |K_ij|_2: the
  // simulation's per-tet sums can only be larger (triangle inequality), so its step smaller.
  double gershgorin = 0.0;
  for (int i = 0; i < n; ++i)
  {
    double row = 0.0;
    for (int j = 0; j < n; ++j)
    {
      row += K.block<3, 3>(3 * i, 3 * j).operatorNorm();
    }
    gershgorin = std::max(gershgorin, row / mass(3 * i));
  }
  const double step = sim.GetStableTimeStep(), thinnest = sim.GetMinimumTetStep();
  std::cout << "thin layer: smallest tet's step " << thinnest << " s, the step's bound " << step
            << " s, the assembled matrix's Gershgorin step " << 2.0 / std::sqrt(gershgorin)
            << " s, the exact limit 2 / omega_max " << 2.0 / omega << " s" << std::endl;
  FRACTURE_CHECK(step <= 2.0 / std::sqrt(gershgorin) && 2.0 / std::sqrt(gershgorin) <= 2.0 / omega);
  FRACTURE_CHECK(step > 0.7 * 2.0 / std::sqrt(gershgorin)); // and not much smaller
  FRACTURE_CHECK(step > 3.0 * thinnest);

  // At 0.99 of that bound, the fastest mode itself stays bounded (no growth over 4000 steps).
  const Eigen::VectorXd fastest = scale.asDiagonal() * modes.eigenvectors().col(3 * n - 1);
  std::vector<double> x = box.Points;
  const double amplitude = 1e-7 / fastest.cwiseAbs().maxCoeff();
  for (int i = 0; i < 3 * n; ++i)
  {
    x[i] += amplitude * fastest(i);
  }
  sim.SetWorldPoints(x);
  // The automatic step: the bound wobbles with the vibration, and a step that followed it
  // every step would pump energy into the mode (by 2.7 % per 500 steps, before the step kept
  // still within 10 % of the bound).
  double early = 0.0, late = 0.0;
  for (int i = 0; i < 4000; ++i)
  {
    FRACTURE_CHECK(sim.Step().empty());
    double& largest = i < 500 ? early : late;
    largest = std::max(largest, sim.ComputeEnergies().Total());
  }
  std::cout << "  fastest mode at 0.99 of the bound: largest energy, steps 0-500 " << early
            << " J, steps 500-4000 " << late << " J" << std::endl;
  FRACTURE_CHECK(early > 0.0 && late <= 1.001 * early);
}

void TestImplicitDampingSteadiesTheStep()
{
  // A 1 mm layer between 4 cm cubes, damped (psi = 1000 Pa s): with the damping implicit the
  // scheme is stable exactly while 4 M + 2 dt C - dt^2 K is positive semi-definite, which a
  // damping that resists the fast modes allows beyond the undamped limit 2 / omega_max. The
  // automatic step must meet that condition (assembled C and K, by Eigen) and take the
  // damping's credit. (Cubes of 4 cm, not 1 cm: the step's cap, the median tet's elastic step,
  // then lies above the credited step, so that the credit itself is tested.)
  const fracture_test::KuhnBox box = ThinLayer(0.04);
  SimulationSettings s = ThinLayerSettings();
  s.ImplicitStiffTets = false; // the credit alone (stiff tets: TestStiffTetsAreImplicit)
  const double undamped = FractureSimulation(box.Points, box.Tets, s).GetStableTimeStep();
  s.Material.Psi = 1000.0;
  FractureSimulation sim(box.Points, box.Tets, s);
  Eigen::VectorXd mass;
  const Eigen::MatrixXd K =
    AssembleIsotropic(box, s.Material.Lambda, s.Material.Mu, s.Density, mass);
  const Eigen::MatrixXd C = AssembleIsotropic(box, s.Material.Phi, s.Material.Psi, s.Density, mass);
  const Eigen::MatrixXd M = mass.asDiagonal();
  auto stable = [&](double dt)
  {
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(4.0 * M + 2.0 * dt * C - dt * dt * K)
             .eigenvalues()
             .minCoeff() >= -1e-9 * M.maxCoeff();
  };
  double low = 0.0, high = 1e-3; // the exact limit, by bisection
  for (int i = 0; i < 60; ++i)
  {
    (stable(0.5 * (low + high)) ? low : high) = 0.5 * (low + high);
  }
  const double step = sim.GetStableTimeStep();
  std::cout << "damped thin layer: the step's bound " << step << " s (undamped " << undamped
            << " s), the exact limit " << low << " s" << std::endl;
  FRACTURE_CHECK(stable(step) && step <= low);
  FRACTURE_CHECK(step > 1.4 * undamped); // the credit pays (1.52 times)
  FRACTURE_CHECK(!stable(1.05 * low));

  // At the automatic step, random velocities die out: no mode grows.
  std::vector<double> v(box.Points.size());
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    v[i] = std::sin(12.9898 * static_cast<double>(i)) * 1e-3;
  }
  sim.SetVelocities(v);
  const double first = sim.ComputeEnergies().Total();
  double late = 0.0;
  for (int i = 0; i < 2000; ++i)
  {
    FRACTURE_CHECK(sim.Step().empty());
    late = i < 1500 ? 0.0 : std::max(late, sim.ComputeEnergies().Total());
  }
  std::cout << "  at " << sim.GetTimeStep() << " s: energy " << first << " J, at most " << late
            << " J in steps 1500-2000" << std::endl;
  FRACTURE_CHECK(late < 0.01 * first);
}

// St. Venant-Kirchhoff nodal forces of every tet at positions x, with the strain-rate stress of
// velocities v (3 per point each), written out here on their own: f_k = -V0 F S Dm^-T e_k.
Eigen::VectorXd StVenantKirchhoffForces(const fracture_test::KuhnBox& box,
  const SimulationSettings& s, const Eigen::VectorXd& x, const Eigen::VectorXd& v)
{
  Eigen::VectorXd f = Eigen::VectorXd::Zero(x.size());
  const fracture::ElasticMaterial& m = s.Material;
  for (std::size_t t = 0; t < box.Tets.size() / 4; ++t)
  {
    const std::int64_t* ids = &box.Tets[4 * t];
    Eigen::Matrix3d Dm, Ds, Vs;
    for (int c = 0; c < 3; ++c)
    {
      for (int i = 0; i < 3; ++i)
      {
        Dm(i, c) = box.Points[3 * ids[c + 1] + i] - box.Points[3 * ids[0] + i];
        Ds(i, c) = x(3 * ids[c + 1] + i) - x(3 * ids[0] + i);
        Vs(i, c) = v(3 * ids[c + 1] + i) - v(3 * ids[0] + i);
      }
    }
    const double volume = Dm.determinant() / 6.0;
    const Eigen::Matrix3d inverse = Dm.inverse(), I = Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d F = Ds * inverse, E = 0.5 * (F.transpose() * F - I);
    const Eigen::Matrix3d R = F.transpose() * (Vs * inverse);
    const Eigen::Matrix3d S = m.Lambda * E.trace() * I + 2.0 * m.Mu * E + m.Phi * R.trace() * I +
      m.Psi * (R + R.transpose());
    const Eigen::Matrix3d H = -volume * F * S * inverse.transpose();
    for (int c = 0; c < 3; ++c)
    {
      f.segment<3>(3 * ids[c + 1]) += H.col(c);
      f.segment<3>(3 * ids[0]) -= H.col(c);
    }
  }
  return f;
}

void TestImplicitDampingSteadiesStretchedTets()
{
  // The damped layer stretched 2.5 times along x: the geometric stiffness, which the damping
  // does not resist, now counts (a bound that credited it, or dropped the cap 2 / sqrt(other)
  // of ImplicitlyDampedStep, fails here). The step chosen there must still meet the exact condition
  // 4 M + 2 dt C - dt^2 K >= 0, with K the tangent stiffness and C the damping matrix of the
  // stretched layer (central differences and unit velocities of the forces written above).
  const fracture_test::KuhnBox box = ThinLayer();
  SimulationSettings s = ThinLayerSettings();
  s.Material.Psi = 1000.0;
  s.ImplicitStiffTets = false; // every tet explicit, each with its credit
  FractureSimulation sim(box.Points, box.Tets, s);
  const int n = static_cast<int>(box.Points.size());
  Eigen::VectorXd x(n), zero = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i)
  {
    x(i) = box.Points[i] * (i % 3 == 0 ? 2.5 : 1.0);
  }
  sim.SetWorldPoints(std::vector<double>(x.data(), x.data() + n));
  FRACTURE_CHECK(sim.Step().empty());
  const double bound = sim.GetTimeStep() / s.CourantNumber;
  Eigen::MatrixXd K(n, n), C(n, n);
  const double h = 1e-7 * DampedBar::H;
  for (int j = 0; j < n; ++j)
  {
    Eigen::VectorXd plus = x, minus = x, unit = zero;
    plus(j) += h;
    minus(j) -= h;
    unit(j) = 1.0;
    K.col(j) = -(StVenantKirchhoffForces(box, s, plus, zero) -
                 StVenantKirchhoffForces(box, s, minus, zero)) /
      (2.0 * h);
    C.col(j) = -StVenantKirchhoffForces(box, s, x, unit) + StVenantKirchhoffForces(box, s, x, zero);
  }
  K = 0.5 * (K + K.transpose());
  Eigen::VectorXd mass;
  AssembleIsotropic(box, 0.0, 0.0, s.Density, mass);
  const Eigen::MatrixXd M = mass.asDiagonal();
  const double lowest =
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(4.0 * M + 2.0 * bound * C - bound * bound * K)
      .eigenvalues()
      .minCoeff();
  std::cout << "stretched damped layer: the step's bound " << bound
            << " s; lowest eigenvalue of 4 M + 2 dt C - dt^2 K " << lowest << " (of 4 M "
            << 4.0 * mass.minCoeff() << ")" << std::endl;
  FRACTURE_CHECK(lowest >= -1e-6 * mass.maxCoeff());
}

// A damped box (the bowls' material) resting on the ground under gravity, the penalty spring
// chosen automatically: the damping integrated implicitly or explicitly, the spring is the same
// (set at the implicit damping's first step) and the box settles at the spring's static depth
// M g / (k sum of its bottom nodes' masses).
void TestContactIsTheSameEitherWay()
{
  // Its middle layer of cubes squashed to 2 mm, so that the damping's credit, not the median
  // tet's elastic step, decides the implicit step the spring is set at.
  fracture_test::KuhnBox box(4, 4, 3, 0.01);
  for (std::size_t p = 0; p < box.Points.size() / 3; ++p)
  {
    double& z = box.Points[3 * p + 2];
    z = z <= 0.01 ? z : 0.01 + 0.2 * std::min(z - 0.01, 0.01) + std::max(z - 0.02, 0.0);
  }
  double stiffness[2] = { 0.0, 0.0 };
  for (const bool implicit : { true, false })
  {
    SimulationSettings s;
    s.Material.Lambda = 2.65e6;
    s.Material.Mu = 3.97e6;
    s.Material.Phi = 264.0;
    s.Material.Psi = 397.0;
    s.Density = 1013.0;
    s.Ground = true;
    s.MinimumStepFraction = 0.0;
    s.ImplicitDamping = implicit;
    FractureSimulation sim(box.Points, box.Tets, s);
    const double k = sim.GetContactStiffness();
    while (sim.GetTime() < 0.05)
    {
      FRACTURE_CHECK(sim.Step().empty());
    }
    double bottomMass = 0.0, depth = 0.0, fastest = 0.0;
    const std::vector<double>& x = sim.GetWorldPoints();
    for (std::size_t p = 0; p < x.size() / 3; ++p)
    {
      if (box.Points[3 * p + 2] == 0.0)
      {
        bottomMass += sim.GetMasses()[p];
        depth += -x[3 * p + 2] * sim.GetMasses()[p];
      }
      for (int i = 0; i < 3; ++i)
      {
        fastest = std::max(fastest, std::abs(sim.GetVelocities()[3 * p + i]));
      }
    }
    depth /= bottomMass;
    const double expected = sim.GetTotalMass() * 9.81 / (k * bottomMass);
    std::cout << "  damping " << (implicit ? "implicit" : "explicit") << ": step "
              << sim.GetTimeStep() << " s, spring " << k << " /s^2, mass-weighted depth " << depth
              << " m (static " << expected << "), fastest node " << fastest << " m/s\n";
    FRACTURE_CHECK_NEAR(depth, expected, 0.02 * expected);
    FRACTURE_CHECK(fastest < 1e-3);
    stiffness[implicit ? 0 : 1] = k;
  }
  FRACTURE_CHECK(stiffness[0] > 0.0 && stiffness[0] == stiffness[1]);
}

// Stiff tets integrated implicitly (SimulationSettings::ImplicitStiffTets): a tet that cannot
// keep the step the others allow has its elasticity in the damping solve, linearised, which is
// backward Euler for its modes: (M + dt C + dt^2 K) v+ = M v + dt f(x) - ... per unit mass of a
// mode, v+ = (v - dt w^2 x) / (1 + dt c + dt^2 w^2), x+ = x + dt v+.
void TestStiffTetsAreImplicit()
{
  // A regular tet of 1 cm beside one of 10 cm (apart): the median tet, the large one, sets the
  // step, 16 times the small one's undamped limit. The small one's dilation is a mode of its
  // stiffness and damping alike (phi / lambda = psi / mu = theta), with w^2 = 3 (3 lambda +
  // 2 mu) / (rho R^2) (R the distance of a vertex from the centre) and c = theta w^2; theta is
  // chosen for a damping ratio of 1/2, so that the mode still rings.
  const double lambda = 2e6, mu = 1e6, rho = 1000.0, small = 0.01;
  std::vector<double> points;
  const double corners[4][3] = { { 1, 1, 1 }, { 1, -1, -1 }, { -1, 1, -1 }, { -1, -1, 1 } };
  for (double size : { 0.1, small })
  {
    const double offset = size == small ? 1.0 : 0.0; // a metre apart
    for (const auto& c : corners)
    {
      for (int i = 0; i < 3; ++i)
      {
        points.push_back(offset + c[i] * size / std::sqrt(8.0)); // edge = size
      }
    }
  }
  const std::vector<FractureSimulation::Id> tets = { 0, 2, 1, 3, 4, 6, 5, 7 };
  const double R2 = 3.0 * small * small / 8.0;
  const double w2 = 3.0 * (3.0 * lambda + 2.0 * mu) / (rho * R2), theta = 1.0 / std::sqrt(w2);
  auto settings = [&](bool stiff)
  {
    SimulationSettings s;
    s.Material.Lambda = lambda;
    s.Material.Mu = mu;
    s.Material.Phi = theta * lambda;
    s.Material.Psi = theta * mu;
    s.Density = rho;
    s.Gravity[2] = 0.0;
    s.FragmentContact = false;
    s.DampingTolerance = 1e-12;
    s.ImplicitStiffTets = stiff;
    return s;
  };
  const double epsilon0 = 1e-6;
  std::vector<double> x = points;
  for (int k = 4; k < 8; ++k)
  {
    for (int i = 0; i < 3; ++i)
    {
      x[3 * k + i] = 1.0 + (1.0 + epsilon0) * (points[3 * k + i] - 1.0);
    }
  }
  auto dilation = [&](const FractureSimulation& sim)
  {
    const std::vector<double>& now = sim.GetWorldPoints();
    double projection = 0.0;
    for (int k = 4; k < 8; ++k)
    {
      for (int i = 0; i < 3; ++i)
      {
        projection += (now[3 * k + i] - 1.0) * (points[3 * k + i] - 1.0);
      }
    }
    return projection / (4.0 * R2) - 1.0;
  };
  FractureSimulation explicitTets(points, tets, settings(false));
  FractureSimulation sim(points, tets, settings(true));
  sim.SetWorldPoints(x);
  // Backward Euler takes the mode down by about (1 + dt c + dt^2 w^2) per step: three steps.
  double mode = epsilon0, rate = 0.0, worst = 0.0;
  for (int n = 0; n < 3; ++n)
  {
    FRACTURE_CHECK(sim.Step().empty());
    const double dt = sim.GetTimeStep();
    rate = (rate - dt * w2 * mode) / (1.0 + dt * theta * w2 + dt * dt * w2);
    mode += dt * rate;
    worst = std::max(worst, std::abs(dilation(sim) - mode) / std::abs(mode));
  }
  const double ratio = sim.GetTimeStep() * std::sqrt(w2);
  std::cout << "stiff tet: step " << sim.GetTimeStep() << " s (" << ratio
            << " / omega; every tet explicit: " << explicitTets.GetTimeStep()
            << " s), its mode after 3 steps " << dilation(sim) << " (backward Euler " << mode
            << ", the largest relative difference " << worst << ")" << std::endl;
  FRACTURE_CHECK(sim.GetMaxStiffTets() == 1 && ratio > 8.0);
  FRACTURE_CHECK(explicitTets.GetTimeStep() < 0.3 * sim.GetTimeStep());
  FRACTURE_CHECK(worst < 1e-3);
  // A step the caller fixes keeps every tet explicit.
  SimulationSettings fixedStep = settings(true);
  fixedStep.TimeStep = 0.5 * explicitTets.GetTimeStep();
  FractureSimulation fixedRun(points, tets, fixedStep);
  fixedRun.SetWorldPoints(x);
  for (int n = 0; n < 3; ++n)
  {
    FRACTURE_CHECK(fixedRun.Step().empty());
  }
  FRACTURE_CHECK(fixedRun.GetMaxStiffTets() == 0);

  // The small tet crushed to 0.4 along z (under the invertible extension's floor, 0.7) and
  // released at the same step: stiff, its operator taken with that stretch raised to 1 (StVK's
  // form at 0.4 would be 0.16 of the extension's push along z, too soft to hold the step), it
  // comes back without inverting or blowing up, and its energy rings down.
  std::vector<double> crushed = points;
  for (int k = 4; k < 8; ++k)
  {
    crushed[3 * k + 2] = 1.0 + 0.4 * (points[3 * k + 2] - 1.0);
  }
  FractureSimulation crushedRun(points, tets, settings(true));
  crushedRun.SetWorldPoints(crushed);
  auto smallVolumeRatio = [&](const FractureSimulation& run)
  {
    const std::vector<double>& now = run.GetWorldPoints();
    double e[2][3][3];
    for (int which = 0; which < 2; ++which)
    {
      const std::vector<double>& at = which == 0 ? points : now;
      for (int c = 0; c < 3; ++c)
      {
        for (int i = 0; i < 3; ++i)
        {
          e[which][c][i] = at[3 * tets[4 + c + 1] + i] - at[3 * tets[4] + i];
        }
      }
    }
    auto det = [](const double(&a)[3][3])
    {
      return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
        a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
        a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    };
    return det(e[1]) / det(e[0]);
  };
  auto energy = [](const FractureSimulation& run)
  {
    const FractureSimulation::Energies e = run.ComputeEnergies();
    return e.Elastic + e.Kinetic;
  };
  const double initial = energy(crushedRun);
  double smallest = 1.0, largest = 0.0;
  for (int n = 0; n < 40; ++n)
  {
    FRACTURE_CHECK(crushedRun.Step().empty());
    smallest = std::min(smallest, smallVolumeRatio(crushedRun));
    largest = std::max(largest, energy(crushedRun));
  }
  std::cout << "crushed stiff tet: step " << crushedRun.GetTimeStep() << " s, volume ratio "
            << smallVolumeRatio(crushedRun) << " after 40 steps (the smallest " << smallest
            << "), energy " << initial << " J crushed, at most " << largest << " J after, "
            << energy(crushedRun) << " J after 40 steps" << std::endl;
  FRACTURE_CHECK(crushedRun.GetMaxStiffTets() == 1);
  FRACTURE_CHECK(crushedRun.GetTimeStep() * std::sqrt(w2) > 8.0);
  FRACTURE_CHECK(smallest > 0.3);
  FRACTURE_CHECK(largest < initial); // never gains energy
  FRACTURE_CHECK(std::abs(smallVolumeRatio(crushedRun) - 1.0) < 1e-2);
  FRACTURE_CHECK(energy(crushedRun) < 1e-6 * initial);

  // The damped layer between cubes stretched 2.5 times along x and held there by its ends (the
  // geometric stiffness of its tets, the stress's, far above what the step allows them
  // explicitly), shaken: its tets are integrated implicitly, the cubes' explicitly, the step
  // is several times what every tet explicit allows, and the motion rings down.
  const fracture_test::KuhnBox box = ThinLayer();
  SimulationSettings layer = ThinLayerSettings();
  layer.Material.Psi = 1000.0;
  std::vector<double> pulled = box.Points, shake(box.Points.size());
  std::vector<char> ends(box.Points.size() / 3);
  const double last = *std::max_element(box.Points.begin(), box.Points.end());
  for (std::size_t p = 0; p < ends.size(); ++p)
  {
    const double x = box.Points[3 * p];
    ends[p] = x < 1e-9 || x > 0.999 * last;
    pulled[3 * p] *= 2.5;
    for (int i = 0; i < 3; ++i)
    {
      shake[3 * p + i] = ends[p] ? 0.0 : 1e-3 * std::sin(12.9898 * static_cast<double>(3 * p + i));
    }
  }
  struct Run
  {
    double FirstStep = 0.0, Peak = 0.0, Late = 0.0;
    long Stiff = 0;
  };
  auto shaken = [&](bool stiff)
  {
    layer.ImplicitStiffTets = stiff;
    FractureSimulation run(box.Points, box.Tets, layer);
    run.SetWorldPoints(pulled);
    run.SetFixed(ends);
    run.SetVelocities(shake);
    Run r;
    for (int n = 0; n < 600; ++n)
    {
      FRACTURE_CHECK(run.Step().empty());
      r.FirstStep = n == 0 ? run.GetTimeStep() : r.FirstStep;
      const double kinetic = run.ComputeEnergies().Kinetic;
      (n < 500 ? r.Peak : r.Late) = std::max(n < 500 ? r.Peak : r.Late, kinetic);
    }
    r.Stiff = run.GetMaxStiffTets();
    return r;
  };
  const Run implicitRun = shaken(true), explicitRun = shaken(false);
  std::cout << "stretched layer, stiff tets implicit: first step " << implicitRun.FirstStep
            << " s (every tet explicit " << explicitRun.FirstStep << " s), " << implicitRun.Stiff
            << " stiff tets at most; kinetic energy at most " << implicitRun.Peak
            << " J, in steps 500-600 at most " << implicitRun.Late << " J" << std::endl;
  // The layer's 24 tets at most: the cubes' are the mesh's typical ones.
  FRACTURE_CHECK(implicitRun.Stiff > 0 && implicitRun.Stiff <= 24);
  FRACTURE_CHECK(implicitRun.FirstStep > 2.0 * explicitRun.FirstStep);
  FRACTURE_CHECK(implicitRun.Late < 1e-3 * implicitRun.Peak);
}

int main()
{
  TestDampedBarDecaysAtTheAnalyticRate();
  TestRigidMotionIsNotDamped();
  TestUndampedIsSymplecticEuler();
  TestFixedTetsDoNotSetTheStep();
  TestStepBoundsTheHighestFrequency();
  TestImplicitDampingSteadiesTheStep();
  TestImplicitDampingSteadiesStretchedTets();
  TestContactIsTheSameEitherWay();
  TestStiffTetsAreImplicit();
  return FRACTURE_TEST_RESULT();
}
