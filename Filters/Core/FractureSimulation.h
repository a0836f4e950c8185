// Dynamics of a brittle tet mesh after O'Brien & Hodgins (SIGGRAPH 1999): elastic and
// damping forces per tet, lumped masses, gravity, penalty contact with a ground plane and
// with rigid spheres, symplectic Euler in time with the (linear) damping force implicit,
// and after every step the separation-tensor fracture test with local remeshing
// (FractureSplit), largest margin first.
// Plain C++ on flat arrays; no VTK. Threads come from the caller through ParallelFor.
//
// One step:
//  1. per tet (parallel): the nodal forces -V0 P Dm^-T, stored per tet, and a bound on what
//     the tet can add to the separation tensor of each of its nodes;
//  2. per node (parallel): the forces gathered from the node's tets (no races, and the same
//     bits whatever the thread count);
//  3. fracture: nodes whose bound passes the toughness get their exact separation tensor;
//     the failing ones split largest margin first, a node near an earlier split of the same
//     step being re-evaluated first; after splits the forces are recomputed;
//  4. contact, then v += dt a, x += dt v (symplectic Euler). With damping, the velocity change
//     dv solves (M + dt C) dv = dt f instead, f every force at the step's start (damping at
//     the current velocity included) and C the damping's matrix at the current positions:
//     backward Euler for the damping, the same system as (M + dt C) v+ = M v + dt f_other.
//     C is symmetric positive semi-definite (v . C v = sum V0 (phi tr(nu)^2 + 2 psi nu : nu),
//     nu = sym(F^T dF/dt)); a matrix-free conjugate gradient preconditioned by the 3x3
//     diagonal blocks of M + dt C solves it. The damping then no longer bounds the step; it
//     even steadies the explicit elasticity: the scheme is stable exactly while
//     4 M + 2 dt C - dt^2 K >= 0, and as C >= theta K_material (theta = min(psi / mu,
//     (3 phi + 2 psi) / (3 lambda + 2 mu)), same form), each tet allows
//     dt <= (2 / omega)(zeta + sqrt(1 + zeta^2)), zeta = theta omega / 2, beyond the undamped
//     2 / omega: a small tet whose own frequency is high is held by its damping instead of
//     setting the step (AutomaticStep; the geometric stiffness and the penalty springs get
//     no credit). A tet that still could not keep the step (its own step below half the median
//     tet's, or below the step's caps: a small or stretched tet left by splits) is stiff: its
//     elastic force is linearised in the same solve, (M + dt C + dt^2 K) dv = dt f - dt^2 K v
//     with K its material stiffness (the damping's form with lambda and mu) and its geometric
//     stiffness under the tensile part of its stress: backward Euler for its modes, stable at
//     any step, so it no longer bounds the step (SimulationSettings::ImplicitStiffTets).
//
// The separation tensor's largest eigenvalue at a node is at most sum |f+| + |f| / 2 over its
// tets (f the node's elastic force), and |f+| <= V0 max(0, lambda_max(sigma)) |cof(F) grad N_k|:
// step 1's bound, which spares the eigen-decompositions wherever the body is far from
// breaking, compressed regions included.
#ifndef fracture_FractureSimulation_h
#define fracture_FractureSimulation_h

#include "Elasticity.h"
#include "FractureSplit.h"
#include "SurfaceContact.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace fracture
{

// A rigid ball that hits the body (and is pushed back by it).
struct RigidSphere
{
  double Center[3] = { 0.0, 0.0, 0.0 };
  double Velocity[3] = { 0.0, 0.0, 0.0 };
  double Radius = 0.0;
  double Mass = 0.0;
};

// The remesher's bounds in time, stricter than a single split's (FractureSplit.h): no split
// leaves a tet under a tenth of a regular one's quality or a quarter of the median input tet's
// size (the standalone floor is 7.5 %), since in time a small tet sets the step of the whole
// mesh (the cracked wall's fell to an eighth of its median tet's with the standalone floor).
inline SplitOptions SimulationSplitOptions()
{
  SplitOptions options;
  options.MinimumSize = 0.5;
  options.RefuseScore = 0.5;
  return options;
}

struct SimulationSettings
{
  ElasticMaterial Material; // Lame constants and damping, Green strain E = (F^T F - I) / 2
  MaterialLaw Law = MaterialLaw::StVenantKirchhoff;
  // St. Venant-Kirchhoff tets compressed below this principal stretch take the invertible
  // extension (InvertibleStVenantKirchhoffP), so that crushed tets push back instead of
  // inverting; 0 turns it off. Above it nothing changes.
  double InversionStretch = 0.7;
  double Density = 1000.0;
  double Toughness = 0.0; // separation-tensor threshold (force); <= 0 turns fracture off
  double Gravity[3] = { 0.0, 0.0, -9.81 };
  double TimeStep = 0.0;      // 0: CourantNumber times the stable limit
  double CourantNumber = 0.8; // fraction of the stable limit used by the automatic step
  // The damping force integrated implicitly (backward Euler, see step 4): the step is bounded
  // by elasticity alone, less what the damping steadies. Off: explicit, like the other forces, and
  // the step bounded by the damping too (about rho h^2 / (16 (3 phi + 2 psi)), 10-100 times smaller
  // on the paper's scenes). With the automatic step, a step whose damping would not halve the
  // explicit limit is integrated explicitly all the same (the solve would cost more than it saves).
  bool ImplicitDamping = true;
  // With the damping implicit and the automatic step: a tet whose own stable step (with the
  // damping's credit) is below the step the others allow is integrated implicitly as well (its
  // elastic force linearised in the damping solve), so that no small or stretched tet sets the
  // step. A fixed TimeStep integrates every tet's elasticity explicitly.
  bool ImplicitStiffTets = true;
  // Stiff: a tet whose own step is below this fraction of the median tet's (or below the
  // step's caps). Larger: more tets implicit and a larger step, their fastest waves damped.
  double StiffStepFraction = 0.5;
  // The damping solve stops when its residual, in the preconditioner's norm, falls below this
  // fraction of the right-hand side's (or after MaxDampingIterations, counted in
  // GetDampingIterations).
  double DampingTolerance = 1e-4;
  int MaxDampingIterations = 200;
  bool Ground = false; // a ground plane z = GroundHeight (for the nodes and the spheres)
  double GroundHeight = 0.0;
  double Friction = 0.5; // Coulomb friction coefficient with the ground
  // Penalty contact stiffness per unit nodal mass (1/s^2). 0: (0.5 / dt)^2 with dt the
  // Courant number times the smallest initial tet's step, or the implicit damping's first step
  // if larger (in both damping modes), or TimeStep; the automatic step counts it.
  // ContactDamping is the fraction of critical damping of that spring.
  double ContactStiffness = 0.0;
  double ContactDamping = 0.5;
  // Between fragments, the fastest the contact pushes two sides apart (m/s; 0: no limit). The
  // spring is as stiff as the step allows, so a vertex found deep inside another piece at once
  // (after a split or a separation changed the pieces) would fly out at about depth / (2 dt):
  // a chip of one tet at 100 m/s, energy from nowhere. The limit stops any approach and lets
  // pieces part at this speed at most.
  double ContactSeparationSpeed = 1.0;
  // Contact between fragments and across cracks (penalty, friction as the ground's; see
  // SurfaceContact). Spheres always act on the whole surface.
  bool FragmentContact = true;
  // Off: the contact's pair lists are searched whole after every split, not updated where the
  // surface changed (the same forces to the bit, slower; for tests).
  bool IncrementalContactPairs = true;
  // Optional, one value per input tet (empty: Material, Density and Toughness everywhere): a
  // heterogeneous body, e.g. bricks and mortar. Tets made by splits take their input tet's;
  // a node's toughness is the smallest of its tets'.
  std::vector<ElasticMaterial> TetMaterials;
  std::vector<double> TetDensities, TetToughnesses;
  std::vector<RigidSphere> Spheres;
  bool SphereGravity = true;                     // the spheres fall too
  SplitOptions Split = SimulationSplitOptions(); // a node refused now may split later
  int MaxSplitsPerStep = 32;
  // The fastest a crack runs (m/s): after a split, the nodes of the tets it changed may split
  // only once a crack at this speed could have reached them. Brittle cracks run at most at
  // the Rayleigh wave speed (0, the default: that speed of the material); without a limit a
  // crack can cross an element per step, at a speed set by the time step. Infinity: none.
  double MaximumCrackSpeed = 0.0;
  // A tet whose stable step is below this fraction of the median tet's (a bad tet of the
  // input mesh, or a sliver left by splits) is softened, its moduli and damping scaled by
  // (step / floor)^2, so that it does not set the step of the whole mesh; stretched past the
  // floor again, it is softened further (automatic step only). Mass and volume stay exact.
  // A last resort for bad input meshes: softened tets carry almost no force, so they neither
  // hold pieces together nor break. 0, the default, turns it off (splits avoid slivers by
  // quality-aware snapping). ComputeEnergies counts the softening at the reference shape.
  double MinimumStepFraction = 0.0;
  // Removal of broken tets (see FractureSimulation::GetNumberOfRemovedTets); 0 turns either
  // off.
  double SliverQuality = 0.05;
  double MaximumStretch = 3.0;
};

class FractureSimulation
{
public:
  using Id = FractureSplit::Id;
  // Runs body(begin, end) over [0, count), possibly in parallel; the default is a plain loop.
  using ParallelForFunction =
    std::function<void(Id count, const std::function<void(Id begin, Id end)>& body)>;

  // material: xyz per point; tets: 4 ids per tet with positive volume. Throws
  // std::invalid_argument with a message naming the problem for degenerate or inverted tets
  // or impossible settings.
  FractureSimulation(
    std::vector<double> material, std::vector<Id> tets, const SimulationSettings& settings);

  // Loops too short to pay for threads stay in the calling thread (see the definition).
  void SetParallelFor(ParallelForFunction parallelFor);
  // Initial state (defaults: world = material, at rest, nothing fixed).
  void SetWorldPoints(const std::vector<double>& world);
  void SetVelocities(const std::vector<double>& velocity);
  // Tets that broke without a split are removed at the start of the next step, their mass
  // kept on their nodes (so mass and momentum stay exact): slivers that a split could not
  // avoid (shape quality below SliverQuality, see FractureSplit::GetTetQuality), and, when
  // fracture is on, tets stretched past MaximumStretch (the largest principal stretch; no
  // brittle solid survives it: they are the bridges a crack left between pieces).
  // GetRemovedVolumeFraction counts what they held.
  long GetNumberOfRemovedTets() const { return this->RemovedTets; }
  double GetRemovedVolumeFraction() const { return this->RemovedVolume / this->InitialVolume; }

  // Fixed nodes (1) move with their initial velocity, unaffected by forces: clamped when it
  // is zero, pulled or pushed otherwise. Duplicates of a fixed node stay fixed. Tets whose
  // nodes are all fixed do not count in the time step.
  void SetFixed(const std::vector<char>& fixed);

  // One time step. Returns an empty string, or a message naming the step and the likely
  // cause when the state became non-finite or a node moves at over 4 times the elastic wave
  // speed (a blow-up); the state is then not meaningful.
  std::string Step();

  double GetTime() const { return this->Time; }
  long GetNumberOfSteps() const { return this->Steps; }
  long GetNumberOfFractureEvents() const { return this->FractureEvents; }
  // Nodes copied because the splits had left pieces joined only there (or along an edge).
  long GetNumberOfPinchedNodes() const { return this->PinchedNodes; }
  double GetTimeStep() const { return this->Dt; }
  // The stable limit of the explicit scheme for the mesh at its reference shape (before the
  // Courant factor); each step also accounts for the stiffening of stretched tets. It is the
  // larger of two upper bounds of the highest frequency (AutomaticStep): each tet's own, and
  // each node's, which sees the node's whole mass.
  double GetStableTimeStep() const;
  // The stable steps of the initial mesh's tets (not counting tets whose nodes are all fixed,
  // before the Courant factor and any softening): the median and the smallest.
  double GetMedianTetStep() const { return this->MedianTetStep; }
  double GetMinimumTetStep() const { return this->MinimumTetStep; }
  // The penalty spring per unit mass (1/s^2) in use: ContactStiffness, or the automatic one.
  double GetContactStiffness() const { return this->ContactStiffness; }
  // Conjugate-gradient iterations of the implicit damping over all steps.
  long GetDampingIterations() const { return this->DampingIterations; }
  // The most tets integrated implicitly in one step (SimulationSettings::ImplicitStiffTets).
  long GetMaxStiffTets() const { return this->MaxStiffTets; }
  // Where the time of all steps so far went, in seconds of wall time per phase: the force
  // pass (broken tets removed first), the fracture test, the splits (with the forces of the
  // tets they made), the surface and fragments rebuilt after splits, contact, the damping
  // solve, and the update of velocities and positions.
  enum Phase
  {
    ForcePhase,
    FractureTestPhase,
    SplitPhase,
    SurfacePhase,
    ContactPhase,
    DampingSolvePhase,
    UpdatePhase,
    NumberOfPhases
  };
  static const char* GetPhaseName(int phase);
  double GetPhaseSeconds(int phase) const { return this->PhaseSeconds[phase]; }
  double GetWaveSpeed() const { return this->WaveSpeed; }
  double GetCrackSpeed() const { return this->CrackSpeed; } // MaximumCrackSpeed in effect
  // How many tets are softened to keep the step floor (see MinimumStepFraction), and the
  // fraction of the body's volume they hold. O(tets).
  long GetNumberOfSoftenedTets() const
  {
    return static_cast<long>(std::count_if(
      this->Softening.begin(), this->Softening.end(), [](double s) { return s < 1.0; }));
  }
  double GetSoftenedVolumeFraction() const;

  const FractureSplit& GetMesh() const { return this->Mesh; }
  const SurfaceContact& GetContact() const { return this->Contact; }
  const std::vector<double>& GetWorldPoints() const { return this->Mesh.GetWorldPoints(); }
  const std::vector<double>& GetVelocities() const { return this->Velocity; }
  const std::vector<double>& GetMasses() const { return this->Mass; }
  const std::vector<char>& GetFixed() const { return this->Fixed; }
  const std::vector<double>& GetReferenceVolumes() const { return this->Volume; }
  const std::vector<RigidSphere>& GetSpheres() const { return this->Settings.Spheres; }
  const SimulationSettings& GetSettings() const { return this->Settings; }
  // The deepest a surface vertex lies inside another fragment (or across a crack) now, in
  // units of the surface's median edge (0: none; tracked up to 0.3).
  double GetDeepestPenetration();
  // The deepest any point lies inside a sphere, as a fraction of its radius (0: none).
  double GetSpherePenetration() const;
  // The last force pass's upper bound of each node's largest separation eigenvalue (only
  // computed with fracture on): nodes under their toughness by it skip the exact test.
  double GetSeparationBound(Id point) const { return this->Bound[point]; }
  // When each canonical point was first duplicated by a crack (infinity if never).
  double GetCrackTime(Id canonicalPoint) const { return this->CrackTime[canonicalPoint]; }

  // Energies (J): kinetic of the body, elastic, gravitational potential of the body (zero at
  // z = 0), kinetic of the spheres.
  struct Energies
  {
    double Kinetic = 0.0, Elastic = 0.0, Gravity = 0.0, Spheres = 0.0;
    double Total() const { return Kinetic + Elastic + Gravity + Spheres; }
  };
  Energies ComputeEnergies() const;
  // The mesh as a viewer judges a frame: the smallest dihedral angle of any tet in material
  // space (degrees), the tets inverted in the world (det F <= 0), and, from the fragment of
  // every tet (FractureSplit::ComputeFragments), the pieces holding at least 1 % of the
  // volume and the largest piece's share. O(tets).
  struct MeshStatistics
  {
    double MinDihedralAngle = 0.0;
    long InvertedTets = 0;
    long FragmentsOnePercent = 0;
    double LargestFragmentFraction = 0.0;
  };
  MeshStatistics ComputeMeshStatistics(const std::vector<Id>& fragmentOfTet, Id fragments) const;
  // Total momentum of the body (3) and its total mass.
  void ComputeMomentum(double momentum[3]) const;
  double GetTotalMass() const;

private:
  void UpdateTets(const std::vector<Id>& tets); // reference shapes of these tets
  void UpdateMasses(const std::vector<Id>& points);
  // Removes the tets marked Broken and the slivers this step's splits left (step 0).
  void RemoveBrokenTets();
  // Steps 1-2: the forces of every tet, or of these tets only, then the gather.
  void ComputeForces(const std::vector<Id>* tets = nullptr);
  std::vector<Id> Reshaped; // tets made or reshaped by this step's splits
  void GatherForces(Id begin, Id end);
  void UpdateIncidence();
  // The constructor's steps: the settings' checks, the materials' wave speeds, toughness and
  // damping (checked per tet), then the per-tet and per-point state.
  static void ValidateSettings(const SimulationSettings& settings);
  void ScanMaterials();
  void InitializeState();
  int Fracture();                  // step 3; returns the number of splits
  void SeparatePinchedNodes();     // after removed tets and after splits (see there)
  std::vector<Id> PinchCandidates; // points the splits or removed tets touched (to check)
  // A node whose separation tensor passes its toughness: by how much, and the crack's normal.
  struct Candidate
  {
    double Margin;
    Id Node;
    double Normal[3];
  };
  // The failing nodes (ready, by the crack speed), the largest margin first.
  std::vector<Candidate> FindFractureCandidates();
  // Splits at one candidate and updates what depends on the mesh near it; touched marks the
  // nodes whose tets changed (to be tested again). False where the remesher refused.
  bool SplitNode(const Candidate& c, std::vector<char>& touched);
  // The points the last split added (from index before on): their state from where they came
  // from; they join affected. With cracked, the canonical points of new copies get the time
  // as their crack time.
  void InheritNewPoints(Id before, std::vector<Id>& affected, bool cracked = true);
  // Exact separation tensor of a node: its largest eigenvalue and unit eigenvector, or -inf
  // when that eigenvalue is below `threshold` (decided without the eigen-decomposition).
  double SeparationEigen(Id node, double threshold, double direction[3]);
  // A tet's nodal forces split by the sign of its principal stresses (softening included),
  // computed once per step.
  struct TetSplit
  {
    NodalForces Tensile, Compressive;
  };
  const TetSplit& SplitForcesCached(Id tet);
  // Fills the cache for the tets around `nodes` at once, 8 St. Venant-Kirchhoff tets at a
  // time with the vectorised EvaluateBatch (the other laws, and tets it flags, one by one).
  void PrecomputeSplitForces(const std::vector<Id>& nodes);
  std::string Integrate(); // step 4
  // Step 4's parts: the trial velocities with every force explicit (contact and the ground
  // included; the contact's push on each sphere into sphereForce), the implicit damping's
  // correction of them, the move of the points (an error where a velocity runs away) and of
  // the spheres.
  void ComputeTrialVelocities(std::vector<Vector3>& sphereForce);
  void DampTrialVelocities();
  std::string MovePoints();
  void MoveSpheres(const std::vector<Vector3>& sphereForce);
  // Contact forces on the surface (fragments, cracks, spheres) into ContactForce.
  void ComputeContact(std::vector<Vector3>& sphereForce);
  void RefreshSurface(); // the contact's surface, after splits
  // The damping solve of step 4: (M + dt C) dv = rhs over the free nodes, from the guess in
  // dv (the last two steps' dv extrapolated).
  void SolveDamping(const std::vector<double>& rhs, std::vector<double>& dv);
  // out = B^-1 in with the block-Jacobi inverses; returns in . out.
  double PreconditionDamping(const std::vector<double>& in, std::vector<double>& out) const;
  // Adds the uniform velocity that gives dv the impulse of rhs exactly (the truncated solve's
  // residual carries some), unless a node is fixed. free: per point, whether it moves.
  void RestoreMomentum(
    const std::vector<double>& rhs, const std::vector<char>& free, std::vector<double>& dv) const;
  // The tet's Dm^-1 and the deformation its damping sees, Fd = F (the identity for the linear
  // law), shared by the damping's product and its preconditioner.
  Matrix3 DampingDeformation(Id tet, Matrix3& DmInv) const;
  // out = (C + dt K_stiff) w (3 per point), C the damping matrix at the current positions and
  // K_stiff the stiffness of the stiff tets (see StiffTets).
  void ApplyDamping(const std::vector<double>& w, std::vector<double>& out);
  // One tet's columns (StoreNodalColumns' H) of the strain-rate form `form` (phi, psi) applied
  // to the nodal vectors w, plus `geometric` times its geometric stiffness with the tensile
  // stress (stiff tets only).
  Matrix3 ImplicitColumns(
    Id tet, const std::vector<double>& w, const ElasticMaterial& form, double geometric) const;
  // StiffOperator and StiffStress for this step's stiff tets.
  void UpdateStiffTets();
  // Inverses of the 3x3 diagonal blocks of M + dt C (6 per point, symmetric storage), C's
  // blocks with F F^T replaced by its mean eigenvalue (exact for rotations).
  void UpdateDampingPreconditioner();
  // Gathers the 3 x 4 per-tet columns of TetForces into 3 values per point.
  void GatherColumns(std::vector<double>& out);
  // Median and smallest tet steps, the floor, the softening and the step; again when the
  // fixed nodes change (tets of fixed nodes only do not count).
  void InitializeStep();
  bool AllFixed(Id tet) const;
  // (3 phi + 2 psi) / (2 (3 lambda + 2 mu)): the damping ratio per unit of frequency that an
  // explicit step must respect; 0 when the damping is implicit.
  double ExplicitDampingRatio(const ElasticMaterial& m) const;

  SimulationSettings Settings;
  FractureSplit Mesh;
  ParallelForFunction ParallelFor;
  // Per tet: Dm^-1 (9, row-major), reference volume, and the step's 3x4 nodal forces
  // followed by the 4 separation bounds (16).
  std::vector<double> DmInverse, Volume, TetForces;
  double StableStep = 0.0;           // the stable step of the initial mesh (AutomaticStep)
  double StepFloor = 0.0;            // MinimumStepFraction of the median tet's stable step
  std::vector<double> Softening;     // per tet: 1, or the scale of a softened sliver
  std::vector<double> StepSoftening; // per tet: the softening of this step's force pass
  double ElementStableStep(Id tet, const Matrix3& DmInverse, double& omega) const;
  // The automatic step before the Courant number, from this step's StepLimit; decides whether
  // the damping is implicit (ImplicitNow).
  double AutomaticStep();
  // The steps that the free nodes' Gershgorin bounds allow, the smallest over the nodes, with
  // the damping explicit and implicit (infinity if none moves; see AutomaticStep).
  void NodalSteps(double k, double& damped, double& implicit);
  // The stable step for a frequency bound omega^2 with the penalty spring k, the damping
  // (this ratio, see DampingRatio) explicit.
  static double ExplicitlyDampedStep(double omega2, double k, double ratio);
  // The tet's damping credit (DampingCredit of its material), which the implicit damping adds
  // to the step, where its law's stiffness has the damping's form (St. Venant-Kirchhoff,
  // linear); else 0. Kept in both modes: the implicit step it gives also sets the spring.
  double CreditOf(Id tet) const;
  // Per tet corner: the node's share of the nodal bound per unit of the tet's StepLimit,
  // rho V (lambda + 2 mu) |grad N_k| sum_j |grad N_j| / ((3 lambda + 2 mu) 4 sum_j |grad N_j|^2).
  std::vector<double> CornerWeight;
  std::vector<double> NodeSteps;  // per point, this step's nodal bounds (damped, implicit)
  double NodalDampingRatio = 0.0; // the largest (phi + 2 psi) / (2 (lambda + 2 mu))
  double NodalStretchRatio = 1.0; // the largest (3 lambda + 2 mu) / (lambda + 2 mu)
  // The step before the Courant number at which k dt^2 = 1/4 (no step exceeds it while
  // anything can touch: a node may sit in several damped penalty springs at once).
  double ContactStepLimit = 0.0;
  // The last AutomaticStep's step with the damping implicit where that pays (else 0), whether
  // or not the damping runs implicit: it sets the penalty spring in both modes.
  double ImplicitlyDampedStepLimit = 0.0;
  // A tet's softening at its current C = F^T F and its highest frequency squared there (the
  // automatic step's limit): softened tets get softer when stretched past the floor.
  double CurrentSoftening(Id tet, const Matrix3& C, double& frequency) const;
  // The material, density and toughness of a tet (its input tet's), and a node's toughness.
  const ElasticMaterial& MaterialOf(Id tet) const
  {
    return this->Settings.TetMaterials.empty()
      ? this->Settings.Material
      : this->Settings.TetMaterials[this->Mesh.GetParents()[tet]];
  }
  double DensityOf(Id tet) const
  {
    return this->Settings.TetDensities.empty()
      ? this->Settings.Density
      : this->Settings.TetDensities[this->Mesh.GetParents()[tet]];
  }
  double NodeToughness(Id node) const;
  bool Damped = false;         // some tet has damping
  double LeastToughness = 0.0; // the smallest toughness; <= 0: fracture off
  // Per tet: the square of the highest frequency at the reference shape (softening
  // included), and this step's, with the deformation's stiffening.
  std::vector<double> Frequency, StepLimit;
  // Per tet: this step's damping credit (CreditOf, 0 where crushed into the invertible
  // extension, whose stiffness the damping does not match).
  std::vector<double> Credit;
  // Stiff tets: with the damping implicit, a tet (with a credit) whose own stable step is
  // below the step the rest allows (the median tet's elastic step, the penalty spring's) has
  // its elasticity in the implicit solve too, linearised (SimulationSettings::
  // ImplicitStiffTets). Per tet its index among them (-1: explicit); per stiff tet its form
  // of C + dt K_material and its tensile stress (6).
  std::vector<std::int32_t> StiffSlot;
  std::vector<Id> StiffTets, PreconditionerStiff;
  std::vector<ElasticMaterial> StiffOperator;
  std::vector<double> StiffStress;
  std::vector<double> StiffDeformation; // 9 per stiff tet: its operator's F (see there)
  bool StiffTetsAllowed = true;         // off while the first step sets the penalty spring
  long MaxStiffTets = 0;
  // Per point.
  std::vector<double> Velocity, Force, Bound, Mass, CrackTime;
  // Step 4's trial velocities, and the damping solve's unknown, right-hand side, work vectors
  // and block-Jacobi preconditioner.
  std::vector<double> LastDeltaV, PreviousDeltaV; // the solve's start: dv of the last two steps
  std::vector<double> Trial, DeltaV, DampingRhs, Residual, Search, Product, Preconditioned,
    BlockInverse;
  long DampingIterations = 0;
  std::array<double, NumberOfPhases> PhaseSeconds{};
  // Adds the wall time from the last call (or construction) to the phase's total.
  void EndPhase(Phase phase);
  std::chrono::steady_clock::time_point PhaseStart = std::chrono::steady_clock::now();
  long PreconditionerStep = 0; // when BlockInverse was computed, and for which step size
  double PreconditionerDt = 0.0;
  double MedianTetStep = 0.0, MinimumTetStep = 0.0;
  double MedianElasticStep = 0.0; // the median tet's step without damping, 2 / omega
  std::vector<char> Broken;       // per tet: stretched past MaximumStretch in the last force pass
  std::vector<Id> Slivers;        // made by the last step's splits, below SliverQuality
  std::vector<double> KeptMass;   // per point: the mass of removed tets it carries on
  long RemovedTets = 0;
  double RemovedVolume = 0.0, InitialVolume = 1.0;
  SurfaceContact Contact;
  bool SurfaceStale = true, Cracked = false;
  bool ImplicitNow = false; // this step's damping is implicit
  std::vector<double> ContactForce, SphereForce;
  std::vector<double> ReadyTime; // per point: the earliest time it may split (crack speed)
  std::vector<char> Fixed;
  std::vector<Id> IncidenceStart, Incidence; // per point: offsets 16 t + k into TetForces
  bool IncidenceStale = true;
  double WaveSpeed = 0.0, CrackSpeed = 0.0, Dt = 0.0, Time = 0.0, ContactStiffness = 0.0;
  long Steps = 0, FractureEvents = 0, PinchedNodes = 0;
  // Tets evaluated in full during this step's fracture test.
  std::vector<TetSplit> StressCache;
  std::vector<Id> StressCacheSlot; // per tet: index into StressCache, or -1
  std::vector<Id> StressCacheTets; // the tets evaluated this step
  void ClearStressCache();
};

}

#endif
