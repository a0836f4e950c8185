/**
 * @class   vtkFractureSplit
 * @brief   split a tetrahedral mesh along the fracture planes of its failing nodes
 *
 * The input is a vtkUnstructuredGrid of VTK_TETRA with the point arrays `FractureCandidate`
 * (non-zero where the node fails), `FractureNormal` (the plane normal) and `FractureMargin`
 * (how far past the threshold), as vtkFractureCriterion writes them or a user sets them.
 * Optional point arrays: `ReferencePosition` (material coordinates; default the points) and
 * `Displacement` (the planes live in the deformed configuration x = X + u; default the
 * points themselves).
 *
 * Candidates are split one after the other, largest margin first, at most MaxSplits of them,
 * each on the mesh as the previous splits left it (O'Brien & Hodgins, section 4; the rules
 * are in Filters/Core/FractureSplit.h): the node is duplicated, its tets go to the side of
 * the plane they lie on, the tets the plane cuts become 3 (or 2), and every tet sharing a cut
 * edge is split too, so the mesh stays conforming. A candidate whose tets were already
 * changed by an earlier split in the same pass is still split with its own plane; the
 * filter does not re-evaluate stresses between splits (the simulation does). A candidate
 * whose plane leaves all its tets on one side splits nothing, and so does one whose every
 * cut would leave a tet under a quarter of the remesher's quality or size bound (its
 * quality-aware snapping grows the snap distance up to half an edge and turns the plane by
 * SnapAngle before giving up: such a tet would be a sliver, or would set the time step of a
 * simulation); GetNumberOfSplits counts the splits made.
 *
 * Output 0: the split mesh. New points on cut edges get every point array interpolated with
 * the edge parameter (`ReferencePosition`, which is always written, included); duplicated
 * nodes copy theirs; tets copy their parent's cell data; cell `FragmentId` numbers the
 * connected components through shared faces. The candidate arrays pass through.
 * Output 1: the crack surfaces as vtkPolyData, both sides (coincident triangles of opposite
 * orientation) on the output's points, with cell `CrackId` (connected crack sheets) and
 * `OpeningTime` (the input's time, 0 without one).
 */
#ifndef vtkFractureSplit_h
#define vtkFractureSplit_h

#include "FractureFiltersModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

class vtkPolyData;

class FRACTUREFILTERS_EXPORT vtkFractureSplit : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkFractureSplit* New();
  vtkTypeMacro(vtkFractureSplit, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * A vertex closer to the plane than SnapDistance times the mean edge length at the node
   * counts as on the plane (no sliver is cut next to it). Default 0.05.
   */
  vtkSetClampMacro(SnapDistance, double, 0.0, 0.5);
  vtkGetMacro(SnapDistance, double);
  ///@}

  ///@{
  /**
   * A vertex whose direction from the node is within SnapAngle (radians) of the plane counts
   * as on the plane. Default 0.1 (the paper's value).
   */
  vtkSetClampMacro(SnapAngle, double, 0.0, 1.0);
  vtkGetMacro(SnapAngle, double);
  ///@}

  ///@{
  /**
   * Quality-aware snapping (Filters/Core/FractureSplit.h): a cut that would leave a tet whose
   * shape quality (0 flat, 1 regular) is under MinimumQuality, or whose size is under
   * MinimumSize times the median input tet's, snaps farther (up to MaximumSnapDistance of an
   * edge, then with the plane turned by SnapAngle). When even the best option leaves a tet
   * under RefuseScore times either bound, the node is not split (it may split later, when
   * its plane has turned): such a tet would be a sliver, or would set the time step.
   * Defaults 0.2, 0.3, 0.5 and 0.25; 0 turns a check off.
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
   * At most this many splits per execution, largest margins first. Default 1000000.
   */
  vtkSetClampMacro(MaxSplits, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MaxSplits, vtkIdType);
  ///@}

  /**
   * Results of the last execution.
   */
  vtkGetMacro(NumberOfSplits, vtkIdType);
  vtkGetMacro(NumberOfFragments, vtkIdType);

  /**
   * The crack surface (output port 1).
   */
  vtkPolyData* GetCrackSurface();

protected:
  vtkFractureSplit();
  ~vtkFractureSplit() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double SnapDistance = 0.05;
  double SnapAngle = 0.1;
  double MinimumQuality = 0.2;
  double MinimumSize = 0.3;
  double MaximumSnapDistance = 0.5;
  double RefuseScore = 0.25;
  vtkIdType MaxSplits = 1000000;
  vtkIdType NumberOfSplits = 0;
  vtkIdType NumberOfFragments = 0;

private:
  vtkFractureSplit(const vtkFractureSplit&) = delete;
  void operator=(const vtkFractureSplit&) = delete;
};

#endif
