/**
 * @class   vtkOpenVDBWriter
 * @brief   write fragments as OpenVDB level-set grids (.vdb), for renderers and VFX tools
 *
 * Accepts the split tet grid (cell `FragmentId`; each fragment is voxelised with the same
 * kernel as vtkFragmentLevelSet, in the deformed configuration when a point `Displacement`
 * is present), triangle surfaces with cell `FragmentId` (vtkFragmentLevelSet's output 0), or
 * vtkImageData, whose active point scalars become one fog-volume grid.
 *
 * Each fragment becomes a grid named `fragment_<id>` of class level set, with the metadata
 * `volume`, `level_set_volume`, `mass` and `centroid`. Voxel size: VoxelSize, or when 0
 * RelativeVoxelSize times each fragment's bounding diagonal. Open the file in Houdini or
 * Blender (Import OpenVDB), or inspect it with `vdb_print -l`.
 */
#ifndef vtkOpenVDBWriter_h
#define vtkOpenVDBWriter_h

#include "FractureFiltersModule.h" // for export macro
#include "vtkWriter.h"

class FRACTUREFILTERS_EXPORT vtkOpenVDBWriter : public vtkWriter
{
public:
  static vtkOpenVDBWriter* New();
  vtkTypeMacro(vtkOpenVDBWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The .vdb file to write.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Voxel size (input unit); 0 uses RelativeVoxelSize. Default 0.
   */
  vtkSetMacro(VoxelSize, double);
  vtkGetMacro(VoxelSize, double);
  ///@}

  ///@{
  /**
   * Voxel size as a fraction of each fragment's bounding diagonal. Default 0.02.
   */
  vtkSetMacro(RelativeVoxelSize, double);
  vtkGetMacro(RelativeVoxelSize, double);
  ///@}

  ///@{
  /**
   * Narrow-band half width in voxels. Default 3.
   */
  vtkSetClampMacro(HalfBandWidth, double, 1.0, 100.0);
  vtkGetMacro(HalfBandWidth, double);
  ///@}

  ///@{
  /**
   * Density for the `mass` metadata where the grid has no cell `Density`. Default 1000.
   */
  vtkSetMacro(Density, double);
  vtkGetMacro(Density, double);
  ///@}

protected:
  vtkOpenVDBWriter() = default;
  ~vtkOpenVDBWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  double VoxelSize = 0.0;
  double RelativeVoxelSize = 0.02;
  double HalfBandWidth = 3.0;
  double Density = 1000.0;

private:
  vtkOpenVDBWriter(const vtkOpenVDBWriter&) = delete;
  void operator=(const vtkOpenVDBWriter&) = delete;
};

#endif
