#include "FractureSimulation.h"

#include "ElasticityBatch.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace fracture
{
using Id = FractureSimulation::Id;

namespace
{
void Require(bool condition, const std::string& message)
{
  if (!condition)
  {
    throw std::invalid_argument(message);
  }
}

Matrix3 LoadRowMajor(const double* a)
{
  Matrix3 A;
  A << a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8];
  return A;
}

// Edge matrix [a1 - a0, a2 - a0, a3 - a0] of a tet's per-point vectors (positions or velocities).
Matrix3 EdgeMatrix(const double* a, const Id* ids)
{
  const double* a0 = a + 3 * ids[0];
  Matrix3 D;
  for (int c = 0; c < 3; ++c)
  {
    const double* ac = a + 3 * ids[c + 1];
    D.col(c) << ac[0] - a0[0], ac[1] - a0[1], ac[2] - a0[2];
  }
  return D;
}

// Whether the largest eigenvalue of symmetric A (6 components) is below `threshold`, by
// Sylvester's criterion on threshold I - A: no eigen-decomposition.
bool LargestEigenvalueBelow(const double* a, double threshold)
{
  const double m00 = threshold - a[0], m11 = threshold - a[1], m22 = threshold - a[2];
  const double m01 = -a[3], m12 = -a[4], m02 = -a[5];
  const double minor2 = m00 * m11 - m01 * m01;
  const double det =
    m00 * (m11 * m22 - m12 * m12) - m01 * (m01 * m22 - m12 * m02) + m02 * (m01 * m12 - m11 * m02);
  return m00 > 0.0 && minor2 > 0.0 && det > 0.0;
}

// (3 phi + 2 psi) / (2 (3 lambda + 2 mu)): the damping ratio per unit of frequency, zeta / omega,
// that bounds an explicit step.
double DampingRatio(const ElasticMaterial& m)
{
  return (3.0 * m.Phi + 2.0 * m.Psi) / (2.0 * (3.0 * m.Lambda + 2.0 * m.Mu));
}

// The smallest ratio of the strain-rate stress to the elastic one over the strain modes,
// min(psi / mu, (3 phi + 2 psi) / (3 lambda + 2 mu)) (seconds): the damping matrix is at
// least this times the material part of the elastic stiffness (same form, other constants),
// which lets an implicit damping solve stabilise the explicit elasticity (AutomaticStep).
double DampingCredit(const ElasticMaterial& m)
{
  return std::min(m.Psi / m.Mu, (3.0 * m.Phi + 2.0 * m.Psi) / (3.0 * m.Lambda + 2.0 * m.Mu));
}

// The largest step at which symplectic Euler with the damping implicit is stable for one tet
// (or one node's Gershgorin row), from 4 M + 2 dt C - dt^2 K >= 0 (necessary and sufficient
// for this scheme): with C >= credit K_material, K_material <= material M and the rest of K
// (geometric stiffness, penalty springs, uncredited tets) <= other M, in units of frequency
// squared, the step is the larger root of (material + other) dt^2 - 2 credit material dt = 4,
// and while dt < 2 credit the mass alone must hold the rest: dt <= 2 / sqrt(other).
double ImplicitlyDampedStep(double material, double other, double credit)
{
  const double a = material + other, b = 2.0 * credit * material;
  if (!(a > 0.0))
  {
    return std::numeric_limits<double>::infinity();
  }
  const double root = (b + std::sqrt(b * b + 16.0 * a)) / (2.0 * a);
  return other > 0.0 ? std::min(root, 2.0 / std::sqrt(other)) : root;
}

// The ground's penalty spring and damper along z (k and damping per unit mass) on a velocity v
// (3) whose z was vz at the step's start, then Coulomb friction: the tangential speed loses
// at most friction times the normal impulse.
void PushOffGround(
  double k, double damping, double friction, double dt, double depth, double vz, double* v)
{
  const double push = std::max(0.0, k * depth - damping * vz);
  v[2] += dt * push;
  const double tangential = std::hypot(v[0], v[1]);
  const double slowdown = friction * push * dt;
  const double keep = tangential > slowdown ? 1.0 - slowdown / tangential : 0.0;
  v[0] *= keep;
  v[1] *= keep;
}

// A tet's per-vertex vectors into its first 12 TetForces slots: H's columns for vertices
// 1..3, minus their sum for vertex 0.
void StoreNodalColumns(const Matrix3& H, double* out)
{
  const Vector3 h0 = -H.rowwise().sum();
  for (int i = 0; i < 3; ++i)
  {
    out[i] = h0(i);
    out[3 + i] = H(i, 0);
    out[6 + i] = H(i, 1);
    out[9 + i] = H(i, 2);
  }
}

// Local index (0..3) of `point` in the tet's 4 ids.
int LocalIndex(const Id* tet, Id point)
{
  for (int k = 0; k < 3; ++k)
  {
    if (tet[k] == point)
    {
      return k;
    }
  }
  return 3;
}

// Throws unless the material can be simulated (where: which tet, or "" for the default).
void RequireMaterial(const ElasticMaterial& m, double density, const std::string& where)
{
  Require(density > 0.0 && std::isfinite(density),
    "the density" + where + " must be positive and finite");
  Require(m.Mu > 0.0 && std::isfinite(m.Mu) && std::isfinite(m.Lambda) &&
      3.0 * m.Lambda + 2.0 * m.Mu > 0.0,
    "the Lame constants" + where +
      " must give a stable material: mu > 0 and 3 lambda + 2 mu > 0 "
      "(Young's modulus > 0, Poisson's ratio in (-1, 0.5))");
  Require(m.Phi >= 0.0 && m.Psi >= 0.0 && std::isfinite(m.Phi + m.Psi),
    "the damping constants phi and psi" + where + " must be non-negative");
}
}

FractureSimulation::FractureSimulation(
  std::vector<double> material, std::vector<Id> tets, const SimulationSettings& settings)
  : Settings(settings)
  , Mesh(material, material, std::move(tets))
{
  ValidateSettings(settings);
  const Id numberOfTets = this->Mesh.GetNumberOfTets();
  Require(numberOfTets > 0, "the mesh has no tets");
  for (const std::size_t size :
    { settings.TetMaterials.size(), settings.TetDensities.size(), settings.TetToughnesses.size() })
  {
    Require(size == 0 || size == static_cast<std::size_t>(numberOfTets),
      "per-tet materials, densities and toughnesses need one value per tet (or none)");
  }
  this->ScanMaterials();
  const Id numberOfPoints = this->Mesh.GetNumberOfPoints();
  for (Id id : this->Mesh.GetTets())
  {
    Require(id >= 0 && id < numberOfPoints, "a tet names a point that does not exist");
  }
  for (double c : material)
  {
    Require(std::isfinite(c), "a material point is not finite (NaN or infinity)");
  }
  this->Contact.SetIncrementalPairs(settings.IncrementalContactPairs);
  this->InitializeState();
}

void FractureSimulation::ValidateSettings(const SimulationSettings& settings)
{
  RequireMaterial(settings.Material, settings.Density, "");
  Require(settings.CourantNumber > 0.0 && settings.CourantNumber <= 1.0,
    "the Courant number must lie in (0, 1]");
  Require(settings.TimeStep >= 0.0 && std::isfinite(settings.TimeStep),
    "the time step must be non-negative (0 chooses it)");
  Require(
    settings.ContactStiffness >= 0.0 && settings.ContactDamping >= 0.0 && settings.Friction >= 0.0,
    "contact stiffness, contact damping and friction must be non-negative");
  Require(settings.ContactSeparationSpeed >= 0.0 && !std::isnan(settings.ContactSeparationSpeed),
    "the contact separation speed must be non-negative (0: no limit)");
  Require(settings.MinimumStepFraction >= 0.0 && settings.MinimumStepFraction <= 1.0,
    "the minimum step fraction must lie in [0, 1]");
  Require(settings.DampingTolerance > 0.0 && settings.DampingTolerance < 1.0 &&
      settings.MaxDampingIterations >= 1,
    "the damping solve needs a tolerance in (0, 1) and at least one iteration");
  Require(settings.StiffStepFraction >= 0.0 && settings.StiffStepFraction <= 1.0,
    "the stiff step fraction must lie in [0, 1] (0: no tet is integrated implicitly)");
  Require(settings.InversionStretch >= 0.0 && settings.InversionStretch < 1.0,
    "the inversion stretch must lie in [0, 1) (0 turns the invertible extension off)");
  Require(settings.MaximumStretch == 0.0 || settings.MaximumStretch > 1.0,
    "the maximum stretch must exceed 1 (0 keeps over-stretched tets)");
  Require(settings.SliverQuality >= 0.0 && settings.SliverQuality < 1.0,
    "the sliver quality must lie in [0, 1) (0 keeps every sliver)");
  Require(settings.MaxSplitsPerStep >= 0, "the number of splits per step must be non-negative");
  Require(settings.MaximumCrackSpeed >= 0.0,
    "the maximum crack speed must be non-negative (0: the Rayleigh wave speed; infinity: no "
    "limit)");
  for (const RigidSphere& s : settings.Spheres)
  {
    Require(s.Radius > 0.0 && s.Mass > 0.0, "every sphere needs a positive radius and mass");
  }
}

void FractureSimulation::ScanMaterials()
{
  const SimulationSettings& settings = this->Settings;
  const Id numberOfTets = this->Mesh.GetNumberOfTets();
  // The fastest and the slowest waves, and whether anything is damped or can break.
  double fastest = 0.0, slowestRayleigh = std::numeric_limits<double>::infinity();
  this->LeastToughness =
    settings.TetToughnesses.empty() ? settings.Toughness : std::numeric_limits<double>::infinity();
  for (Id t = 0; t < numberOfTets; ++t)
  {
    const ElasticMaterial& m =
      settings.TetMaterials.empty() ? settings.Material : settings.TetMaterials[t];
    const double rho = settings.TetDensities.empty() ? settings.Density : settings.TetDensities[t];
    if (!settings.TetMaterials.empty() || !settings.TetDensities.empty())
    {
      RequireMaterial(m, rho, " of tet " + std::to_string(t));
    }
    if (!settings.TetToughnesses.empty())
    {
      Require(settings.TetToughnesses[t] > 0.0,
        "the toughness of tet " + std::to_string(t) +
          " must be positive (infinity: it never breaks)");
      this->LeastToughness = std::min(this->LeastToughness, settings.TetToughnesses[t]);
    }
    this->Damped |= m.Phi != 0.0 || m.Psi != 0.0;
    this->NodalDampingRatio =
      std::max(this->NodalDampingRatio, (m.Phi + 2.0 * m.Psi) / (2.0 * (m.Lambda + 2.0 * m.Mu)));
    this->NodalStretchRatio =
      std::max(this->NodalStretchRatio, (3.0 * m.Lambda + 2.0 * m.Mu) / (m.Lambda + 2.0 * m.Mu));
    fastest = std::max(fastest, (m.Lambda + 2.0 * m.Mu) / rho);
    // Viktorov's approximation of the Rayleigh wave speed: c_s (0.862 + 1.14 nu) / (1 + nu).
    const double poisson = m.Lambda / (2.0 * (m.Lambda + m.Mu));
    slowestRayleigh =
      std::min(slowestRayleigh, std::sqrt(m.Mu / rho) * (0.862 + 1.14 * poisson) / (1.0 + poisson));
    if (settings.TetMaterials.empty() && settings.TetDensities.empty() &&
      settings.TetToughnesses.empty())
    {
      break; // one material: its first tet says it all
    }
  }
  this->WaveSpeed = std::sqrt(fastest);
  this->CrackSpeed =
    settings.MaximumCrackSpeed > 0.0 ? settings.MaximumCrackSpeed : slowestRayleigh;
}

void FractureSimulation::InitializeState()
{
  const Id numberOfTets = this->Mesh.GetNumberOfTets();
  const Id numberOfPoints = this->Mesh.GetNumberOfPoints();
  this->Fixed.assign(numberOfPoints, 0);
  std::vector<Id> all(numberOfTets);
  std::iota(all.begin(), all.end(), Id{ 0 });
  this->UpdateTets(all);
  for (Id t = 0; t < numberOfTets; ++t)
  {
    if (!(this->Volume[t] > 0.0))
    {
      std::ostringstream message;
      message << "tet " << t << " has " << (this->Volume[t] < 0.0 ? "negative" : "zero")
              << " volume " << this->Volume[t]
              << " (inverted or degenerate); remesh, or reorder its points";
      throw std::invalid_argument(message.str());
    }
  }
  this->Velocity.assign(3 * numberOfPoints, 0.0);
  this->Force.assign(3 * numberOfPoints, 0.0);
  this->Bound.assign(numberOfPoints, 0.0);
  this->CrackTime.assign(numberOfPoints, std::numeric_limits<double>::infinity());
  this->ReadyTime.assign(numberOfPoints, 0.0);
  this->Mass.assign(numberOfPoints, 0.0);
  std::vector<Id> points(numberOfPoints);
  std::iota(points.begin(), points.end(), Id{ 0 });
  this->UpdateMasses(points);
  this->ParallelFor = [](Id count, const std::function<void(Id, Id)>& body) { body(0, count); };
  this->InitialVolume = std::accumulate(this->Volume.begin(), this->Volume.end(), 0.0);
  this->InitializeStep();
}

bool FractureSimulation::AllFixed(Id tet) const
{
  const Id* v = &this->Mesh.GetTets()[4 * tet];
  return this->Fixed[v[0]] && this->Fixed[v[1]] && this->Fixed[v[2]] && this->Fixed[v[3]];
}

double FractureSimulation::ExplicitDampingRatio(const ElasticMaterial& m) const
{
  return this->Settings.ImplicitDamping ? 0.0 : DampingRatio(m);
}

void FractureSimulation::InitializeStep()
{
  // The stable steps of the tets that move (a tet of fixed nodes only never deforms).
  const Id numberOfTets = this->Mesh.GetNumberOfTets();
  std::vector<double> steps, elastic;
  steps.reserve(numberOfTets);
  elastic.reserve(numberOfTets);
  for (int pass = 0; pass < 2 && steps.empty(); ++pass)
  {
    for (Id t = 0; t < numberOfTets; ++t)
    {
      if (pass == 1 || !this->AllFixed(t)) // everything fixed: the tets' own steps
      {
        double omega;
        steps.push_back(this->ElementStableStep(t, LoadRowMajor(&this->DmInverse[9 * t]), omega));
        elastic.push_back(2.0 / omega);
      }
    }
  }
  const std::size_t middle = steps.size() / 2;
  std::nth_element(steps.begin(), steps.begin() + middle, steps.end());
  this->MedianTetStep = steps[middle];
  std::nth_element(elastic.begin(), elastic.begin() + middle, elastic.end());
  this->MedianElasticStep = elastic[middle];
  this->MinimumTetStep = *std::min_element(steps.begin(), steps.end());
  // The floor: a fraction of the median tet's step, so that neither one bad tet of the input
  // mesh nor the slivers of later splits set the step of the whole mesh. Tets under it,
  // from the start on, are softened (see UpdateTets).
  this->StepFloor = this->Settings.MinimumStepFraction * this->MedianTetStep;
  std::vector<Id> all(numberOfTets);
  std::iota(all.begin(), all.end(), Id{ 0 });
  this->UpdateTets(all);
  const SimulationSettings& s = this->Settings;
  // The reference shapes' step, as every step's (Step): tets of fixed nodes only never deform.
  for (Id t = 0; t < numberOfTets; ++t)
  {
    this->StepLimit[t] = this->AllFixed(t) ? 0.0 : this->Frequency[t];
  }
  // The penalty spring, fixed from the start (a stiffer spring after a split shrank the step
  // would kick the nodes already in contact): k dt^2 = 1/4 at the smallest tet's step, or at
  // the first step without contact where the implicit damping steadies the small tets. Where
  // the damping runs explicit the spring is set at that same step, so that the contact is the
  // same whichever way the damping is integrated.
  this->ContactStiffness = 0.0;
  this->StiffTetsAllowed = false; // the spring as every tet's own step sets it
  this->AutomaticStep();
  this->StiffTetsAllowed = true;
  const double reference = s.TimeStep > 0.0 ? s.TimeStep
                                            : s.CourantNumber *
      std::max({ this->MinimumTetStep, this->StepFloor, this->ImplicitlyDampedStepLimit });
  this->ContactStiffness =
    s.ContactStiffness > 0.0 ? s.ContactStiffness : 0.25 / (reference * reference);
  this->ContactStepLimit = 0.5 / (s.CourantNumber * std::sqrt(this->ContactStiffness));
  this->StableStep = this->AutomaticStep();
  if (s.TimeStep > 0.0)
  {
    this->Dt = s.TimeStep;
    this->ImplicitNow = this->Damped && s.ImplicitDamping;
  }
  else
  {
    this->Dt = s.CourantNumber * this->StableStep;
  }
}

void FractureSimulation::SetParallelFor(ParallelForFunction parallelFor)
{
  // A threaded loop costs about 0.1 ms to start (VTK 9.2's STDThread backend starts its
  // threads every time), more than a loop over a few thousand tets or nodes takes (the
  // measurements are in Documentation/Performance.md). A surface point's contact pair search
  // costs about as much as 50 tets' forces.
  auto from = [parallelFor](Id fewest)
  {
    return [parallelFor, fewest](Id count, const std::function<void(Id, Id)>& body)
    {
      if (count < fewest)
      {
        body(0, count);
        return;
      }
      parallelFor(count, body);
    };
  };
  this->ParallelFor = from(20000);
  this->Contact.SetParallelFor(from(500));
}

void FractureSimulation::SetWorldPoints(const std::vector<double>& world)
{
  Require(world.size() == this->Mesh.GetWorldPoints().size(), "one world position per point");
  this->Mesh.GetWorldPoints() = world;
}

void FractureSimulation::SetVelocities(const std::vector<double>& velocity)
{
  Require(velocity.size() == this->Velocity.size(), "one velocity per point");
  this->Velocity = velocity;
}

void FractureSimulation::SetFixed(const std::vector<char>& fixed)
{
  Require(fixed.size() == this->Fixed.size(), "one fixed flag per point");
  this->Fixed = fixed;
  if (this->Steps == 0)
  {
    this->InitializeStep();
  }
}

double FractureSimulation::GetSoftenedVolumeFraction() const
{
  double softened = 0.0, total = 0.0;
  for (std::size_t t = 0; t < this->Volume.size(); ++t)
  {
    total += this->Volume[t];
    softened += this->Softening[t] < 1.0 ? this->Volume[t] : 0.0;
  }
  return total > 0.0 ? softened / total : 0.0;
}

double FractureSimulation::GetStableTimeStep() const
{
  return this->StableStep;
}

void FractureSimulation::UpdateTets(const std::vector<Id>& tets)
{
  const Id n = this->Mesh.GetNumberOfTets();
  this->DmInverse.resize(9 * n);
  this->Volume.resize(n);
  this->TetForces.resize(16 * n);
  this->StressCacheSlot.resize(n, -1);
  this->Softening.resize(n, 1.0);
  this->StepSoftening.resize(n, 1.0);
  this->Broken.resize(n, 0);
  this->Frequency.resize(n, 0.0);
  this->StepLimit.resize(n, 0.0);
  this->Credit.resize(n, 0.0);
  this->CornerWeight.resize(4 * n, 0.0);
  const std::vector<double>& X = this->Mesh.GetMaterialPoints();
  const Id* connectivity = this->Mesh.GetTets().data();
  for (Id t : tets)
  {
    const Id* v = connectivity + 4 * t;
    Matrix3 inverse;
    double volume;
    ReferenceShape(&X[3 * v[0]], &X[3 * v[1]], &X[3 * v[2]], &X[3 * v[3]], inverse, volume);
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&this->DmInverse[9 * t]) = inverse;
    this->Volume[t] = volume;
    this->StressCacheSlot[t] = -1;
    this->Softening[t] = 1.0;
    this->Credit[t] = this->CreditOf(t); // at rest; the force pass updates it
    std::fill_n(&this->CornerWeight[4 * t], 4, 0.0);
    double omega = 0.0;
    if (volume > 0.0)
    {
      // A sliver made by splits would force a tiny step on the whole mesh: soften it (its
      // moduli and damping scaled by (step / floor)^2 <= 1) so that it keeps the floor.
      const double step = this->ElementStableStep(t, inverse, omega);
      if (step < this->StepFloor)
      {
        const double s = (step / this->StepFloor) * (step / this->StepFloor);
        this->Softening[t] = s;
        omega *= std::sqrt(s);
      }
      // The nodal bound's shares (see AutomaticStep), in units of this tet's omega^2.
      const ElasticMaterial& m = this->MaterialOf(t);
      double norms[4], sum = 0.0, squares = 0.0;
      norms[0] = inverse.colwise().sum().norm();
      for (int k = 1; k < 4; ++k)
      {
        norms[k] = inverse.row(k - 1).norm();
      }
      for (double g : norms)
      {
        sum += g;
        squares += g * g;
      }
      const double share = this->DensityOf(t) * volume * (m.Lambda + 2.0 * m.Mu) /
        ((3.0 * m.Lambda + 2.0 * m.Mu) * 4.0 * squares);
      for (int k = 0; k < 4; ++k)
      {
        this->CornerWeight[4 * t + k] = share * norms[k] * sum;
      }
    }
    this->Frequency[t] = omega * omega;
  }
}

// The element's highest frequency with lumped masses rho V / 4 is at most
// omega^2 = 4 M / rho * sum_k |grad N_k|^2, with M = 3 lambda + 2 mu the largest eigenvalue of
// the elasticity tensor (grad N_k: the rows of Dm^-1 and minus their sum). With the damping
// ratio zeta = D omega / (2 M) of the strain-rate stress (D = 3 phi + 2 psi), central
// differences are stable for dt <= (2 / omega)(sqrt(1 + zeta^2) - zeta). The global limit
// is at least the smallest element's (the element eigenvalue bound). A deformed tet is
// stiffer: every step scales omega^2 by a stiffening bound (ComputeForces).
double FractureSimulation::ElementStableStep(Id tet, const Matrix3& DmInverse, double& omega) const
{
  const ElasticMaterial& m = this->MaterialOf(tet);
  const double gradients = DmInverse.squaredNorm() + DmInverse.colwise().sum().squaredNorm();
  const double modulus = 3.0 * m.Lambda + 2.0 * m.Mu;
  omega = 2.0 * std::sqrt(modulus * gradients / this->DensityOf(tet));
  const double zeta = this->ExplicitDampingRatio(m) * omega;
  return (2.0 / omega) * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

double FractureSimulation::CurrentSoftening(Id tet, const Matrix3& C, double& frequency) const
{
  // StVK stiffens with stretch: its tangent is at most (1.5 |F|^2 - 0.5) times the reference
  // one, with |F|^2 = lambda_max(C), C = F^T F, at most tr(C) / 3 + sqrt(2/3) |dev C| (exact
  // for a rotation and for a uniaxial stretch). The step limit falls as omega^2 grows.
  const double stretch = LargestEigenvalueBound(C);
  frequency = this->Frequency[tet] * std::max(1.0, 1.5 * stretch - 0.5);
  double softening = this->Softening[tet];
  if (softening < 1.0)
  {
    // A softened tet stays at the floor when stretched: softer still, rather than setting the
    // step of the whole mesh (a sliver stretched 10x forced a 13x smaller step in the glass
    // run). omega^2 at the floor: the step (2 / omega)(sqrt(1 + zeta^2) - zeta), zeta = r omega,
    // equals the floor 2a when omega^2 = 1 / (a (a + 2 r)).
    const ElasticMaterial& m = this->MaterialOf(tet);
    const double r = this->ExplicitDampingRatio(m);
    const double a = 0.5 * this->StepFloor;
    const double floor = 1.0 / (a * (a + 2.0 * r));
    if (frequency > floor)
    {
      softening *= floor / frequency;
      frequency = floor;
    }
  }
  return softening;
}

void FractureSimulation::UpdateMasses(const std::vector<Id>& points)
{
  this->KeptMass.resize(this->Mesh.GetNumberOfPoints(), 0.0);
  for (Id p : points)
  {
    double mass = this->KeptMass[p];
    for (Id t : this->Mesh.GetPointTets(p))
    {
      mass += 0.25 * this->DensityOf(t) * this->Volume[t];
    }
    this->Mass[p] = mass;
  }
}

void FractureSimulation::ComputeForces(const std::vector<Id>* tets)
{
  const Id* connectivity = this->Mesh.GetTets().data();
  const double* x = this->Mesh.GetWorldPoints().data();
  const double* v = this->Velocity.data();
  const ElasticMaterial& uniform = this->Settings.Material;
  const ElasticMaterial* perTet =
    this->Settings.TetMaterials.empty() ? nullptr : this->Settings.TetMaterials.data();
  const Id* parents = this->Mesh.GetParents().data();
  const MaterialLaw law = this->Settings.Law;
  const bool damping = this->Damped;
  const bool bounds = this->LeastToughness > 0.0;
  const bool adaptive = !(this->Settings.TimeStep > 0.0);
  const char* fixed = this->Fixed.data();
  const double floor = this->Settings.InversionStretch;
  const double stretchLimit = this->Settings.MaximumStretch * this->Settings.MaximumStretch;
  const bool breakable = this->LeastToughness > 0.0 && this->Settings.MaximumStretch > 0.0;
  const bool invertible = floor > 0.0;
  const Id count = tets ? static_cast<Id>(tets->size()) : this->Mesh.GetNumberOfTets();
  this->ParallelFor(count,
    [&](Id begin, Id end)
    {
      for (Id i = begin; i < end; ++i)
      {
        const Id t = tets ? (*tets)[i] : i;
        const Id* ids = connectivity + 4 * t;
        const Matrix3 DmInv = LoadRowMajor(&this->DmInverse[9 * t]);
        const Matrix3 F = EdgeMatrix(x, ids) * DmInv;
        Matrix3 Fdot;
        if (damping)
        {
          Fdot = EdgeMatrix(v, ids) * DmInv;
        }
        const Matrix3 C = F.transpose() * F;
        const double softening =
          adaptive ? this->CurrentSoftening(t, C, this->StepLimit[t]) : this->Softening[t];
        this->StepSoftening[t] = softening; // the damping solve uses the same
        if (breakable)
        {
          this->Broken[t] = LargestEigenvalueBound(C) > stretchLimit;
        }
        if (adaptive && fixed[ids[0]] && fixed[ids[1]] && fixed[ids[2]] && fixed[ids[3]])
        {
          this->StepLimit[t] = 0.0; // never deforms: no part in the step
        }
        const Matrix3* rate = damping ? &Fdot : nullptr;
        const ElasticMaterial& material = perTet ? perTet[parents[t]] : uniform;
        Matrix3 P = law == MaterialLaw::StVenantKirchhoff
          ? Matrix3(F * StVenantKirchhoffPK2(F, C, rate, material))
          : FirstPiolaKirchhoff(F, rate, material, law);
        this->Credit[t] = this->CreditOf(t);
        if (law == MaterialLaw::StVenantKirchhoff && invertible && !StretchesAtLeast(C, floor))
        {
          this->Credit[t] = 0.0; // the extension's stiffness is not the damping's form
          // Crushed: StVK's resistance is fading; its invertible extension (the same P above
          // the floor) pushes back, plus the damping as before.
          P = InvertibleStVenantKirchhoffP(F, material, floor);
          if (rate)
          {
            P += F * StrainRateStress(F.transpose() * *rate, material);
          }
        }
        const double V0 = this->Volume[t];
        const Matrix3 H = -(V0 * softening) * P * DmInv.transpose();
        double* out = &this->TetForces[16 * t];
        StoreNodalColumns(H, out);
        if (!bounds)
        {
          continue;
        }
        // |f+_k| <= V0 max(0, lambda_max(sigma)) |cof(F) grad N_k|, lambda_max(sigma) <= the
        // largest Gershgorin row bound; grad N_k is row k of Dm^-1 (k = 1..3) and minus their
        // sum (k = 0). Compressed tets add nothing: they cannot open a crack.
        const double J = F.determinant();
        if (!(J > 1e-6))
        {
          std::fill(out + 12, out + 16, std::numeric_limits<double>::infinity()); // always test
          continue;
        }
        const Matrix3 sigma = (P * F.transpose()) / J;
        const Matrix3 symmetric = 0.5 * (sigma + sigma.transpose());
        const double tension = std::max(0.0,
          (symmetric.cwiseAbs().rowwise().sum() - symmetric.diagonal().cwiseAbs() +
            symmetric.diagonal())
            .maxCoeff());
        const Matrix3 g = Cofactor(F) * DmInv.transpose(); // columns: cof(F) grad N_k, k = 1..3
        const double scale = V0 * softening * tension;
        out[12] = scale * g.rowwise().sum().norm();
        out[13] = scale * g.col(0).norm();
        out[14] = scale * g.col(1).norm();
        out[15] = scale * g.col(2).norm();
      }
    });
  if (this->IncidenceStale)
  {
    this->UpdateIncidence();
    this->IncidenceStale = false;
  }
  this->ParallelFor(
    this->Mesh.GetNumberOfPoints(), [this](Id begin, Id end) { this->GatherForces(begin, end); });
}

void FractureSimulation::UpdateIncidence()
{
  // Per point, the offsets into TetForces of its columns (CSR): the gather then reads a flat
  // list instead of searching every tet for the point.
  const Id points = this->Mesh.GetNumberOfPoints();
  this->IncidenceStart.resize(points + 1);
  this->Incidence.clear();
  this->Incidence.reserve(this->Mesh.GetTets().size());
  const Id* connectivity = this->Mesh.GetTets().data();
  for (Id p = 0; p < points; ++p)
  {
    this->IncidenceStart[p] = static_cast<Id>(this->Incidence.size());
    for (Id t : this->Mesh.GetPointTets(p))
    {
      this->Incidence.push_back(16 * t + LocalIndex(connectivity + 4 * t, p));
    }
  }
  this->IncidenceStart[points] = static_cast<Id>(this->Incidence.size());
}

void FractureSimulation::GatherForces(Id begin, Id end)
{
  const double* forces = this->TetForces.data();
  for (Id p = begin; p < end; ++p)
  {
    double f[3] = { 0.0, 0.0, 0.0 };
    double bound = 0.0;
    for (Id i = this->IncidenceStart[p]; i < this->IncidenceStart[p + 1]; ++i)
    {
      const Id offset = this->Incidence[i]; // 16 t + k
      const int k = static_cast<int>(offset & 15);
      const double* in = forces + (offset - k);
      f[0] += in[3 * k];
      f[1] += in[3 * k + 1];
      f[2] += in[3 * k + 2];
      bound += in[12 + k];
    }
    std::copy(f, f + 3, &this->Force[3 * p]);
    // lambda_max(separation) <= 1/2 (sum |f+| + |sum f-|) (the terms -m(sum f+) and
    // -sum m(f-) are negative semi-definite), and sum f- = f - sum f+ with f the elastic
    // force gathered here: so it is at most sum |f+| + |f| / 2.
    this->Bound[p] = bound + 0.5 * std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  }
}

const FractureSimulation::TetSplit& FractureSimulation::SplitForcesCached(Id tet)
{
  Id& slot = this->StressCacheSlot[tet];
  if (slot < 0)
  {
    const Id* ids = &this->Mesh.GetTets()[4 * tet];
    const Matrix3 DmInv = LoadRowMajor(&this->DmInverse[9 * tet]);
    const Matrix3 F = EdgeMatrix(this->Mesh.GetWorldPoints().data(), ids) * DmInv;
    const Matrix3 Fdot = EdgeMatrix(this->Velocity.data(), ids) * DmInv;
    const Matrix3 P = FirstPiolaKirchhoff(F, &Fdot, this->MaterialOf(tet), this->Settings.Law);
    Matrix3 sigma, G;
    CauchyStress(P, F, this->Settings.Law, sigma, G);
    double frequency;
    const double softening = this->Settings.TimeStep > 0.0
      ? this->Softening[tet]
      : this->CurrentSoftening(tet, F.transpose() * F, frequency); // as the force pass
    this->StressCache.emplace_back();
    this->StressCacheTets.push_back(tet);
    TetSplit& out = this->StressCache.back();
    SplitNodalForces(sigma, PositivePart(sigma), G, DmInv, this->Volume[tet] * softening,
      out.Tensile, out.Compressive);
    slot = static_cast<Id>(this->StressCache.size()) - 1;
  }
  return this->StressCache[slot];
}

void FractureSimulation::PrecomputeSplitForces(const std::vector<Id>& nodes)
{
  std::vector<Id> tets;
  for (Id p : nodes)
  {
    for (Id t : this->Mesh.GetPointTets(p))
    {
      Id& slot = this->StressCacheSlot[t];
      if (slot == -1)
      {
        slot = -2; // queued
        tets.push_back(t);
      }
    }
  }
  const bool batched = this->Settings.Law == MaterialLaw::StVenantKirchhoff;
  const Id* connectivity = this->Mesh.GetTets().data();
  const double* X = this->Mesh.GetMaterialPoints().data();
  const double* x = this->Mesh.GetWorldPoints().data();
  const double* v = this->Velocity.data();
  TetBatch b;
  for (std::size_t i0 = 0; i0 < tets.size(); i0 += TetBatchWidth)
  {
    const int count = static_cast<int>(std::min<std::size_t>(TetBatchWidth, tets.size() - i0));
    if (batched)
    {
      for (int l = 0; l < count; ++l)
      {
        const Id* ids = connectivity + 4 * tets[i0 + l];
        for (int k = 0; k < 4; ++k)
        {
          for (int i = 0; i < 3; ++i)
          {
            b.Reference[k][i][l] = X[3 * ids[k] + i];
            b.World[k][i][l] = x[3 * ids[k] + i];
            b.Velocity[k][i][l] = this->Damped ? v[3 * ids[k] + i] : 0.0;
          }
        }
        const ElasticMaterial& m = this->MaterialOf(tets[i0 + l]);
        b.Lambda[l] = m.Lambda;
        b.Mu[l] = m.Mu;
        b.Phi[l] = m.Phi;
        b.Psi[l] = m.Psi;
      }
      EvaluateBatch(b, count, MaterialLaw::StVenantKirchhoff, this->Damped, false);
    }
    for (int l = 0; l < count; ++l)
    {
      const Id t = tets[i0 + l];
      this->StressCacheSlot[t] = -1;
      if (!batched || b.Status[l] != TetEvaluated)
      {
        this->SplitForcesCached(t);
        continue;
      }
      double softening = this->Softening[t];
      if (!(this->Settings.TimeStep > 0.0)) // as SplitForcesCached
      {
        Matrix3 F;
        for (int k = 0; k < 9; ++k)
        {
          F(k / 3, k % 3) = b.F[k][l];
        }
        double frequency;
        softening = this->CurrentSoftening(t, F.transpose() * F, frequency);
      }
      TetSplit split;
      for (int k = 0; k < 4; ++k)
      {
        for (int i = 0; i < 3; ++i)
        {
          split.Tensile(i, k) = softening * b.Tensile[k][i][l];
          split.Compressive(i, k) = softening * b.Compressive[k][i][l];
        }
      }
      this->StressCacheSlot[t] = static_cast<Id>(this->StressCache.size());
      this->StressCache.push_back(split);
      this->StressCacheTets.push_back(t);
    }
  }
}

void FractureSimulation::ClearStressCache()
{
  // Only the slots used this step: a fill over every tet would cost O(mesh) per step.
  for (Id t : this->StressCacheTets)
  {
    this->StressCacheSlot[t] = -1;
  }
  this->StressCacheTets.clear();
  this->StressCache.clear();
}

double FractureSimulation::SeparationEigen(Id node, double threshold, double direction[3])
{
  double tensile[3] = { 0, 0, 0 }, compressive[3] = { 0, 0, 0 }, mDifference[6] = { 0 };
  for (Id t : this->Mesh.GetPointTets(node))
  {
    const TetSplit& stress = this->SplitForcesCached(t);
    const int k = LocalIndex(&this->Mesh.GetTets()[4 * t], node);
    const Vector3 fp = stress.Tensile.col(k), fm = stress.Compressive.col(k);
    for (int i = 0; i < 3; ++i)
    {
      tensile[i] += fp(i);
      compressive[i] += fm(i);
    }
    AddOuterOverNorm(fp.data(), 1.0, mDifference);
    AddOuterOverNorm(fm.data(), -1.0, mDifference);
  }
  double separation[6];
  SeparationTensor(tensile, compressive, mDifference, separation);
  if (LargestEigenvalueBelow(separation, threshold))
  {
    return -std::numeric_limits<double>::infinity();
  }
  Vector3 values;
  Matrix3 vectors;
  SymmetricEigen(LoadSymmetric(separation), values, vectors);
  for (int i = 0; i < 3; ++i)
  {
    direction[i] = vectors(i, 0);
  }
  return values(0);
}

double FractureSimulation::NodeToughness(Id node) const
{
  if (this->Settings.TetToughnesses.empty())
  {
    return this->Settings.Toughness;
  }
  double least = std::numeric_limits<double>::infinity();
  for (Id t : this->Mesh.GetPointTets(node))
  {
    least = std::min(least, this->Settings.TetToughnesses[this->Mesh.GetParents()[t]]);
  }
  return least;
}

std::vector<FractureSimulation::Candidate> FractureSimulation::FindFractureCandidates()
{
  std::vector<Candidate> candidates;
  const Id numberOfPoints = this->Mesh.GetNumberOfPoints();
  // The nodes whose bound passes their toughness need their tets' exact split: all at once.
  std::vector<Id> tested;
  std::vector<double> toughnesses;
  for (Id p = 0; p < numberOfPoints; ++p)
  {
    if (this->Bound[p] > this->LeastToughness && this->Time >= this->ReadyTime[p] &&
      !this->Mesh.GetPointTets(p).empty())
    {
      const double toughness = this->NodeToughness(p);
      if (this->Bound[p] > toughness)
      {
        tested.push_back(p);
        toughnesses.push_back(toughness);
      }
    }
  }
  this->PrecomputeSplitForces(tested);
  for (std::size_t i = 0; i < tested.size(); ++i)
  {
    Candidate c;
    const double largest = this->SeparationEigen(tested[i], toughnesses[i], c.Normal);
    if (largest > toughnesses[i])
    {
      c.Margin = largest - toughnesses[i];
      c.Node = tested[i];
      candidates.push_back(c);
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
    [](const Candidate& a, const Candidate& b) { return a.Margin > b.Margin; });
  return candidates;
}

int FractureSimulation::Fracture()
{
  if (!(this->LeastToughness > 0.0) || this->Settings.MaxSplitsPerStep == 0)
  {
    return 0;
  }
  std::vector<Candidate> candidates = this->FindFractureCandidates();
  if (candidates.empty())
  {
    this->ClearStressCache();
    this->EndPhase(FractureTestPhase);
    return 0;
  }
  this->EndPhase(FractureTestPhase);

  int splits = 0;
  std::vector<char> touched(this->Mesh.GetNumberOfPoints(), 0);
  for (Candidate& c : candidates)
  {
    if (splits >= this->Settings.MaxSplitsPerStep)
    {
      break;
    }
    // A split nearby changed this node's tets: test it again as it is now, once a crack
    // could have reached it.
    if (touched[c.Node])
    {
      const double toughness = this->NodeToughness(c.Node);
      if (this->Time < this->ReadyTime[c.Node] ||
        this->SeparationEigen(c.Node, toughness, c.Normal) <= toughness)
      {
        continue;
      }
    }
    if (this->SplitNode(c, touched))
    {
      ++splits;
    }
  }
  this->ClearStressCache();
  this->IncidenceStale |= splits > 0;
  this->SurfaceStale |= splits > 0;
  this->EndPhase(SplitPhase);
  return splits;
}

void FractureSimulation::SeparatePinchedNodes()
{
  // Pieces that splits or removed tets left joined only at a node, or along an edge, come
  // apart there (FractureSplit::SeparatePinchedNodes): a single node would otherwise hold them
  // together for good, as a hinge no crack can open. Where they can be: the points of the split
  // nodes' tets before and of the tets the splits made, those of the removed tets, and every
  // copy of those points (the other sides of older cracks through them). No wait for the crack
  // speed: the crack faces around such a node are there already, made by splits that delayed their
  // own neighbours; coming apart is topology, not a new crack (so the crack time stays the
  // splits').
  if (this->PinchCandidates.empty())
  {
    return;
  }
  std::vector<Id> nodes;
  for (Id p : this->PinchCandidates)
  {
    const std::vector<Id>& copies = this->Mesh.GetCopies(this->Mesh.GetCanonical(p));
    nodes.insert(nodes.end(), copies.begin(), copies.end());
  }
  this->PinchCandidates.clear();
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  const Id before = this->Mesh.GetNumberOfPoints();
  const std::vector<Id> copies = this->Mesh.SeparatePinchedNodes(nodes);
  if (copies.empty())
  {
    return;
  }
  this->PinchedNodes += static_cast<long>(copies.size());
  std::vector<Id> affected;
  this->InheritNewPoints(before, affected, false); // the copies
  for (Id copy : copies)
  {
    affected.push_back(this->Mesh.GetOrigins()[copy].A); // and the nodes they came from
  }
  const std::size_t copiesEnd = affected.size();
  for (std::size_t i = 0; i < copiesEnd; ++i)
  {
    for (Id t : this->Mesh.GetPointTets(affected[i]))
    {
      const Id* v = &this->Mesh.GetTets()[4 * t];
      affected.insert(affected.end(), v, v + 4);
    }
  }
  std::sort(affected.begin(), affected.end());
  affected.erase(std::unique(affected.begin(), affected.end()), affected.end());
  this->UpdateMasses(affected); // each copy takes its tets' mass: momentum stays exact
  this->IncidenceStale = true;
  this->SurfaceStale = true;
}

bool FractureSimulation::SplitNode(const Candidate& c, std::vector<char>& touched)
{
  // The node's neighbours before the split: a crack from it reaches them no sooner than
  // their distance allows.
  std::vector<Id> affected;
  for (Id t : this->Mesh.GetPointTets(c.Node))
  {
    const Id* v = &this->Mesh.GetTets()[4 * t];
    affected.insert(affected.end(), v, v + 4);
  }
  const Id before = this->Mesh.GetNumberOfPoints();
  if (!this->Mesh.Split(c.Node, c.Normal, this->Settings.Split))
  {
    return false;
  }
  ++this->FractureEvents;
  this->InheritNewPoints(before, affected);
  touched.resize(this->Mesh.GetNumberOfPoints(), 1);
  const std::vector<Id> reshaped = this->Mesh.GetReshapedTets();
  this->UpdateTets(reshaped);
  for (Id t : reshaped)
  {
    if (this->Mesh.GetTetQuality(t) < this->Settings.SliverQuality)
    {
      this->Slivers.push_back(t);
    }
  }
  this->Reshaped.insert(this->Reshaped.end(), reshaped.begin(), reshaped.end());
  const Id* connectivity = this->Mesh.GetTets().data();
  for (Id t : reshaped)
  {
    affected.insert(affected.end(), connectivity + 4 * t, connectivity + 4 * t + 4);
  }
  std::sort(affected.begin(), affected.end());
  affected.erase(std::unique(affected.begin(), affected.end()), affected.end());
  this->UpdateMasses(affected);
  this->PinchCandidates.insert(this->PinchCandidates.end(), affected.begin(), affected.end());
  const double* X = this->Mesh.GetMaterialPoints().data();
  const double* origin = X + 3 * c.Node;
  for (Id p : affected)
  {
    touched[p] = 1;
    const double* Xp = X + 3 * p;
    const double distance = std::sqrt((Xp[0] - origin[0]) * (Xp[0] - origin[0]) +
      (Xp[1] - origin[1]) * (Xp[1] - origin[1]) + (Xp[2] - origin[2]) * (Xp[2] - origin[2]));
    this->ReadyTime[p] = std::max(this->ReadyTime[p], this->Time + distance / this->CrackSpeed);
  }
  return true;
}

void FractureSimulation::InheritNewPoints(Id before, std::vector<Id>& affected, bool cracked)
{
  // New points: velocity and fixedness by where they came from (a copy, or a point on an
  // edge, interpolated like its position); cracked canonical points get the time.
  const Id after = this->Mesh.GetNumberOfPoints();
  this->Velocity.resize(3 * after);
  this->Force.resize(3 * after, 0.0);
  this->Bound.resize(after, 0.0);
  this->Mass.resize(after, 0.0);
  this->Fixed.resize(after, 0);
  this->CrackTime.resize(after, std::numeric_limits<double>::infinity());
  this->ReadyTime.resize(after, 0.0);
  const std::vector<FractureSplit::PointOrigin>& origins = this->Mesh.GetOrigins();
  for (Id p = before; p < after; ++p)
  {
    const FractureSplit::PointOrigin& o = origins[p];
    this->ReadyTime[p] =
      o.B < 0 ? this->ReadyTime[o.A] : std::max(this->ReadyTime[o.A], this->ReadyTime[o.B]);
    for (int i = 0; i < 3; ++i)
    {
      const double a = this->Velocity[3 * o.A + i];
      this->Velocity[3 * p + i] = o.B < 0 ? a : a + o.T * (this->Velocity[3 * o.B + i] - a);
    }
    this->Fixed[p] = this->Fixed[o.A] && (o.B < 0 || this->Fixed[o.B]);
    if (o.B < 0 && cracked)
    {
      double& when = this->CrackTime[this->Mesh.GetCanonical(p)];
      when = std::min(when, this->Time);
    }
    affected.push_back(p);
  }
}

void FractureSimulation::RefreshSurface()
{
  if (!this->SurfaceStale)
  {
    return;
  }
  const Id n = this->Mesh.GetNumberOfPoints();
  std::vector<Id> faces, faceTets;
  std::vector<char> isCrack;
  std::vector<Id> fragmentOfTet;
  const Id fragments = this->Mesh.ComputeSurface(&faces, &isCrack, &faceTets, &fragmentOfTet);
  // Nothing to meet before a crack, unless the body came in several pieces.
  this->Cracked = fragments > 1 || std::find(isCrack.begin(), isCrack.end(), 1) != isCrack.end();
  std::vector<Id> opposite(faceTets.size()), faceFragment(faceTets.size()), pointFragment(n, -1);
  const Id* connectivity = this->Mesh.GetTets().data();
  for (std::size_t f = 0; f < faceTets.size(); ++f)
  {
    const Id* v = connectivity + 4 * faceTets[f];
    const Id* face = &faces[3 * f];
    faceFragment[f] = fragmentOfTet[faceTets[f]];
    for (int k = 0; k < 3; ++k)
    {
      pointFragment[face[k]] = faceFragment[f];
    }
    opposite[f] = v[3];
    for (int k = 0; k < 4; ++k)
    {
      if (v[k] != face[0] && v[k] != face[1] && v[k] != face[2])
      {
        opposite[f] = v[k];
      }
    }
  }
  std::vector<Id> canonical(n);
  for (Id p = 0; p < n; ++p)
  {
    canonical[p] = this->Mesh.GetCanonical(p);
  }
  this->Contact.SetSurface(std::move(faces), std::move(opposite), std::move(faceFragment), isCrack,
    std::move(pointFragment), canonical, this->Mesh.GetTets(), this->Mesh.GetWorldPoints());
  this->SurfaceStale = false;
}

void FractureSimulation::ComputeContact(std::vector<Vector3>& sphereForce)
{
  const SimulationSettings& s = this->Settings;
  this->ContactForce.assign(3 * static_cast<std::size_t>(this->Mesh.GetNumberOfPoints()), 0.0);
  if (s.Spheres.empty() && !s.FragmentContact)
  {
    return;
  }
  this->EndPhase(UpdatePhase);
  this->RefreshSurface();
  this->EndPhase(SurfacePhase);
  if (s.Spheres.empty() && !(s.FragmentContact && this->Cracked))
  {
    return;
  }
  SurfaceContact::Parameters parameters;
  parameters.BetweenPieces = s.FragmentContact;
  parameters.Stiffness = this->ContactStiffness;
  parameters.Damping = 2.0 * s.ContactDamping * std::sqrt(this->ContactStiffness);
  parameters.Friction = s.Friction;
  parameters.SeparationSpeed = s.ContactSeparationSpeed;
  parameters.TimeStep = this->Dt;
  this->SphereForce.assign(3 * s.Spheres.size(), 0.0);
  this->Contact.AddForces(this->Mesh.GetWorldPoints(), this->Velocity, this->Mass, this->Fixed,
    this->Force, s.Spheres, parameters, this->ContactForce, this->SphereForce);
  for (std::size_t i = 0; i < s.Spheres.size(); ++i)
  {
    sphereForce[i] = Vector3(&this->SphereForce[3 * i]);
  }
  this->EndPhase(ContactPhase);
}

double FractureSimulation::GetDeepestPenetration()
{
  this->RefreshSurface();
  const double h = this->Contact.GetMedianEdge();
  return h > 0.0 ? this->Contact.DeepestPenetration(this->Mesh.GetWorldPoints()) / h : 0.0;
}

double FractureSimulation::GetSpherePenetration() const
{
  double deepest = 0.0;
  const std::vector<double>& x = this->Mesh.GetWorldPoints();
  for (const RigidSphere& s : this->Settings.Spheres)
  {
    for (std::size_t p = 0; p < x.size() / 3; ++p)
    {
      const Vector3 r = Vector3(&x[3 * p]) - Vector3(s.Center);
      deepest = std::max(deepest, (s.Radius - r.norm()) / s.Radius);
    }
  }
  return deepest;
}

std::string FractureSimulation::Integrate()
{
  // The trial velocities v + dt a, every force explicit (contact, friction and the damping
  // at the current velocity included): the new velocities without damping.
  std::vector<Vector3> sphereForce(this->Settings.Spheres.size(), Vector3::Zero());
  this->ComputeTrialVelocities(sphereForce);
  if (this->ImplicitNow)
  {
    this->DampTrialVelocities();
  }
  // With a separation speed the contact also acts on velocities and positions.
  const bool parting =
    this->Settings.FragmentContact && this->Settings.ContactSeparationSpeed > 0.0;
  if (parting)
  {
    this->Contact.StopClosing(this->Trial, this->Mass, this->Fixed);
  }
  const std::string error = this->MovePoints();
  if (!error.empty())
  {
    return error;
  }
  if (parting)
  {
    this->Contact.PushOut(this->Mesh.GetWorldPoints(), this->Velocity, this->Mass, this->Fixed,
      this->Settings.ContactSeparationSpeed, this->Dt);
  }
  this->MoveSpheres(sphereForce);
  this->Time += this->Dt;
  ++this->Steps;
  this->EndPhase(UpdatePhase);
  return std::string();
}

void FractureSimulation::ComputeTrialVelocities(std::vector<Vector3>& sphereForce)
{
  const SimulationSettings& s = this->Settings;
  const double dt = this->Dt;
  const double k = this->ContactStiffness;
  const double damping = 2.0 * s.ContactDamping * std::sqrt(k);
  const double* x = this->Mesh.GetWorldPoints().data();
  const Id n = this->Mesh.GetNumberOfPoints();
  this->Trial.resize(3 * n);
  this->ComputeContact(sphereForce);
  for (Id p = 0; p < n; ++p)
  {
    const double* xp = x + 3 * p;
    const double* vp = &this->Velocity[3 * p];
    double* trial = &this->Trial[3 * p];
    const double m = this->Mass[p];
    if (this->Fixed[p] || !(m > 0.0))
    {
      // Prescribed motion: a fixed node keeps its velocity (zero: clamped).
      std::copy(vp, vp + 3, trial);
      continue;
    }
    Vector3 a(this->Force[3 * p] / m + s.Gravity[0], this->Force[3 * p + 1] / m + s.Gravity[1],
      this->Force[3 * p + 2] / m + s.Gravity[2]);
    Vector3 velocity(vp[0], vp[1], vp[2]);
    a += Vector3(&this->ContactForce[3 * p]) / m;
    velocity += dt * a;
    const double depth = s.GroundHeight - xp[2];
    if (s.Ground && depth > 0.0)
    {
      PushOffGround(k, damping, s.Friction, dt, depth, vp[2], velocity.data());
    }
    trial[0] = velocity(0);
    trial[1] = velocity(1);
    trial[2] = velocity(2);
  }
}

void FractureSimulation::DampTrialVelocities()
{
  const Id n = this->Mesh.GetNumberOfPoints();
  // M (trial - v) = dt f: solve (M + dt C) dv = dt f instead (see the header).
  this->DampingRhs.resize(3 * n);
  for (Id i = 0; i < 3 * n; ++i)
  {
    this->DampingRhs[i] = this->Mass[i / 3] * (this->Trial[i] - this->Velocity[i]);
  }
  // Stiff tets: their elastic force at the new positions, linearised, f(x + dt v+) ~ f(x) -
  // dt K v+: (M + dt C + dt^2 K) dv = dt f - dt^2 K v (K their material stiffness and the
  // tensile part of their geometric one).
  this->UpdateStiffTets();
  const double dt2 = this->Dt * this->Dt;
  for (std::size_t i = 0; i < this->StiffTets.size(); ++i)
  {
    const Id t = this->StiffTets[i];
    ElasticMaterial form = this->MaterialOf(t);
    form.Phi = form.Lambda;
    form.Psi = form.Mu;
    double columns[12];
    StoreNodalColumns(this->ImplicitColumns(t, this->Velocity, form, 1.0), columns);
    const Id* ids = &this->Mesh.GetTets()[4 * t];
    for (int k = 0; k < 4; ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        this->DampingRhs[3 * ids[k] + c] -= dt2 * columns[3 * k + c];
      }
    }
  }
  this->EndPhase(UpdatePhase);
  // Start the solve from the last two steps' dv extrapolated: the accelerations change
  // smoothly, and this guess saves 40 % of the iterations where nothing breaks (bowl-1).
  // After splits (new points) the last dv alone.
  std::swap(this->PreviousDeltaV, this->LastDeltaV);
  this->LastDeltaV = this->DeltaV;
  if (this->PreviousDeltaV.size() == this->DeltaV.size() &&
    this->DeltaV.size() == 3 * static_cast<std::size_t>(n))
  {
    for (Id i = 0; i < 3 * n; ++i)
    {
      this->DeltaV[i] = 2.0 * this->DeltaV[i] - this->PreviousDeltaV[i];
    }
  }
  this->SolveDamping(this->DampingRhs, this->DeltaV);
  this->EndPhase(DampingSolvePhase);
  for (Id i = 0; i < 3 * n; ++i)
  {
    this->Trial[i] = this->Velocity[i] + this->DeltaV[i];
  }
}

std::string FractureSimulation::MovePoints()
{
  const double dt = this->Dt;
  const Id n = this->Mesh.GetNumberOfPoints();
  for (Id p = 0; p < n; ++p)
  {
    const double* trial = &this->Trial[3 * p];
    const double speed2 = trial[0] * trial[0] + trial[1] * trial[1] + trial[2] * trial[2];
    if (!std::isfinite(speed2) || speed2 > 16.0 * this->WaveSpeed * this->WaveSpeed)
    {
      std::ostringstream message;
      message << "step " << this->Steps << " (t = " << this->Time << " s): node " << p
              << (std::isfinite(speed2) ? " moves at over 4 times the elastic wave speed ("
                                        : " has a non-finite velocity (")
              << std::sqrt(speed2) << " m/s, wave speed " << this->WaveSpeed
              << " m/s); the time step " << dt
              << " s is likely too large for the material and mesh (lower the Courant number "
                 "or the time step), or the material constants are wrong";
      return message.str();
    }
    double* vp = &this->Velocity[3 * p];
    double* xp = &this->Mesh.GetWorldPoints()[3 * p];
    for (int i = 0; i < 3; ++i)
    {
      vp[i] = trial[i];
      xp[i] += dt * vp[i];
    }
  }
  return std::string();
}

void FractureSimulation::MoveSpheres(const std::vector<Vector3>& sphereForce)
{
  const SimulationSettings& s = this->Settings;
  const double dt = this->Dt;
  const double k = this->ContactStiffness;
  for (std::size_t i = 0; i < s.Spheres.size(); ++i)
  {
    RigidSphere& sphere = this->Settings.Spheres[i];
    const double vz = sphere.Velocity[2];
    for (int c = 0; c < 3; ++c)
    {
      sphere.Velocity[c] +=
        dt * (sphereForce[i](c) / sphere.Mass + (s.SphereGravity ? s.Gravity[c] : 0.0));
    }
    // The ground holds the sphere as it holds the nodes (a ball dropped behind a wall no
    // longer sinks into it).
    const double depth = s.GroundHeight - (sphere.Center[2] - sphere.Radius);
    if (s.Ground && depth > 0.0)
    {
      PushOffGround(
        k, 2.0 * s.ContactDamping * std::sqrt(k), s.Friction, dt, depth, vz, sphere.Velocity);
    }
    for (int c = 0; c < 3; ++c)
    {
      sphere.Center[c] += dt * sphere.Velocity[c];
    }
  }
}

void FractureSimulation::GatherColumns(std::vector<double>& out)
{
  out.resize(3 * static_cast<std::size_t>(this->Mesh.GetNumberOfPoints()));
  const double* columns = this->TetForces.data();
  this->ParallelFor(this->Mesh.GetNumberOfPoints(),
    [&](Id begin, Id end)
    {
      for (Id p = begin; p < end; ++p)
      {
        double f[3] = { 0.0, 0.0, 0.0 };
        for (Id i = this->IncidenceStart[p]; i < this->IncidenceStart[p + 1]; ++i)
        {
          const Id offset = this->Incidence[i]; // 16 t + k
          const double* in = columns + (offset - (offset & 15)) + 3 * (offset & 15);
          f[0] += in[0];
          f[1] += in[1];
          f[2] += in[2];
        }
        std::copy(f, f + 3, &out[3 * p]);
      }
    });
}

Matrix3 FractureSimulation::DampingDeformation(Id tet, Matrix3& DmInv) const
{
  DmInv = LoadRowMajor(&this->DmInverse[9 * tet]);
  const std::int32_t stiff = this->StiffSlot.empty() ? -1 : this->StiffSlot[tet];
  if (stiff >= 0)
  {
    return LoadRowMajor(&this->StiffDeformation[9 * stiff]);
  }
  return this->Settings.Law == MaterialLaw::Linear
    ? Matrix3::Identity()
    : Matrix3(
        EdgeMatrix(this->Mesh.GetWorldPoints().data(), &this->Mesh.GetTets()[4 * tet]) * DmInv);
}

void FractureSimulation::ApplyDamping(const std::vector<double>& w, std::vector<double>& out)
{
  // C w = sum over tets of V0 Fd S(w) grad N_k at vertex k, S(w) = phi tr(R) I + psi (R + R^T),
  // R = Fd^T (dF/dt for velocities w), Fd = F (the identity for the linear law): minus the
  // damping force the velocities w would feel. TetForces' columns are free by now.
  this->ParallelFor(this->Mesh.GetNumberOfTets(),
    [&](Id begin, Id end)
    {
      for (Id t = begin; t < end; ++t)
      {
        const std::int32_t stiff = this->StiffSlot[t];
        const Matrix3 H = stiff < 0
          ? this->ImplicitColumns(t, w, this->MaterialOf(t), 0.0)
          : this->ImplicitColumns(t, w, this->StiffOperator[stiff], this->Dt);
        StoreNodalColumns(H, &this->TetForces[16 * t]);
      }
    });
  this->GatherColumns(out);
}

Matrix3 FractureSimulation::ImplicitColumns(
  Id t, const std::vector<double>& w, const ElasticMaterial& form, double geometric) const
{
  // The strain-rate form phi tr(R) I + psi (R + R^T), R = Fd^T dF (dF = W Dm^-1 for the nodal
  // vectors w), is the damping's with (phi, psi) and StVK's material stiffness with
  // (lambda, mu); a stiff tet adds its geometric stiffness dF S+ (S+: the tensile part of its
  // stress).
  Matrix3 DmInv;
  const Matrix3 F = this->DampingDeformation(t, DmInv);
  const Matrix3 dF = EdgeMatrix(w.data(), &this->Mesh.GetTets()[4 * t]) * DmInv;
  const double scale = this->Volume[t] * this->StepSoftening[t];
  const Matrix3 S = StrainRateStress(F.transpose() * dF, form);
  Matrix3 H = scale * F * S * DmInv.transpose();
  if (geometric != 0.0)
  {
    H += (scale * geometric) * dF * LoadSymmetric(&this->StiffStress[6 * this->StiffSlot[t]]) *
      DmInv.transpose();
  }
  return H;
}

void FractureSimulation::UpdateStiffTets()
{
  // Per stiff tet: the form of C + dt K_material (phi + dt lambda, psi + dt mu) and the
  // tensile part of its second Piola-Kirchhoff stress, for the geometric stiffness (its
  // compressive part stays explicit: a negative stiffness limits no step).
  // The form's F is the tet's, but a crushed one (a stretch under the inversion floor) takes
  // its stretches there raised to 1 (RaiseCrushedStretches): StVK's form at its own F would be
  // almost no stiffness along the crushed direction, where the invertible extension pushes
  // with lambda + 2 mu, and the linearised step would not hold it (a glass tet inverted in a
  // step). Its damping is then taken at that F too.
  const double dt = this->Dt;
  const double floor = this->Settings.InversionStretch;
  const Id* connectivity = this->Mesh.GetTets().data();
  const double* x = this->Mesh.GetWorldPoints().data();
  const std::size_t count = this->StiffTets.size();
  this->StiffOperator.resize(count);
  this->StiffStress.resize(6 * count);
  this->StiffDeformation.resize(9 * count);
  for (std::size_t i = 0; i < count; ++i)
  {
    const Id t = this->StiffTets[i];
    const ElasticMaterial& m = this->MaterialOf(t);
    ElasticMaterial& form = this->StiffOperator[i];
    form = m;
    form.Phi = m.Phi + dt * m.Lambda;
    form.Psi = m.Psi + dt * m.Mu;
    const Matrix3 F = EdgeMatrix(x, connectivity + 4 * t) * LoadRowMajor(&this->DmInverse[9 * t]);
    Matrix3 formF = this->Settings.Law == MaterialLaw::Linear ? Matrix3::Identity() : F;
    Matrix3 tensile = Matrix3::Zero();
    if (this->Settings.Law == MaterialLaw::StVenantKirchhoff)
    {
      if (floor > 0.0 && !StretchesAtLeast(F.transpose() * F, floor))
      {
        formF = RaiseCrushedStretches(F, floor);
      }
      Vector3 values;
      Matrix3 vectors;
      SymmetricEigen(StVenantKirchhoffPK2(F, nullptr, m), values, vectors);
      tensile = vectors * values.cwiseMax(0.0).asDiagonal() * vectors.transpose();
    }
    StoreSymmetric(tensile, &this->StiffStress[6 * i]);
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&this->StiffDeformation[9 * i]) =
      formF;
  }
}

void FractureSimulation::UpdateDampingPreconditioner()
{
  // Block k of C for one tet: V0 Fd ((phi + psi) g g^T + psi |g|^2 I) Fd^T, g = grad N_k.
  // Stored per tet as a = sqrt(dt V0 (phi + psi)) Fd g (3 per vertex) and
  // dt V0 psi |g|^2 tr(Fd Fd^T) / 3 (one per vertex) in TetForces' 16 slots.
  const double dt = this->Dt;
  this->ParallelFor(this->Mesh.GetNumberOfTets(),
    [&](Id begin, Id end)
    {
      for (Id t = begin; t < end; ++t)
      {
        Matrix3 DmInv;
        const Matrix3 F = this->DampingDeformation(t, DmInv);
        const std::int32_t stiff = this->StiffSlot[t];
        const ElasticMaterial& m = stiff < 0 ? this->MaterialOf(t) : this->StiffOperator[stiff];
        const double scale = dt * this->Volume[t] * this->StepSoftening[t];
        const double rank = std::sqrt(scale * (m.Phi + m.Psi));
        const double isotropic = scale * m.Psi * F.squaredNorm() / 3.0;
        const Matrix3 tensile =
          stiff < 0 ? Matrix3::Zero() : Matrix3(LoadSymmetric(&this->StiffStress[6 * stiff]));
        double* slots = &this->TetForces[16 * t];
        Vector3 g0 = Vector3::Zero();
        for (int k = 0; k < 4; ++k)
        {
          Vector3 g;
          if (k < 3)
          {
            g = DmInv.row(k).transpose();
            g0 -= g;
          }
          else
          {
            g = g0;
          }
          const int vertex = k < 3 ? k + 1 : 0;
          const Vector3 a = rank * (F * g);
          std::copy(a.data(), a.data() + 3, slots + 3 * vertex);
          slots[12 + vertex] = isotropic * g.squaredNorm();
          if (stiff >= 0)
          {
            slots[12 + vertex] += scale * dt * g.dot(tensile * g); // dt^2 V g^T S+ g I
          }
        }
      }
    });
  const Id n = this->Mesh.GetNumberOfPoints();
  this->BlockInverse.resize(6 * n);
  const double* slots = this->TetForces.data();
  this->ParallelFor(n,
    [&](Id begin, Id end)
    {
      for (Id p = begin; p < end; ++p)
      {
        Matrix3 B = this->Mass[p] * Matrix3::Identity();
        for (Id i = this->IncidenceStart[p]; i < this->IncidenceStart[p + 1]; ++i)
        {
          const Id offset = this->Incidence[i]; // 16 t + k
          const int k = static_cast<int>(offset & 15);
          const double* tet = slots + (offset - k);
          const Eigen::Map<const Vector3> a(tet + 3 * k);
          B += a * a.transpose();
          B.diagonal().array() += tet[12 + k];
        }
        const Matrix3 inverse = B(0, 0) > 0.0 ? Matrix3(B.inverse()) : Matrix3::Identity();
        StoreSymmetric(inverse, &this->BlockInverse[6 * p]);
      }
    });
}

void FractureSimulation::SolveDamping(const std::vector<double>& rhs, std::vector<double>& dv)
{
  // Preconditioned conjugate gradients on the free nodes (fixed and massless nodes keep
  // dv = 0), A = M + dt C, started from the last step's dv.
  const Id n = this->Mesh.GetNumberOfPoints();
  const double dt = this->Dt;
  std::vector<char> free(n);
  for (Id p = 0; p < n; ++p)
  {
    free[p] = !this->Fixed[p] && this->Mass[p] > 0.0;
  }
  dv.resize(3 * n, 0.0);
  std::vector<double>& r = this->Residual;
  std::vector<double>& z = this->Preconditioned;
  std::vector<double>& d = this->Search;
  std::vector<double>& q = this->Product;
  r.resize(3 * n);
  z.resize(3 * n);
  d.resize(3 * n);
  // The preconditioner only steers convergence: it is refreshed every few steps, after splits
  // and when the step changed, not every step (it costs about two products with C).
  if (this->BlockInverse.size() != 6 * static_cast<std::size_t>(n) || // splits add points
    this->Steps >= this->PreconditionerStep + 8 || this->StiffTets != this->PreconditionerStiff ||
    std::abs(dt - this->PreconditionerDt) > 0.1 * this->PreconditionerDt)
  {
    this->UpdateDampingPreconditioner();
    this->PreconditionerStep = this->Steps;
    this->PreconditionerDt = dt;
    this->PreconditionerStiff = this->StiffTets;
  }
  auto precondition = [this](const std::vector<double>& in, std::vector<double>& out)
  { return this->PreconditionDamping(in, out); };
  // q = A u over the free nodes.
  auto apply = [&](std::vector<double>& u)
  {
    this->ApplyDamping(u, q);
    for (Id i = 0; i < 3 * n; ++i)
    {
      q[i] = free[i / 3] ? this->Mass[i / 3] * u[i] + dt * q[i] : 0.0;
    }
  };
  for (Id i = 0; i < 3 * n; ++i)
  {
    dv[i] = free[i / 3] ? dv[i] : 0.0;
    r[i] = free[i / 3] ? rhs[i] : 0.0;
  }
  const double target =
    this->Settings.DampingTolerance * this->Settings.DampingTolerance * precondition(r, z);
  apply(dv);
  for (Id i = 0; i < 3 * n; ++i)
  {
    r[i] -= q[i];
  }
  double rz = precondition(r, z);
  d = z;
  int iteration = 0;
  while (rz > target && iteration < this->Settings.MaxDampingIterations)
  {
    apply(d);
    double dq = 0.0;
    for (Id i = 0; i < 3 * n; ++i)
    {
      dq += d[i] * q[i];
    }
    if (!(dq > 0.0))
    {
      break; // nothing left to reduce (or a non-finite state, which the caller reports)
    }
    const double alpha = rz / dq;
    for (Id i = 0; i < 3 * n; ++i)
    {
      dv[i] += alpha * d[i];
      r[i] -= alpha * q[i];
    }
    const double next = precondition(r, z);
    const double beta = next / rz;
    rz = next;
    for (Id i = 0; i < 3 * n; ++i)
    {
      d[i] = z[i] + beta * d[i];
    }
    ++iteration;
  }
  this->DampingIterations += iteration;
  this->RestoreMomentum(rhs, free, dv);
}

double FractureSimulation::PreconditionDamping(
  const std::vector<double>& in, std::vector<double>& out) const
{
  double dot = 0.0;
  const Id n = this->Mesh.GetNumberOfPoints();
  for (Id p = 0; p < n; ++p)
  {
    const double* B = &this->BlockInverse[6 * p];
    const double* u = &in[3 * p];
    double* o = &out[3 * p];
    o[0] = B[0] * u[0] + B[3] * u[1] + B[5] * u[2];
    o[1] = B[3] * u[0] + B[1] * u[1] + B[4] * u[2];
    o[2] = B[5] * u[0] + B[4] * u[1] + B[2] * u[2];
    dot += u[0] * o[0] + u[1] * o[1] + u[2] * o[2];
  }
  return dot;
}

void FractureSimulation::RestoreMomentum(
  const std::vector<double>& rhs, const std::vector<char>& free, std::vector<double>& dv) const
{
  // C's rows sum to zero (internal forces), so the exact dv carries the impulse of rhs; the
  // truncated solve's residual does not sum to zero. A uniform velocity, which C does not
  // see, restores the momentum exactly when nothing is fixed (fixed nodes take reactions).
  const Id n = this->Mesh.GetNumberOfPoints();
  double impulse[3] = { 0.0, 0.0, 0.0 }, mass = 0.0;
  for (Id p = 0; p < n; ++p)
  {
    if (this->Fixed[p])
    {
      return;
    }
    for (int i = 0; i < 3; ++i)
    {
      impulse[i] += free[p] ? rhs[3 * p + i] - this->Mass[p] * dv[3 * p + i] : 0.0;
    }
    mass += free[p] ? this->Mass[p] : 0.0;
  }
  for (Id p = 0; p < n && mass > 0.0; ++p)
  {
    for (int i = 0; i < 3 && free[p]; ++i)
    {
      dv[3 * p + i] += impulse[i] / mass;
    }
  }
}

void FractureSimulation::RemoveBrokenTets()
{
  std::vector<Id> doomed;
  for (Id t : this->Slivers) // later splits of the step may have reshaped them
  {
    if (t < this->Mesh.GetNumberOfTets() &&
      this->Mesh.GetTetQuality(t) < this->Settings.SliverQuality)
    {
      doomed.push_back(t);
    }
  }
  this->Slivers.clear();
  for (Id t = 0; t < this->Mesh.GetNumberOfTets(); ++t)
  {
    if (this->Broken[t])
    {
      doomed.push_back(t);
    }
  }
  if (doomed.empty())
  {
    return;
  }
  // Highest first: the tet that moves into a removed slot is then never one still to go.
  std::sort(doomed.begin(), doomed.end(), std::greater<Id>());
  doomed.erase(std::unique(doomed.begin(), doomed.end()), doomed.end());
  std::vector<Id> points;
  for (Id t : doomed)
  {
    const Id* v = &this->Mesh.GetTets()[4 * t];
    const double share = 0.25 * this->DensityOf(t) * this->Volume[t];
    for (int k = 0; k < 4; ++k)
    {
      this->KeptMass[v[k]] += share; // the nodes keep the tet's mass: mass and momentum exact
      points.push_back(v[k]);
    }
    this->RemovedVolume += this->Volume[t];
    ++this->RemovedTets;
    const Id moved = this->Mesh.RemoveTet(t);
    if (moved >= 0)
    {
      std::copy_n(&this->DmInverse[9 * moved], 9, &this->DmInverse[9 * t]);
      std::copy_n(&this->TetForces[16 * moved], 16, &this->TetForces[16 * t]);
      std::copy_n(&this->CornerWeight[4 * moved], 4, &this->CornerWeight[4 * t]);
      for (std::vector<double>* a : { &this->Volume, &this->Softening, &this->StepSoftening,
             &this->Frequency, &this->StepLimit, &this->Credit })
      {
        (*a)[t] = (*a)[moved];
      }
      this->Broken[t] = this->Broken[moved];
      this->StressCacheSlot[t] = this->StressCacheSlot[moved];
    }
    const Id n = this->Mesh.GetNumberOfTets();
    this->DmInverse.resize(9 * n);
    this->TetForces.resize(16 * n);
    this->CornerWeight.resize(4 * n);
    for (std::vector<double>* a : { &this->Volume, &this->Softening, &this->StepSoftening,
           &this->Frequency, &this->StepLimit, &this->Credit })
    {
      a->resize(n);
    }
    this->Broken.resize(n);
    this->StressCacheSlot.resize(n);
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  this->UpdateMasses(points);
  this->IncidenceStale = true;
  this->SurfaceStale = true;
  // A removed bridge can leave a piece hanging on a node: those points are checked too.
  this->PinchCandidates.insert(this->PinchCandidates.end(), points.begin(), points.end());
}

const char* FractureSimulation::GetPhaseName(int phase)
{
  static const char* const names[NumberOfPhases] = { "forces", "fracture test", "splits", "surface",
    "contact", "damping solve", "update" };
  return phase >= 0 && phase < NumberOfPhases ? names[phase] : "";
}

void FractureSimulation::EndPhase(Phase phase)
{
  const auto now = std::chrono::steady_clock::now();
  this->PhaseSeconds[phase] += std::chrono::duration<double>(now - this->PhaseStart).count();
  this->PhaseStart = now;
}

double FractureSimulation::CreditOf(Id tet) const
{
  const MaterialLaw law = this->Settings.Law;
  return law == MaterialLaw::StVenantKirchhoff || law == MaterialLaw::Linear
    ? DampingCredit(this->MaterialOf(tet))
    : 0.0;
}

// Two upper bounds of the highest frequency of M^-1 K, each a sufficient condition for the
// step, and the step is the larger. The element bound: no mode is faster than the fastest tet
// alone with lumped masses rho V / 4 (the element eigenvalue theorem). The nodal bound:
// Gershgorin's circles by 3x3 blocks of M^-1 K, |K_ij| <= (lambda + 2 mu) V |grad N_i||grad N_j|
// per tet, row by row of the free nodes; it sees a node's whole mass, so that a small or thin
// tet among large ones (the splits' leftovers) no longer sets the step alone. The damping
// matrix has the same blocks with phi and psi, hence each bound's own damping ratio. With the
// damping implicit, both bounds also take its credit (ImplicitlyDampedStep).
double FractureSimulation::AutomaticStep()
{
  const SimulationSettings& s = this->Settings;
  // A node in contact also has the penalty spring, k per unit mass: w^2 = omega^2 + k. The
  // damping r omega^2 (zeta = r omega alone) is then zeta = r omega^2 / w.
  const double k =
    s.Ground || !s.Spheres.empty() || s.FragmentContact ? this->ContactStiffness : 0.0;
  const double inf = std::numeric_limits<double>::infinity();
  // Two steps per bound (tets, nodes): with the damping explicit (damped), and with it
  // implicit, where the damping also steadies the elasticity by the tet's credit.
  double damped = inf, implicit = inf;
  const bool uniform = s.TetMaterials.empty();
  const double ratio = DampingRatio(s.Material);
  double stiffest = 0.0;
  // Each tet's own step with the damping implicit, and with it explicit.
  const Id tets = this->Mesh.GetNumberOfTets();
  std::vector<double> own(tets, inf);
  for (Id t = 0; t < tets; ++t)
  {
    const double omega2 = this->StepLimit[t];
    if (!(omega2 > 0.0))
    {
      continue; // never deforms
    }
    // StepLimit carries the stiffening 1.5 s - 0.5 of the material part s = |F|^2 (or the
    // further softening of a stretched softened tet).
    const double material = std::min(
      omega2, this->Frequency[t] * std::max(1.0, (omega2 / this->Frequency[t] + 0.5) / 1.5));
    const double credit = this->Credit[t];
    own[t] = credit > 0.0 ? ImplicitlyDampedStep(material, omega2 - material + k, credit)
                          : ImplicitlyDampedStep(0.0, omega2 + k, 0.0);
    if (uniform)
    {
      stiffest = std::max(stiffest, omega2); // one material: the stiffest tet decides
    }
    else
    {
      damped =
        std::min(damped, this->ExplicitlyDampedStep(omega2, k, DampingRatio(this->MaterialOf(t))));
    }
  }
  // Stiff tets: those (with a credit) whose own step is below half the median tet's of the
  // mesh now, or below the step's caps (the initial median tet's elastic step, the penalty
  // spring's), are integrated implicitly (StiffTets) and do not bound the step: the small and
  // stretched tets that splits leave, not the mesh's typical ones, whose waves stay explicit.
  double threshold = 0.0;
  if (this->StiffTetsAllowed && s.ImplicitStiffTets && s.ImplicitDamping && !(s.TimeStep > 0.0))
  {
    std::vector<double> moving;
    moving.reserve(own.size());
    std::copy_if(own.begin(), own.end(), std::back_inserter(moving),
      [](double o) { return std::isfinite(o); });
    if (!moving.empty())
    {
      std::nth_element(moving.begin(), moving.begin() + moving.size() / 2, moving.end());
      threshold = std::min({ s.StiffStepFraction * moving[moving.size() / 2],
        this->MedianElasticStep, k > 0.0 ? this->ContactStepLimit : inf });
    }
  }
  this->StiffSlot.assign(tets, -1);
  this->StiffTets.clear();
  for (Id t = 0; t < tets; ++t)
  {
    if (this->CreditOf(t) > 0.0 && own[t] < threshold)
    {
      this->StiffSlot[t] = static_cast<std::int32_t>(this->StiffTets.size());
      this->StiffTets.push_back(t);
    }
    else
    {
      implicit = std::min(implicit, own[t]);
    }
  }
  if (uniform && stiffest > 0.0)
  {
    damped = this->ExplicitlyDampedStep(stiffest, k, ratio);
  }
  double nodalDamped, nodalImplicit;
  this->NodalSteps(k, nodalDamped, nodalImplicit);
  damped = std::max(damped, nodalDamped);
  implicit = std::max(implicit, nodalImplicit);
  // The damping steadies small tets, but the step stays within the median tet's elastic
  // limit, so that the waves are resolved as by the explicit scheme on a typical tet.
  implicit = std::min(implicit, this->MedianElasticStep);
  if (k > 0.0)
  {
    // Several damped springs on one node (a vertex, its edges and faces on a ball; several
    // pieces) are only stable at about the step that sets k: never beyond it.
    damped = std::min(damped, this->ContactStepLimit);
    implicit = std::min(implicit, this->ContactStepLimit);
  }
  // The damping solve costs about two force passes a step: it pays where the damping would
  // at least halve the explicit step (the paper's glass and bowls, not its coarse walls).
  const bool implicitPays = this->Damped && implicit > 2.0 * damped;
  this->ImplicitlyDampedStepLimit = implicitPays && std::isfinite(implicit) ? implicit : 0.0;
  this->ImplicitNow = implicitPays && s.ImplicitDamping;
  if (!this->ImplicitNow)
  {
    this->StiffSlot.assign(this->StiffSlot.size(), -1); // explicit: every tet in the step
    this->StiffTets.clear();
  }
  this->MaxStiffTets = std::max(this->MaxStiffTets, static_cast<long>(this->StiffTets.size()));
  const double step = this->ImplicitNow ? implicit : damped;
  return std::isfinite(step) ? step : this->MinimumTetStep; // else every tet is fixed
}

double FractureSimulation::ExplicitlyDampedStep(double omega2, double k, double ratio)
{
  const double w = std::sqrt(omega2 + k), zeta = ratio * omega2 / w;
  return (2.0 / w) * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

void FractureSimulation::NodalSteps(double k, double& damped, double& implicit)
{
  if (this->IncidenceStale)
  {
    this->UpdateIncidence();
    this->IncidenceStale = false;
  }
  const Id points = this->Mesh.GetNumberOfPoints();
  this->NodeSteps.resize(2 * points);
  this->ParallelFor(points,
    [this, k](Id begin, Id end)
    {
      const double inf = std::numeric_limits<double>::infinity();
      for (Id p = begin; p < end; ++p)
      {
        // Gershgorin's bound of the node's row, split into the credited material part, the
        // rest, and the smallest credit of the node's tets; with the damping implicit, the
        // stiff tets (integrated implicitly) are left out.
        double material = 0.0, other = 0.0, credit = inf, implicitTets = 0.0;
        for (Id i = this->IncidenceStart[p]; i < this->IncidenceStart[p + 1]; ++i)
        {
          const Id offset = this->Incidence[i]; // 16 t + k
          const Id t = offset >> 4;
          const double limit = this->StepLimit[t];
          if (!(limit > 0.0))
          {
            continue;
          }
          // StepLimit carries the element bound's stiffening 1.5 s - 0.5 (s = |F|^2). The blocks
          // of a stretched tet grow by s (material) plus |S| <= (3 lambda + 2 mu)(s - 1) / 2
          // (geometric), in units of lambda + 2 mu: s + r (s - 1) / 2.
          const double stiffening =
            std::max(1.0, limit / this->Frequency[t]); // >= 1 unless softened
          const double stretch = (stiffening + 0.5) / 1.5;
          const double unit = this->Frequency[t] * this->CornerWeight[4 * t + (offset & 15)];
          const double geometric = unit * 0.5 * this->NodalStretchRatio * (stretch - 1.0);
          if (this->StiffSlot[t] >= 0)
          {
            implicitTets += unit * stretch + geometric;
          }
          else if (this->Credit[t] > 0.0)
          {
            material += unit * stretch;
            other += geometric;
            credit = std::min(credit, this->Credit[t]);
          }
          else
          {
            other += unit * stretch + geometric;
          }
        }
        const double m = this->Mass[p];
        double* steps = &this->NodeSteps[2 * p];
        if (this->Fixed[p] || !(m > 0.0) || !(material + other + implicitTets > 0.0))
        {
          steps[0] = steps[1] = inf;
          continue;
        }
        steps[0] = this->ExplicitlyDampedStep(
          (material + other + implicitTets) / m, k, this->NodalDampingRatio);
        steps[1] = !(material + other > 0.0) ? inf
          : material > 0.0 ? ImplicitlyDampedStep(material / m, other / m + k, credit)
                           : ImplicitlyDampedStep(0.0, other / m + k, 0.0);
      }
    });
  damped = implicit = std::numeric_limits<double>::infinity();
  for (Id p = 0; p < points; ++p)
  {
    damped = std::min(damped, this->NodeSteps[2 * p]);
    implicit = std::min(implicit, this->NodeSteps[2 * p + 1]);
  }
  if (points == 0)
  {
    damped = implicit = 0.0;
  }
}

std::string FractureSimulation::Step()
{
  this->PhaseStart = std::chrono::steady_clock::now();
  this->RemoveBrokenTets();
  this->SeparatePinchedNodes(); // before the forces are gathered
  this->ComputeForces();
  this->EndPhase(ForcePhase);
  if (this->Fracture() > 0)
  {
    // Pinched nodes apart before the gather, so that each copy gathers its own tets' forces.
    this->SeparatePinchedNodes();
    // Only the tets the splits made or reshaped have new forces (nothing moved meanwhile).
    std::sort(this->Reshaped.begin(), this->Reshaped.end());
    this->Reshaped.erase(
      std::unique(this->Reshaped.begin(), this->Reshaped.end()), this->Reshaped.end());
    this->ComputeForces(&this->Reshaped);
    this->EndPhase(SplitPhase);
  }
  this->Reshaped.clear();
  if (!(this->Settings.TimeStep > 0.0))
  {
    // The step shrinks at once when it must, and grows only by 10 % or more: a step that
    // followed every wobble of the bound (the stretch of a vibrating tet) would pump energy
    // into the fastest mode, as a swing pumped at twice its frequency.
    const double wanted = this->Settings.CourantNumber * this->AutomaticStep();
    if (wanted < this->Dt || wanted > 1.1 * this->Dt)
    {
      this->Dt = wanted;
    }
  }
  else
  {
    // A step the caller fixed: every tet explicit (stiff tets come with the automatic step),
    // the marks sized for this step's tets.
    this->StiffSlot.assign(this->Mesh.GetNumberOfTets(), -1);
    this->StiffTets.clear();
  }
  return this->Integrate();
}

FractureSimulation::Energies FractureSimulation::ComputeEnergies() const
{
  Energies e;
  const double* x = this->Mesh.GetWorldPoints().data();
  const double* g = this->Settings.Gravity;
  for (Id p = 0; p < this->Mesh.GetNumberOfPoints(); ++p)
  {
    const double* v = &this->Velocity[3 * p];
    const double m = this->Mass[p];
    e.Kinetic += 0.5 * m * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    e.Gravity -= m * (g[0] * x[3 * p] + g[1] * x[3 * p + 1] + g[2] * x[3 * p + 2]);
  }
  const Id* connectivity = this->Mesh.GetTets().data();
  for (Id t = 0; t < this->Mesh.GetNumberOfTets(); ++t)
  {
    const Id* ids = connectivity + 4 * t;
    Matrix3 Ds;
    for (int c = 0; c < 3; ++c)
    {
      for (int i = 0; i < 3; ++i)
      {
        Ds(i, c) = x[3 * ids[c + 1] + i] - x[3 * ids[0] + i];
      }
    }
    const Matrix3 F = Ds * LoadRowMajor(&this->DmInverse[9 * t]);
    e.Elastic += this->Volume[t] * this->Softening[t] *
      StrainEnergyDensity(F, this->MaterialOf(t), this->Settings.Law);
  }
  for (const RigidSphere& s : this->Settings.Spheres)
  {
    const Vector3 V(s.Velocity);
    e.Spheres += 0.5 * s.Mass * V.squaredNorm();
    if (this->Settings.SphereGravity)
    {
      e.Spheres -= s.Mass * Vector3(g).dot(Vector3(s.Center));
    }
  }
  return e;
}

FractureSimulation::MeshStatistics FractureSimulation::ComputeMeshStatistics(
  const std::vector<Id>& fragmentOfTet, Id fragments) const
{
  MeshStatistics statistics;
  statistics.MinDihedralAngle = 180.0;
  std::vector<double> volume(fragments, 0.0);
  double total = 0.0;
  const Id* connectivity = this->Mesh.GetTets().data();
  const double* x = this->Mesh.GetWorldPoints().data();
  for (Id t = 0; t < this->Mesh.GetNumberOfTets(); ++t)
  {
    statistics.MinDihedralAngle =
      std::min(statistics.MinDihedralAngle, this->Mesh.GetTetMinDihedralAngle(t));
    const Matrix3 F = EdgeMatrix(x, connectivity + 4 * t) * LoadRowMajor(&this->DmInverse[9 * t]);
    statistics.InvertedTets += F.determinant() <= 0.0 ? 1 : 0;
    volume[fragmentOfTet[t]] += this->Volume[t];
    total += this->Volume[t];
  }
  for (double v : volume)
  {
    statistics.FragmentsOnePercent += v >= 0.01 * total ? 1 : 0;
    statistics.LargestFragmentFraction = std::max(statistics.LargestFragmentFraction, v / total);
  }
  return statistics;
}

void FractureSimulation::ComputeMomentum(double momentum[3]) const
{
  momentum[0] = momentum[1] = momentum[2] = 0.0;
  for (Id p = 0; p < this->Mesh.GetNumberOfPoints(); ++p)
  {
    for (int i = 0; i < 3; ++i)
    {
      momentum[i] += this->Mass[p] * this->Velocity[3 * p + i];
    }
  }
}

double FractureSimulation::GetTotalMass() const
{
  double total = 0.0;
  for (double m : this->Mass)
  {
    total += m;
  }
  return total;
}

}
