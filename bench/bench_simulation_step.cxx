// Throughput of FractureSimulation::Step() without fracture (Toughness 0, no gravity, no
// contact) on a Kuhn box of about 1M tets of a glass-like material, slightly deformed so the
// forces are not trivial: the state's bytes per tet, M tet-steps/s on one thread (the default
// sequential ParallelFor) and on all hardware threads (a std::thread chunked ParallelFor),
// against a straightforward step written here: EvaluateTet per tet, a scatter into nodal
// forces, symplectic Euler with lumped masses (the "naive C++ peer").
//
//   build/bin/FractureBenchSimulationStep
#include "Elasticity.h"
#include "FractureSimulation.h"

#include "../Testing/Core/KuhnBox.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <malloc.h>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

using fracture::FractureSimulation;
using Id = FractureSimulation::Id;
using Clock = std::chrono::steady_clock;

namespace
{
double Seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// Resident set size in bytes, after handing freed heap pages back so that it counts live data.
double ResidentBytes()
{
  malloc_trim(0);
  long pages = 0, resident = 0;
  std::FILE* statm = std::fopen("/proc/self/statm", "r");
  if (!statm || std::fscanf(statm, "%ld %ld", &pages, &resident) != 2)
  {
    std::fprintf(stderr, "cannot read /proc/self/statm\n");
    std::exit(1);
  }
  std::fclose(statm);
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

// Contiguous chunks, one per hardware thread; the calling thread runs the first.
FractureSimulation::ParallelForFunction ThreadedFor(unsigned threads)
{
  return [threads](Id count, const std::function<void(Id, Id)>& body)
  {
    const Id n = std::max<Id>(1, std::min<Id>(threads, count));
    const Id chunk = (count + n - 1) / n;
    std::vector<std::thread> workers;
    workers.reserve(n - 1);
    for (Id i = 1; i < n; ++i)
    {
      const Id begin = std::min(count, i * chunk), end = std::min(count, begin + chunk);
      workers.emplace_back([&body, begin, end] { body(begin, end); });
    }
    body(0, std::min(count, chunk));
    for (std::thread& w : workers)
    {
      w.join();
    }
  };
}

void StepOrDie(FractureSimulation& simulation)
{
  const std::string error = simulation.Step();
  if (!error.empty())
  {
    std::fprintf(stderr, "%s\n", error.c_str());
    std::exit(1);
  }
}

// Seconds per step of `steps` steps after `warmUp` untimed ones.
double TimeSteps(FractureSimulation& simulation, int warmUp, int steps)
{
  for (int s = 0; s < warmUp; ++s)
  {
    StepOrDie(simulation);
  }
  const auto start = Clock::now();
  for (int s = 0; s < steps; ++s)
  {
    StepOrDie(simulation);
  }
  return Seconds(start) / steps;
}

// The naive peer: everything a straightforward explicit FEM step needs, nothing more.
struct NaivePeer
{
  std::vector<Id> Tets;
  std::vector<fracture::Matrix3> DmInverse;
  std::vector<double> Volume, X, V, F, Mass;
  fracture::ElasticMaterial Material;
  fracture::MaterialLaw Law;
  double Dt;

  NaivePeer(const fracture_test::KuhnBox& box, const std::vector<double>& world,
    const fracture::SimulationSettings& settings, double dt)
    : Tets(box.Tets.begin(), box.Tets.end())
    , X(world)
    , V(world.size(), 0.0)
    , F(world.size(), 0.0)
    , Mass(world.size() / 3, 0.0)
    , Material(settings.Material)
    , Law(settings.Law)
    , Dt(dt)
  {
    const std::size_t nt = this->Tets.size() / 4;
    this->DmInverse.resize(nt);
    this->Volume.resize(nt);
    const double* P = box.Points.data();
    for (std::size_t t = 0; t < nt; ++t)
    {
      const Id* v = &this->Tets[4 * t];
      fracture::ReferenceShape(P + 3 * v[0], P + 3 * v[1], P + 3 * v[2], P + 3 * v[3],
        this->DmInverse[t], this->Volume[t]);
      for (int k = 0; k < 4; ++k)
      {
        this->Mass[v[k]] += 0.25 * settings.Density * this->Volume[t];
      }
    }
  }

  void Step()
  {
    std::fill(this->F.begin(), this->F.end(), 0.0);
    const std::size_t nt = this->Tets.size() / 4;
    fracture::TetStress stress;
    for (std::size_t t = 0; t < nt; ++t)
    {
      const Id* v = &this->Tets[4 * t];
      const double* xs[4] = { &this->X[3 * v[0]], &this->X[3 * v[1]], &this->X[3 * v[2]],
        &this->X[3 * v[3]] };
      const double* vs[4] = { &this->V[3 * v[0]], &this->V[3 * v[1]], &this->V[3 * v[2]],
        &this->V[3 * v[3]] };
      fracture::EvaluateTet(
        this->DmInverse[t], this->Volume[t], xs, vs, this->Material, this->Law, stress);
      for (int k = 0; k < 4; ++k)
      {
        for (int i = 0; i < 3; ++i)
        {
          this->F[3 * v[k] + i] += stress.Tensile(i, k) + stress.Compressive(i, k);
        }
      }
    }
    for (std::size_t p = 0; p < this->Mass.size(); ++p)
    {
      for (int i = 0; i < 3; ++i)
      {
        this->V[3 * p + i] += this->Dt * this->F[3 * p + i] / this->Mass[p];
        this->X[3 * p + i] += this->Dt * this->V[3 * p + i];
      }
    }
  }
};
}

int main()
{
  const int nx = 60, ny = 60, nz = 46;
  const double h = 0.01;
  const fracture_test::KuhnBox box(nx, ny, nz, h);
  const Id tets = static_cast<Id>(box.Tets.size() / 4);

  fracture::SimulationSettings settings;
  settings.Material = fracture::MaterialFromYoungPoisson(1e8, 0.25);
  settings.Material.Psi = 100.0;
  settings.Law = fracture::MaterialLaw::StVenantKirchhoff;
  settings.Density = 2500.0;
  settings.Toughness = 0.0;
  settings.Gravity[0] = settings.Gravity[1] = settings.Gravity[2] = 0.0;
  settings.Ground = false;
  // A fixed step (0.75 of the stable one here), so that the peer takes the same steps; the
  // automatic step adds a stretch bound per tet and a max over the tets to every step.
  settings.TimeStep = 1e-5;
  // The kernel against the peer: both explicit (the implicit damping's row comes after).
  settings.ImplicitDamping = false;

  // A small sinusoidal displacement (strains ~1e-3): stretch and shear everywhere.
  const double amplitude = 1e-4, lx = nx * h, ly = ny * h, lz = nz * h, pi = std::acos(-1.0);
  std::vector<double> world(box.Points);
  for (std::size_t p = 0; p < world.size() / 3; ++p)
  {
    const double x = box.Points[3 * p], y = box.Points[3 * p + 1], z = box.Points[3 * p + 2];
    world[3 * p] += amplitude * std::sin(2 * pi * (x / lx + y / ly));
    world[3 * p + 1] += amplitude * std::sin(2 * pi * (y / ly + z / lz));
    world[3 * p + 2] += amplitude * std::sin(2 * pi * (z / lz + x / lx));
  }

  // The simulation gets copies: what it keeps of them is its state, the rest it frees.
  const double before = ResidentBytes();
  FractureSimulation simulation(
    box.Points, std::vector<Id>(box.Tets.begin(), box.Tets.end()), settings);
  const double bytesPerTet = (ResidentBytes() - before) / static_cast<double>(tets);
  simulation.SetWorldPoints(world);

  const int warmUp = 2, steps = 20;
  // For the agreement check with the peer: the state after the warm-up steps.
  for (int s = 0; s < warmUp; ++s)
  {
    StepOrDie(simulation);
  }
  const std::vector<double> afterWarmUp = simulation.GetWorldPoints();
  const double oneThread = TimeSteps(simulation, 0, steps);

  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  simulation.SetParallelFor(ThreadedFor(threads));
  const double allThreads = TimeSteps(simulation, warmUp, steps);

  NaivePeer peer(box, world, settings, simulation.GetTimeStep());
  const int peerWarmUp = warmUp, peerSteps = steps;
  for (int s = 0; s < peerWarmUp; ++s)
  {
    peer.Step();
  }
  double difference = 0.0, motion = 0.0;
  for (std::size_t i = 0; i < afterWarmUp.size(); ++i)
  {
    difference = std::max(difference, std::abs(afterWarmUp[i] - peer.X[i]));
    motion = std::max(motion, std::abs(afterWarmUp[i] - world[i]));
  }
  auto start = Clock::now();
  for (int s = 0; s < peerSteps; ++s)
  {
    peer.Step();
  }
  const double peerStep = Seconds(start) / peerSteps;

  // The same step with the damping implicit (one thread): the CG solve on top.
  fracture::SimulationSettings implicitSettings = settings;
  implicitSettings.ImplicitDamping = true;
  FractureSimulation implicitSimulation(
    box.Points, std::vector<Id>(box.Tets.begin(), box.Tets.end()), implicitSettings);
  implicitSimulation.SetWorldPoints(world);
  for (int s = 0; s < warmUp; ++s)
  {
    StepOrDie(implicitSimulation);
  }
  const long iterationsBefore = implicitSimulation.GetDampingIterations();
  const double implicitStep = TimeSteps(implicitSimulation, 0, steps);
  const double iterations =
    static_cast<double>(implicitSimulation.GetDampingIterations() - iterationsBefore) / steps;

  const double mega = 1e-6 * static_cast<double>(tets);
  std::printf("tets: %lld (Kuhn box %dx%dx%d, h = %g m; %lld points; dt = %.3g s)\n",
    static_cast<long long>(tets), nx, ny, nz, h,
    static_cast<long long>(simulation.GetMesh().GetNumberOfPoints()), simulation.GetTimeStep());
  std::printf("state: %.0f bytes per tet (target: state <= 400 bytes per tet)\n", bytesPerTet);
  std::printf("Step(), 1 thread: %.2f M tet-steps/s (target: >= 10 M tet-steps/s on 1 thread)\n",
    mega / oneThread);
  std::printf("Step(), %u threads: %.2f M tet-steps/s (%.2fx one thread)\n", threads,
    mega / allThreads, oneThread / allThreads);
  std::printf("naive C++ peer (EvaluateTet + scatter + symplectic Euler), 1 thread: %.2f M "
              "tet-steps/s; kernel / peer: %.2f (design reference: a C++ peer: 1.05 M "
              "tet-steps/s; a NumPy peer: 15-19 k)\n",
    mega / peerStep, peerStep / oneThread);
  std::printf("agreement after %d steps: max |x_kernel - x_peer| = %.3g m (max motion %.3g m)\n",
    warmUp, difference, motion);
  std::printf("Step() with implicit damping, 1 thread: %.2f M tet-steps/s (%.1f CG iterations "
              "per step; %.2fx the explicit step's cost)\n",
    mega / implicitStep, iterations, implicitStep / oneThread);
  return 0;
}
