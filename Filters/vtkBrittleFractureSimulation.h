/**
 * @class   vtkBrittleFractureSimulation
 * @brief   explicit dynamic simulation of brittle fracture on a tetrahedral mesh
 *          (O'Brien & Hodgins, SIGGRAPH 1999), as a temporal source of frames
 *
 * The input is a vtkUnstructuredGrid of linear tetrahedra (e.g. vtkTetGenTetrahedralize's
 * output) at rest in its material configuration. Optional point arrays: `Velocity` (3, the
 * initial velocity) and `Fixed` (1, non-zero: the node moves with its initial velocity,
 * unaffected by forces; zero velocity clamps it). FixNodesBelow fixes every node at or
 * below FixedHeight as well (a wall standing on the ground).
 *
 * Every time step: elastic and damping forces per tet (St. Venant-Kirchhoff by default),
 * lumped masses rho V0 / 4, gravity, penalty contact with a ground plane (with Coulomb
 * friction) and with a rigid sphere (the obstacle, with its own mass and velocity),
 * symplectic Euler; then the separation-tensor fracture test at every node, and the nodes
 * whose largest eigenvalue exceeds the toughness are split along the plane normal to its
 * eigenvector, largest margin first (see fracture::FractureSimulation and
 * fracture::FractureSplit). The time step is CourantNumber times a stable limit (the larger
 * of two upper bounds of the highest frequency, damping included: each tet's own, and each
 * node's with its whole mass), re-checked every step, unless TimeStep is set.
 *
 * Output frames are spaced FrameInterval apart from 0 to EndTime, advertised as
 * TIME_STEPS so that ParaView's animation controls step through them. A request for a
 * time runs the simulation up to the frame at or before it, keeping every frame on the way
 * in memory (a later request for an earlier frame costs nothing); changing a parameter or
 * the input starts over. When FileName is set (a .pvd path), every frame is written as it
 * is computed: `<stem>/<stem>_<k>.vtu`, `<stem>/<stem>_cracks_<k>.vtp` (and with an obstacle
 * `<stem>/<stem>_obstacle_<k>.vtp`) beside the PVD,
 * whose index is rewritten after each frame, so that a run stopped or failed midway keeps
 * every frame written so far.
 *
 * Outputs:
 * - port 0, the body (vtkUnstructuredGrid) at the frame's time: points at their world
 *   positions; point `ReferencePosition`, `Displacement`, `Velocity`; cell `FragmentId`
 *   and vtkElasticStress's `CauchyStress`, `PrincipalStresses`, `MaxPrincipalStress`,
 *   `MaxPrincipalDirection`, `VonMisesStress`, `VolumeRatio`, point `SeparationTensor`;
 * - port 1, the crack surfaces (vtkPolyData) with cell `CrackId` and `OpeningTime`;
 * - port 2, the obstacle as a sphere surface (empty without an obstacle).
 *
 * Materials as vtkElasticStress (YoungsModulus, PoissonRatio or SetLameParameters, the
 * damping phi and psi; the paper's Table 1 constants are entered as printed), plus
 * Density and Toughness (a force: the separation tensor is one; 0 turns fracture off).
 * Optional 1-component cell arrays `YoungsModulus`, `PoissonRatio`, `Density` and
 * `Toughness` override them per tet (a heterogeneous body, e.g. bricks and mortar; the
 * damping stays uniform); the tets that splits make keep their input tet's, and a node's
 * toughness is the smallest of its tets'.
 *
 * A blow-up (a non-finite state, or a node faster than the elastic waves) stops the run with
 * an error naming the step and the likely cause; the frames before it are kept.
 */
#ifndef vtkBrittleFractureSimulation_h
#define vtkBrittleFractureSimulation_h

#include "FractureFiltersModule.h" // for export macro
#include "vtkElasticStress.h"      // for the material laws
#include "vtkUnstructuredGridAlgorithm.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkPolyData;
namespace fracture
{
struct SimulationSettings;
}

class FRACTUREFILTERS_EXPORT vtkBrittleFractureSimulation : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkBrittleFractureSimulation* New();
  vtkTypeMacro(vtkBrittleFractureSimulation, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Elastic material: Young's modulus (Pa) and Poisson's ratio, defaults 1e9 and 0.3; or
   * from Lame parameters, E = mu (3 lambda + 2 mu) / (lambda + mu),
   * nu = lambda / (2 (lambda + mu)). The law is St. Venant-Kirchhoff unless set, one of
   * vtkElasticStress::MaterialLaws as there.
   */
  vtkSetMacro(YoungsModulus, double);
  vtkGetMacro(YoungsModulus, double);
  vtkSetMacro(PoissonRatio, double);
  vtkGetMacro(PoissonRatio, double);
  void SetLameParameters(double lambda, double mu);
  vtkSetClampMacro(
    MaterialLaw, int, vtkElasticStress::ST_VENANT_KIRCHHOFF, vtkElasticStress::COROTATED);
  vtkGetMacro(MaterialLaw, int);
  void SetMaterialLawToStVenantKirchhoff()
  {
    this->SetMaterialLaw(vtkElasticStress::ST_VENANT_KIRCHHOFF);
  }
  void SetMaterialLawToLinear() { this->SetMaterialLaw(vtkElasticStress::LINEAR); }
  void SetMaterialLawToCorotated() { this->SetMaterialLaw(vtkElasticStress::COROTATED); }
  ///@}

  ///@{
  /**
   * Damping phi and psi of the strain-rate stress phi tr(nu) I + 2 psi nu (Pa s), density
   * (kg/m^3, default 1000) and toughness (N, default 0: no fracture).
   */
  vtkSetMacro(DampingPhi, double);
  vtkGetMacro(DampingPhi, double);
  vtkSetMacro(DampingPsi, double);
  vtkGetMacro(DampingPsi, double);
  vtkSetMacro(Density, double);
  vtkGetMacro(Density, double);
  vtkSetMacro(Toughness, double);
  vtkGetMacro(Toughness, double);
  ///@}

  ///@{
  /**
   * Report the frames' strains in the 1999 paper's convention (F^T F - I, twice the Green
   * strain). The forces do not change: Table 1's lambda, mu, phi and psi act on the Green
   * strain and its rate as printed (see vtkElasticStress). Default off.
   */
  vtkSetMacro(PaperStrainConvention, bool);
  vtkGetMacro(PaperStrainConvention, bool);
  vtkBooleanMacro(PaperStrainConvention, bool);
  ///@}

  ///@{
  /**
   * Gravity (m/s^2), default (0, 0, -9.81).
   */
  vtkSetVector3Macro(Gravity, double);
  vtkGetVector3Macro(Gravity, double);
  ///@}

  ///@{
  /**
   * Time: simulated end time (s, default 0.1), spacing of output frames (s, default 0.005),
   * time step (s, 0 = automatic, the default) and the fraction of the stable limit the
   * automatic step uses (default 0.8; the limit is the larger of a per-tet and a per-node
   * bound, updated every step for the stiffening of stretched tets).
   */
  vtkSetMacro(EndTime, double);
  vtkGetMacro(EndTime, double);
  vtkSetMacro(FrameInterval, double);
  vtkGetMacro(FrameInterval, double);
  vtkSetMacro(TimeStep, double);
  vtkGetMacro(TimeStep, double);
  vtkSetClampMacro(CourantNumber, double, 1e-3, 1.0);
  vtkGetMacro(CourantNumber, double);
  ///@}

  ///@{
  /**
   * Integrate the damping (phi, psi) implicitly (default on): each step solves
   * (M + dt C) dv = dt f by preconditioned conjugate gradients, so the step is bounded by
   * elasticity alone, and the damping even steadies small tets: a tet allows
   * (2 / omega)(zeta + sqrt(1 + zeta^2)), zeta = theta omega / 2, theta = min(psi / mu,
   * (3 phi + 2 psi) / (3 lambda + 2 mu)), up to the median tet's elastic limit, times
   * CourantNumber. Off: the damping is an explicit force and also bounds the step (about
   * rho h^2 / (16 (3 phi + 2 psi))).
   * DampingTolerance is the solve's relative residual (default 1e-4).
   */
  vtkSetMacro(ImplicitDamping, bool);
  vtkGetMacro(ImplicitDamping, bool);
  vtkBooleanMacro(ImplicitDamping, bool);
  vtkSetClampMacro(DampingTolerance, double, 1e-15, 0.5);
  vtkGetMacro(DampingTolerance, double);
  ///@}

  ///@{
  /**
   * With the damping implicit, integrate stiff tets implicitly too (default on): a tet whose
   * own stable step, with the damping's credit, is below the step the other tets allow (the
   * median tet's elastic step, or the penalty spring's) has its elastic force linearised in
   * the damping solve (its material stiffness, and its geometric stiffness under tension), so
   * that no small or stretched tet left by splits sets the step of the whole mesh. Off: every
   * tet's elasticity is explicit and the smallest sets the step.
   * GetMaxStiffTets() is the most tets integrated so in one step. StiffStepFraction (default
   * 0.5): a tet is stiff when its own step is below this fraction of the median tet's (or
   * below the step's caps); larger values integrate more tets implicitly, for a larger step,
   * and damp more of their fastest waves.
   */
  vtkSetMacro(ImplicitStiffTets, bool);
  vtkGetMacro(ImplicitStiffTets, bool);
  vtkBooleanMacro(ImplicitStiffTets, bool);
  vtkSetClampMacro(StiffStepFraction, double, 0.0, 1.0);
  vtkGetMacro(StiffStepFraction, double);
  vtkIdType GetMaxStiffTets() const;
  ///@}

  ///@{
  /**
   * Tets whose stable step is under this fraction of the median tet's (bad tets of the
   * input, slivers left by splits) are softened, their moduli and damping scaled by
   * (step / floor)^2, so that they do not set the step of the whole mesh (and further when
   * stretched past the floor again); mass and volume stay exact. A last resort for bad
   * input meshes, off by default (0): softened tets carry almost no force, and splits avoid
   * slivers by quality-aware snapping. GetNumberOfSoftenedTets() counts them.
   */
  vtkSetClampMacro(MinimumStepFraction, double, 0.0, 1.0);
  vtkGetMacro(MinimumStepFraction, double);
  ///@}

  ///@{
  /**
   * Ground plane z = GroundHeight (default on, at 0) with Coulomb friction (default 0.5).
   */
  vtkSetMacro(Ground, bool);
  vtkGetMacro(Ground, bool);
  vtkBooleanMacro(Ground, bool);
  vtkSetMacro(GroundHeight, double);
  vtkGetMacro(GroundHeight, double);
  vtkSetMacro(Friction, double);
  vtkGetMacro(Friction, double);
  ///@}

  ///@{
  /**
   * Contact between fragments and across cracks (penalty springs with friction, on the
   * surface's vertices against other pieces' triangles). Default on; the obstacle always acts
   * on the whole surface. ContactSeparationSpeed (m/s, default 1; 0: no limit) is the fastest
   * that contact pushes two pieces apart: the spring is as stiff as the step allows, and a
   * vertex found deep inside another piece at once (after a split) would otherwise fly out at
   * about depth / (2 dt), with energy from nowhere.
   */
  vtkSetMacro(FragmentContact, bool);
  vtkGetMacro(FragmentContact, bool);
  vtkBooleanMacro(FragmentContact, bool);
  vtkSetClampMacro(ContactSeparationSpeed, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ContactSeparationSpeed, double);
  ///@}

  ///@{
  /**
   * Fix every node at or below FixedHeight (default off).
   */
  vtkSetMacro(FixNodesBelow, bool);
  vtkGetMacro(FixNodesBelow, bool);
  vtkBooleanMacro(FixNodesBelow, bool);
  vtkSetMacro(FixedHeight, double);
  vtkGetMacro(FixedHeight, double);
  ///@}

  ///@{
  /**
   * A rigid sphere obstacle (default off): centre, radius, mass and initial velocity. It
   * falls under gravity and is pushed back by the body.
   */
  vtkSetMacro(Obstacle, bool);
  vtkGetMacro(Obstacle, bool);
  vtkBooleanMacro(Obstacle, bool);
  vtkSetVector3Macro(ObstacleCenter, double);
  vtkGetVector3Macro(ObstacleCenter, double);
  vtkSetVector3Macro(ObstacleVelocity, double);
  vtkGetVector3Macro(ObstacleVelocity, double);
  vtkSetMacro(ObstacleRadius, double);
  vtkGetMacro(ObstacleRadius, double);
  vtkSetMacro(ObstacleMass, double);
  vtkGetMacro(ObstacleMass, double);
  ///@}

  ///@{
  /**
   * Splitting: snapping as vtkFractureSplit (distance relative to the local edge length,
   * default 0.05; angle in radians, default 0.1), the most splits in one step (default 32)
   * and the fastest a crack runs (m/s): after a split, the nodes around it may split only
   * once a crack at that speed could have reached them. 0 (the default) is the material's
   * Rayleigh wave speed, the limit of brittle cracks; without a limit (a huge value) a crack
   * could cross an element per time step whatever the physics.
   */
  vtkSetClampMacro(SnapDistance, double, 0.0, 0.5);
  vtkGetMacro(SnapDistance, double);
  vtkSetClampMacro(SnapAngle, double, 0.0, 1.5);
  vtkGetMacro(SnapAngle, double);
  vtkSetClampMacro(MaxSplitsPerStep, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaxSplitsPerStep, int);
  vtkSetClampMacro(MaximumCrackSpeed, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumCrackSpeed, double);
  ///@}

  ///@{
  /**
   * Quality-aware snapping (Filters/Core/FractureSplit.h): a cut that would leave a tet whose
   * shape quality (0 flat, 1 regular) is under MinimumQuality, or whose size is under
   * MinimumSize times the median input tet's, snaps farther (up to MaximumSnapDistance of an
   * edge, then with the plane turned by SnapAngle). When even the best option leaves a tet
   * under RefuseScore times either bound, the node is not split (it may split later, when
   * its plane has turned): such a tet would be a sliver, or would set the time step.
   * Defaults 0.2, 0.5, 0.5 and 0.5 (no new tet under a tenth of a regular one's quality nor
   * under a quarter of the median input tet's size); 0 turns a check off.
   */
  vtkSetClampMacro(MinimumQuality, double, 0.0, 1.0);
  vtkGetMacro(MinimumQuality, double);
  vtkSetClampMacro(MinimumSize, double, 0.0, 1.0);
  vtkGetMacro(MinimumSize, double);
  vtkSetClampMacro(MaximumSnapDistance, double, 0.0, 0.5);
  vtkGetMacro(MaximumSnapDistance, double);
  vtkSetClampMacro(RefuseScore, double, 0.0, 1.0);
  vtkGetMacro(RefuseScore, double);
  ///@}

  ///@{
  /**
   * When set, the PVD file that every computed frame is written to as it is computed.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /**
   * The crack surfaces and the obstacle of the last frame produced.
   */
  vtkPolyData* GetCrackSurface();
  vtkPolyData* GetObstacleSurface();

  ///@{
  /**
   * Counters of the run so far: initial tets, steps, fracture events, simulated time,
   * current time step, tets softened now and the fraction of the volume they hold (see
   * MinimumStepFraction), fragments of the last frame.
   */
  vtkIdType GetNumberOfInitialTets() const;
  vtkIdType GetNumberOfSteps() const;
  vtkIdType GetNumberOfFractureEvents() const;
  double GetSimulatedTime() const;
  double GetCurrentTimeStep() const;
  vtkIdType GetNumberOfSoftenedTets() const;
  double GetSoftenedVolumeFraction() const;
  vtkGetMacro(NumberOfFragments, vtkIdType);
  ///@}

  ///@{
  /**
   * The stable steps of the initial mesh's tets (before the Courant factor; tets whose
   * nodes are all fixed do not count): the median and the smallest. The conjugate-
   * gradient iterations of the implicit damping over the run so far, and how often the
   * contact's pair lists were searched whole and updated (after splits, or points moved).
   * The nodes copied where splits had left pieces joined only at a node or along an edge.
   */
  double GetMedianTetStep() const;
  double GetMinimumTetStep() const;
  vtkIdType GetNumberOfDampingIterations() const;
  vtkIdType GetNumberOfContactPairSearches() const;
  vtkIdType GetNumberOfContactPairUpdates() const;
  vtkIdType GetNumberOfPinchedNodes() const;
  ///@}

  ///@{
  /**
   * Where the steps' wall time went, per phase (seconds over the run so far): 0 forces,
   * 1 fracture test, 2 splits, 3 surface rebuilt after splits, 4 contact, 5 damping solve,
   * 6 update. Frames, output and field data are the rest of the run's time.
   */
  static int GetNumberOfPhases();
  static const char* GetPhaseName(int phase);
  double GetPhaseSeconds(int phase) const;
  ///@}

  ///@{
  /**
   * What a viewer checks in the frames (each frame also has them as field data
   * InvertedTets, MinDihedralAngle, FragmentsOnePercent, LargestFragmentFraction): the most
   * tets inverted in one frame (det F <= 0), the smallest dihedral angle of any tet in
   * material space over all frames (degrees), and in the last frame computed the pieces
   * holding at least 1 % of the volume and the largest piece's share of it. A run whose
   * frames had inverted tets says so in one warning at its end. And the deepest a surface
   * vertex went inside another fragment (field FragmentPenetration, in median surface edges)
   * and a point inside the obstacle (ObstaclePenetration, in its radius) over the frames.
   */
  vtkIdType GetMaxInvertedTets() const;
  double GetMaxFragmentPenetration() const;
  double GetMaxObstaclePenetration() const;
  double GetMinDihedralAngle() const;
  vtkIdType GetNumberOfFragmentsOnePercent() const;
  double GetLargestFragmentFraction() const;
  ///@}

  ///@{
  /**
   * Tets removed so far, and the fraction of the volume they held (their mass stays on their
   * nodes): slivers a split could not avoid, and, with fracture on, tets stretched past
   * MaximumStretch (largest principal stretch, default 3; 0 keeps them), the bridges a crack
   * left between pieces.
   */
  vtkIdType GetNumberOfRemovedTets() const;
  double GetRemovedVolumeFraction() const;
  vtkSetMacro(MaximumStretch, double);
  vtkGetMacro(MaximumStretch, double);
  ///@}

protected:
  vtkBrittleFractureSimulation();
  ~vtkBrittleFractureSimulation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double YoungsModulus = 1e9;
  double PoissonRatio = 0.3;
  int MaterialLaw = vtkElasticStress::ST_VENANT_KIRCHHOFF;
  double DampingPhi = 0.0;
  double DampingPsi = 0.0;
  double Density = 1000.0;
  double Toughness = 0.0;
  bool PaperStrainConvention = false;
  double Gravity[3] = { 0.0, 0.0, -9.81 };
  double EndTime = 0.1;
  double FrameInterval = 0.005;
  double TimeStep = 0.0;
  double CourantNumber = 0.8;
  bool ImplicitDamping = true;
  bool ImplicitStiffTets = true;
  double StiffStepFraction = 0.5;
  double DampingTolerance = 1e-4;
  double MinimumStepFraction = 0.0;
  bool Ground = true;
  double GroundHeight = 0.0;
  double Friction = 0.5;
  bool FragmentContact = true;
  double ContactSeparationSpeed = 1.0;
  double MaximumStretch = 3.0;
  bool FixNodesBelow = false;
  double FixedHeight = 0.0;
  bool Obstacle = false;
  double ObstacleCenter[3] = { 0.0, 0.0, 0.0 };
  double ObstacleVelocity[3] = { 0.0, 0.0, 0.0 };
  double ObstacleRadius = 0.1;
  double ObstacleMass = 1.0;
  double SnapDistance = 0.05;
  double SnapAngle = 0.1;
  double MinimumQuality = 0.2;
  double MinimumSize = 0.5;
  double MaximumSnapDistance = 0.5;
  double RefuseScore = 0.5;
  int MaxSplitsPerStep = 32;
  double MaximumCrackSpeed = 0.0;
  char* FileName = nullptr;
  vtkIdType NumberOfFragments = 0;

private:
  vtkBrittleFractureSimulation(const vtkBrittleFractureSimulation&) = delete;
  void operator=(const vtkBrittleFractureSimulation&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
  bool Start(vtkUnstructuredGrid* input);
  // Start's steps: the kernel's settings from the properties and the per-cell material
  // arrays, then the input's point Velocity and Fixed into the new simulation.
  bool MakeSettings(vtkUnstructuredGrid* input, fracture::SimulationSettings& settings);
  bool ReadPointState(vtkUnstructuredGrid* input);
  void StoreFrame();
  // RequestData's steps: the frame asked for (the last at or before the requested time, the
  // last of all without one), and the run on to it.
  std::size_t RequestedFrame(vtkInformationVector* outputVector) const;
  bool AdvanceTo(std::size_t target, vtkUnstructuredGrid* input);
  bool WriteFrame(std::size_t frame);
};

#endif
