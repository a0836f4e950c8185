/**
 * @class   vtkFragmentLevelSet
 * @brief   fragments of a split tet mesh as OpenVDB level sets: smooth surfaces and measures
 *
 * Input: the split tet grid with cell `FragmentId` (vtkFractureSplit's output or a
 * simulation frame), in the deformed configuration x = X + u when it has a point
 * `Displacement` (X = `ReferencePosition` or the points). The boundary of each fragment
 * becomes a narrow-band signed-distance grid (openvdb::tools::meshToVolume), voxel size
 * VoxelSize or, when that is 0, RelativeVoxelSize times the fragment's bounding diagonal.
 *
 * Output 0: the smooth fragment surfaces (openvdb::tools::volumeToMesh, Adaptivity) as
 * triangles with cell `FragmentId`. Output 1: a vtkTable with one row per fragment:
 * `FragmentId`, `Volume` (of its tets), `LevelSetVolume` (interior voxels x voxel volume),
 * `Mass` (Density, or cell `Density`, times material volume), `Centroid` (3), `Bounds` (6),
 * `VoxelSize`.
 *
 * On distributed data (MPI pieces) the pieces are gathered on the first process, shared points
 * merged, so that a fragment spread over several pieces is one level set with one row; the
 * other processes output nothing.
 *
 * Fragments smaller than a voxel get no level set; a warning counts them. A voxel size that
 * would need more than MaxVoxels narrow-band voxels in all is refused before anything is
 * allocated.
 */
#ifndef vtkFragmentLevelSet_h
#define vtkFragmentLevelSet_h

#include "FractureFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkTable;

class FRACTUREFILTERS_EXPORT vtkFragmentLevelSet : public vtkPolyDataAlgorithm
{
public:
  static vtkFragmentLevelSet* New();
  vtkTypeMacro(vtkFragmentLevelSet, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Voxel size in the input's unit; 0 uses RelativeVoxelSize. Negative is an error.
   * Default 0.
   */
  vtkSetMacro(VoxelSize, double);
  vtkGetMacro(VoxelSize, double);
  ///@}

  ///@{
  /**
   * Voxel size as a fraction of each fragment's bounding-box diagonal. Default 0.02.
   */
  vtkSetMacro(RelativeVoxelSize, double);
  vtkGetMacro(RelativeVoxelSize, double);
  ///@}

  ///@{
  /**
   * Half width of the narrow band, in voxels. Default 3.
   */
  vtkSetClampMacro(HalfBandWidth, double, 1.0, 100.0);
  vtkGetMacro(HalfBandWidth, double);
  ///@}

  ///@{
  /**
   * Adaptivity of the surface extraction, 0 (uniform triangles) to 1. Default 0.
   */
  vtkSetClampMacro(Adaptivity, double, 0.0, 1.0);
  vtkGetMacro(Adaptivity, double);
  ///@}

  ///@{
  /**
   * Density for the masses where the input has no cell `Density`. Default 1000.
   */
  vtkSetMacro(Density, double);
  vtkGetMacro(Density, double);
  ///@}

  ///@{
  /**
   * The most narrow-band voxels all fragments together may need. Default 2e8 (about 2 GB).
   */
  vtkSetMacro(MaxVoxels, double);
  vtkGetMacro(MaxVoxels, double);
  ///@}

  /**
   * The fragment table (output port 1).
   */
  vtkTable* GetFragmentTable();

protected:
  vtkFragmentLevelSet();
  ~vtkFragmentLevelSet() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double VoxelSize = 0.0;
  double RelativeVoxelSize = 0.02;
  double HalfBandWidth = 3.0;
  double Adaptivity = 0.0;
  double Density = 1000.0;
  double MaxVoxels = 2e8;

private:
  vtkFragmentLevelSet(const vtkFragmentLevelSet&) = delete;
  void operator=(const vtkFragmentLevelSet&) = delete;
};

#endif
