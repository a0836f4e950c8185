/**
 * @class   vtkElasticStress
 * @brief   strain, stress, principal stresses, nodal forces and the separation tensor of a
 *          displaced tetrahedral mesh
 *
 * The input is a vtkUnstructuredGrid whose points are the reference (material) positions X,
 * and a point vector array u (input array 0, default `Displacement`): the deformed positions
 * are x = X + u. Meshes of linear tetrahedra take the vectorised path with every output
 * below. Other 3D cells (hexahedra, voxels, wedges, pyramids and their quadratic forms, alone
 * or mixed) get the cell outputs at each cell's centre, F = I + sum u_i grad N_i^T from the
 * isoparametric derivatives of its shape functions (vtkCell::InterpolateDerivs), exact for a
 * linear displacement on any cell; the point outputs (nodal forces, their tensile and
 * compressive parts, the separation tensor) integrate each cell's forces at its Gauss points
 * (2 x 2 x 2 on hexahedra and voxels, 3 x 3 x 3 on quadratic hexahedra, 4 points on quadratic
 * tets, 3 x 2 or 3 x 3 on wedges); on a mesh with pyramids they are skipped, with a warning
 * that says so. 1D and 2D cells and polyhedra are refused with an error. An optional point array
 * `Velocity` (input array 1) adds the strain-rate damping stress of O'Brien & Hodgins.
 *
 * Per tet (cell data), with Dm and Ds the edge matrices [X1-X0, X2-X0, X3-X0] in material and
 * world space:
 * - `DeformationGradient` (9, row-major) F = Ds Dm^-1
 * - `GreenStrain` (6) E = (F^T F - I) / 2
 * - `PK2Stress` (6) S; St. Venant-Kirchhoff: S = lambda tr(E) I + 2 mu E
 * - `CauchyStress` (6) sigma = F S F^T / J (the first Piola-Kirchhoff P = F S)
 * - `PrincipalStresses` (3) eigenvalues of sigma, descending; `MaxPrincipalStress` (1);
 *   `MaxPrincipalDirection` (3, unit eigenvector of the largest)
 * - `VonMisesStress` (1) sqrt(((s1-s2)^2 + (s2-s3)^2 + (s3-s1)^2) / 2)
 * - `VolumeRatio` (1) J = det F
 * Per point:
 * - `NodalForce` (3): the elastic (and damping) force, f = -V0 P Dm^-T on vertices 1-3 of
 *   each tet and minus their sum on vertex 0, summed over the tets of the node; this is
 *   minus the gradient of the elastic energy.
 * - `TensileForce`, `CompressiveForce` (3): the same with sigma replaced by its positive
 *   (negative) eigen-part; they add up to NodalForce. For isotropic elastic laws S and
 *   sigma are coaxial, so this split equals the paper's split of S.
 * - `SeparationTensor` (6): 1/2 (-m(sum f+) + sum m(f+) + m(sum f-) - sum m(f-)) over the
 *   tets of the node, m(a) = a a^T / |a| (O'Brien & Hodgins, eq. 15).
 * Symmetric tensors are stored XX, YY, ZZ, XY, YZ, XZ.
 *
 * Material: Young's modulus E and Poisson's ratio nu give the Lame parameters
 * lambda = E nu / ((1 + nu)(1 - 2 nu)) and mu = E / (2 (1 + nu)). Per-cell arrays
 * `YoungsModulus` and `PoissonRatio` override the parameters cell by cell.
 * Laws: St. Venant-Kirchhoff (default), Linear (small strain: eps = (F + F^T)/2 - I,
 * sigma = lambda tr(eps) I + 2 mu eps, and S = P = sigma), and Corotated
 * (P = 2 mu (F - R) + lambda (J - 1) J F^-T with F = R U), which stays well behaved under
 * large compression and inversion.
 *
 * PaperStrainConvention: the 1999 paper writes its strain as F^T F - I (twice the Green
 * strain). With the switch on, GreenStrain reports that strain; nothing else changes. Its
 * Table 1 constants are entered as printed: its nodal force (eq. 27) carries a factor
 * vol / 2, f_i = -V0 F (sigma / 2) grad N_i, and sigma / 2 = lambda tr(E) I + 2 mu E, so the
 * paper simulated the standard St. Venant-Kirchhoff forces with lambda and mu as printed
 * (and phi, psi acting on the Green strain rate as printed).
 *
 * Inverted deformed tets (J <= 0) are not an error: VolumeRatio shows them, a warning
 * counts them, and every output stays finite. Bad input (non-tet cells, a missing or
 * non-3-component displacement, NaN, zero-volume or inverted reference tets, E <= 0 or
 * nu outside (-1, 0.5)) gives an error and a failed request.
 *
 * The work runs in parallel with vtkSMPTools; nodal sums use one buffer per extra thread.
 * St. Venant-Kirchhoff tets are evaluated 8 at a time in vector registers
 * (fracture::EvaluateBatch). Re-executing on a mesh of the same size writes into the previous
 * output arrays that nothing else references any more (saving the page faults of fresh
 * memory); an array you still hold (e.g. from GetOutput()->GetCellData()->GetArray()) keeps
 * its values and a new one is allocated.
 */
#ifndef vtkElasticStress_h
#define vtkElasticStress_h

#include "FractureFiltersModule.h" // for export macro
#include "vtkFieldData.h"          // for PreviousOutputArrays
#include "vtkNew.h"                // for PreviousOutputArrays
#include "vtkUnstructuredGridAlgorithm.h"

class FRACTUREFILTERS_EXPORT vtkElasticStress : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkElasticStress* New();
  vtkTypeMacro(vtkElasticStress, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MaterialLaws
  {
    ST_VENANT_KIRCHHOFF = 0,
    LINEAR = 1,
    COROTATED = 2
  };

  ///@{
  /**
   * Young's modulus (Pa, or any consistent unit) and Poisson's ratio, used where the
   * input has no `YoungsModulus` / `PoissonRatio` cell arrays. Defaults: 1e9 and 0.3.
   */
  vtkSetMacro(YoungsModulus, double);
  vtkGetMacro(YoungsModulus, double);
  vtkSetMacro(PoissonRatio, double);
  vtkGetMacro(PoissonRatio, double);
  ///@}

  /**
   * Set Young's modulus and Poisson's ratio from Lame parameters:
   * E = mu (3 lambda + 2 mu) / (lambda + mu), nu = lambda / (2 (lambda + mu)).
   */
  void SetLameParameters(double lambda, double mu);

  ///@{
  /**
   * The constitutive law. Default St. Venant-Kirchhoff.
   */
  vtkSetClampMacro(MaterialLaw, int, ST_VENANT_KIRCHHOFF, COROTATED);
  vtkGetMacro(MaterialLaw, int);
  void SetMaterialLawToStVenantKirchhoff() { this->SetMaterialLaw(ST_VENANT_KIRCHHOFF); }
  void SetMaterialLawToLinear() { this->SetMaterialLaw(LINEAR); }
  void SetMaterialLawToCorotated() { this->SetMaterialLaw(COROTATED); }
  ///@}

  ///@{
  /**
   * Damping coefficients phi and psi of the strain-rate stress phi tr(nu) I + 2 psi nu
   * (nu the rate of the Green strain), applied where the input has point `Velocity`.
   * It damps only non-rigid motion. Defaults 0.
   */
  vtkSetMacro(DampingPhi, double);
  vtkGetMacro(DampingPhi, double);
  vtkSetMacro(DampingPsi, double);
  vtkGetMacro(DampingPsi, double);
  ///@}

  ///@{
  /**
   * Report GreenStrain in the 1999 paper's convention, F^T F - I (see the class
   * description); stresses and forces do not change. Default off.
   */
  vtkSetMacro(PaperStrainConvention, bool);
  vtkGetMacro(PaperStrainConvention, bool);
  vtkBooleanMacro(PaperStrainConvention, bool);
  ///@}

  ///@{
  /**
   * Output switches; each one off saves its memory and work. All default on.
   * ComputePrincipalStresses covers PrincipalStresses, MaxPrincipalStress and
   * MaxPrincipalDirection; ComputeNodalForces covers NodalForce, TensileForce and
   * CompressiveForce.
   */
  vtkSetMacro(ComputeDeformationGradient, bool);
  vtkGetMacro(ComputeDeformationGradient, bool);
  vtkBooleanMacro(ComputeDeformationGradient, bool);
  vtkSetMacro(ComputeGreenStrain, bool);
  vtkGetMacro(ComputeGreenStrain, bool);
  vtkBooleanMacro(ComputeGreenStrain, bool);
  vtkSetMacro(ComputePK2Stress, bool);
  vtkGetMacro(ComputePK2Stress, bool);
  vtkBooleanMacro(ComputePK2Stress, bool);
  vtkSetMacro(ComputeCauchyStress, bool);
  vtkGetMacro(ComputeCauchyStress, bool);
  vtkBooleanMacro(ComputeCauchyStress, bool);
  vtkSetMacro(ComputePrincipalStresses, bool);
  vtkGetMacro(ComputePrincipalStresses, bool);
  vtkBooleanMacro(ComputePrincipalStresses, bool);
  vtkSetMacro(ComputeVonMisesStress, bool);
  vtkGetMacro(ComputeVonMisesStress, bool);
  vtkBooleanMacro(ComputeVonMisesStress, bool);
  vtkSetMacro(ComputeVolumeRatio, bool);
  vtkGetMacro(ComputeVolumeRatio, bool);
  vtkBooleanMacro(ComputeVolumeRatio, bool);
  vtkSetMacro(ComputeNodalForces, bool);
  vtkGetMacro(ComputeNodalForces, bool);
  vtkBooleanMacro(ComputeNodalForces, bool);
  vtkSetMacro(ComputeSeparationTensor, bool);
  vtkGetMacro(ComputeSeparationTensor, bool);
  vtkBooleanMacro(ComputeSeparationTensor, bool);
  ///@}

  ///@{
  /**
   * Also average GreenStrain, PK2Stress, CauchyStress and VonMisesStress to the points (each
   * point: the mean over its cells; point arrays of the same names), as engineers plot
   * nodal stresses. Default off.
   */
  vtkSetMacro(ComputePointStresses, bool);
  vtkGetMacro(ComputePointStresses, bool);
  vtkBooleanMacro(ComputePointStresses, bool);
  ///@}

  /**
   * The number of tets with det F <= 0 found by the last execution.
   */
  vtkGetMacro(NumberOfInvertedTets, vtkIdType);

protected:
  vtkElasticStress();
  ~vtkElasticStress() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  // Runs just before an execution, while the output still holds the previous results: keeps
  // their arrays for RequestData to write into (the executive empties the output in between).
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double YoungsModulus = 1e9;
  double PoissonRatio = 0.3;
  int MaterialLaw = ST_VENANT_KIRCHHOFF;
  double DampingPhi = 0.0;
  double DampingPsi = 0.0;
  bool PaperStrainConvention = false;
  bool ComputeDeformationGradient = true;
  bool ComputeGreenStrain = true;
  bool ComputePK2Stress = true;
  bool ComputeCauchyStress = true;
  bool ComputePrincipalStresses = true;
  bool ComputeVonMisesStress = true;
  bool ComputeVolumeRatio = true;
  bool ComputeNodalForces = true;
  bool ComputeSeparationTensor = true;
  bool ComputePointStresses = false;
  vtkIdType NumberOfInvertedTets = 0;
  // The previous output's double arrays, held only while an execution runs.
  vtkNew<vtkFieldData> PreviousOutputArrays;

private:
  // RequestData's steps, on one execution's state (vtkElasticStress.cxx).
  struct Execution;
  bool CheckInput(Execution& e);
  void MakeOutputArrays(Execution& e);
  void EvaluateTets(Execution& e);
  void EvaluateOtherCells(Execution& e);
  void ReportBadCells(const Execution& e);
  void AddOutputArrays(const Execution& e, vtkUnstructuredGrid* output);

  vtkElasticStress(const vtkElasticStress&) = delete;
  void operator=(const vtkElasticStress&) = delete;
};

#endif
