/**
 * @class   vtkFractureCriterion
 * @brief   tag where a body would fracture, and along which plane, from a stress field
 *
 * Input array 0 (SetInputArrayToProcess) is a symmetric tensor on points or cells, with 6
 * components or 9 (row-major; its symmetric part is used). The order of 6 components comes
 * from their names when they name the six pairs of axes (XX, Sxx, S11, s_xx, ... in any
 * case, after any prefix: see fracture::SymmetricTensorOrderFromNames), else from
 * TensorLayout (VTK's XX YY ZZ XY YZ XZ by default; a warning then names the layout). The
 * default selection, the point array `SeparationTensor`, falls back to the cell array
 * `CauchyStress`, else the point array `CauchyStress`, when the input has none; any other
 * selection must be in the input. The tensor may come from
 * vtkElasticStress or from another solver's result file (e.g. a CalculiX or Abaqus export).
 * Any vtkDataSet works; all input arrays pass through.
 *
 * Criteria (s1 >= s2 >= s3 the eigenvalues, v1, v3 their eigenvectors; the entity fails
 * when its value exceeds the threshold):
 * - SeparationTensor (default): s1 of the separation tensor against the toughness;
 *   plane normal v1 (O'Brien & Hodgins).
 * - MaxPrincipalStress (Rankine): s1 against the tensile strength; plane normal v1.
 *   Compression never fails.
 * - VonMises: sqrt(((s1-s2)^2 + (s2-s3)^2 + (s3-s1)^2) / 2) against the strength; normal
 *   of the plane of largest shear, (v1 + v3) / sqrt(2).
 * - Tresca: s1 - s3 against the strength; the same normal.
 * - MohrCoulomb: s1 - (St / Sc) s3 against St, i.e. s1 / St - s3 / Sc >= 1, with St the
 *   Threshold and Sc the CompressiveStrength; normal in the v1-v3 plane at
 *   45 deg + phi / 2 from v3, sin phi = (Sc - St) / (Sc + St).
 *
 * The threshold is SetThreshold(), or per cell the cell array `Toughness` where present
 * (for a point tensor, a node takes the smallest Toughness of its cells).
 *
 * Outputs:
 * - point `FractureCandidate` (1 where the node fails, else 0), `FractureNormal` (unit),
 *   `FractureMargin` (value minus threshold, on every node).
 * - for a cell tensor also cell `CellFails`, `FractureNormal` and `FractureMargin`; the
 *   point arrays then come from the node's cells: the cell with the largest margin decides
 *   the node's margin and normal, and the node is a candidate when that margin is positive.
 * - field data `NumberOfFractureCandidates` and `WorstFractureMargin` (the largest point
 *   margin).
 * Entities whose tensor holds NaN are not tagged (margin NaN); a warning counts them.
 */
#ifndef vtkFractureCriterion_h
#define vtkFractureCriterion_h

#include "FractureFiltersModule.h" // for export macro
#include "vtkDataSetAlgorithm.h"

class FRACTUREFILTERS_EXPORT vtkFractureCriterion : public vtkDataSetAlgorithm
{
public:
  static vtkFractureCriterion* New();
  vtkTypeMacro(vtkFractureCriterion, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Criteria
  {
    SEPARATION_TENSOR = 0,
    MAX_PRINCIPAL_STRESS = 1,
    VON_MISES = 2,
    TRESCA = 3,
    MOHR_COULOMB = 4
  };

  ///@{
  /**
   * The criterion. Default SeparationTensor.
   */
  vtkSetClampMacro(Criterion, int, SEPARATION_TENSOR, MOHR_COULOMB);
  vtkGetMacro(Criterion, int);
  void SetCriterionToSeparationTensor() { this->SetCriterion(SEPARATION_TENSOR); }
  void SetCriterionToMaxPrincipalStress() { this->SetCriterion(MAX_PRINCIPAL_STRESS); }
  void SetCriterionToVonMises() { this->SetCriterion(VON_MISES); }
  void SetCriterionToTresca() { this->SetCriterion(TRESCA); }
  void SetCriterionToMohrCoulomb() { this->SetCriterion(MOHR_COULOMB); }
  ///@}

  ///@{
  /**
   * The critical value: the toughness for SeparationTensor (a force), the tensile
   * strength for MaxPrincipalStress and MohrCoulomb, the strength for VonMises and Tresca
   * (stresses). Must be positive. A cell array `Toughness` overrides it. Default 1e6.
   */
  vtkSetMacro(Threshold, double);
  vtkGetMacro(Threshold, double);
  ///@}

  ///@{
  /**
   * The compressive strength Sc of MohrCoulomb (positive). Default 1e7.
   */
  vtkSetMacro(CompressiveStrength, double);
  vtkGetMacro(CompressiveStrength, double);
  ///@}

  ///@{
  /**
   * The order of a 6-component tensor whose components are not named: VTK (XX YY ZZ XY YZ
   * XZ; also CalculiX's XX YY ZZ XY YZ ZX), ABAQUS (S11 S22 S33 S12 S13 S23, also
   * Code_Aster's) or VOIGT (XX YY ZZ YZ XZ XY). Named components take precedence.
   * Default VTK.
   */
  enum TensorLayouts
  {
    VTK_LAYOUT = 0,
    ABAQUS_LAYOUT = 1,
    VOIGT_LAYOUT = 2
  };
  vtkSetClampMacro(TensorLayout, int, VTK_LAYOUT, VOIGT_LAYOUT);
  vtkGetMacro(TensorLayout, int);
  void SetTensorLayoutToVTK() { this->SetTensorLayout(VTK_LAYOUT); }
  void SetTensorLayoutToAbaqus() { this->SetTensorLayout(ABAQUS_LAYOUT); }
  void SetTensorLayoutToVoigt() { this->SetTensorLayout(VOIGT_LAYOUT); }
  ///@}

  ///@{
  /**
   * Results of the last execution: the number of candidate nodes and the largest margin.
   */
  vtkGetMacro(NumberOfCandidates, vtkIdType);
  vtkGetMacro(WorstMargin, double);
  ///@}

protected:
  vtkFractureCriterion();
  ~vtkFractureCriterion() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  // One more ghost level on distributed data (a node takes the worst of its cells).
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Criterion = SEPARATION_TENSOR;
  double Threshold = 1e6;
  double CompressiveStrength = 1e7;
  int TensorLayout = VTK_LAYOUT;
  vtkIdType NumberOfCandidates = 0;
  double WorstMargin = 0.0;

private:
  // RequestData's steps: the tensor to evaluate (null after an error), the order of its six
  // components, the summary of the tags in field data.
  vtkDataArray* SelectTensor(vtkDataSet* input, int& association);
  void ComponentOrder(vtkDataArray* tensor, int order[6]);
  void Summarize(vtkDataSet* output);

  vtkFractureCriterion(const vtkFractureCriterion&) = delete;
  void operator=(const vtkFractureCriterion&) = delete;
};

#endif
