/**
 * @class   vtkTetGenTetrahedralize
 * @brief   tetrahedralize the volume enclosed by closed surfaces with TetGen
 *
 * The input is a closed surface (vtkPolyData with polygons; non-triangles are
 * triangulated, exactly coincident points are merged) or any vtkDataSet whose outer surface
 * is closed (its surface is extracted first). The output is a vtkUnstructuredGrid of
 * VTK_TETRA cells only, each with positive volume in VTK's vertex order (the first three
 * points seen from the fourth run counter-clockwise).
 *
 * Several closed shells are allowed: a shell nested inside another at odd depth bounds a
 * hole, the others bound separate solid regions; the cell array `RegionId` numbers the
 * regions in the order of their outer shell's first triangle.
 *
 * The input points come first in the output, in their (merged) order, and carry the input
 * point data; points TetGen adds (Steiner points) get zero in every array. The cell array
 * `RegionId` is always written.
 *
 * Mesh quality follows the named parameters (RadiusEdgeRatio, MinDihedralAngle, MaxVolume,
 * RelativeMaxVolume, PreserveSurface). A graded mesh follows a point array of the surface,
 * input array 0 (default `MeshSize`, used when present): the edge length wanted at each
 * surface point, which TetGen interpolates inside (its `m`, a size per point); every value must
 * be positive and finite. Experts can give raw TetGen switches with
 * SetSwitches(); they then replace the named parameters. The filter always adds `z`
 * (zero-based indices) and, unless `V` is given, `Q` (quiet); `A` is added when there are
 * several regions.
 *
 * On distributed data (MPI pieces) the surface's pieces are gathered and meshed on the first
 * process; the other processes output nothing (an empty piece is no error there).
 *
 * Bad input (empty, no polygons, NaN coordinates, an open or non-manifold surface, a
 * self-intersecting surface (Repair unites closed shells that cross each other, but not a
 * shell that crosses itself), or any error TetGen reports) gives an error naming the
 * problem, an empty output and a failed request; TetGen never ends the process.
 */
#ifndef vtkTetGenTetrahedralize_h
#define vtkTetGenTetrahedralize_h

#include "FractureFiltersModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

#include <string> // for std::string

class FRACTUREFILTERS_EXPORT vtkTetGenTetrahedralize : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkTetGenTetrahedralize* New();
  vtkTypeMacro(vtkTetGenTetrahedralize, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Upper bound of a tet's circumradius divided by its shortest edge (TetGen `q`).
   * Smaller is better shaped; TetGen guarantees termination above 2 and usually works down
   * to about 1.1. Zero or less disables quality refinement (and MinDihedralAngle).
   * Default 2.0.
   */
  vtkSetMacro(RadiusEdgeRatio, double);
  vtkGetMacro(RadiusEdgeRatio, double);
  ///@}

  ///@{
  /**
   * Lower bound, in degrees, of the dihedral angles TetGen aims for (second value of `q`).
   * Zero leaves TetGen's own default. Effective only with RadiusEdgeRatio > 0.
   * Default 0.
   */
  vtkSetClampMacro(MinDihedralAngle, double, 0.0, 70.0);
  vtkGetMacro(MinDihedralAngle, double);
  ///@}

  ///@{
  /**
   * Upper bound of a tet's volume in the input's unit cubed (TetGen `a`).
   * Zero or less means no bound. Takes precedence over RelativeMaxVolume. Default 0.
   */
  vtkSetMacro(MaxVolume, double);
  vtkGetMacro(MaxVolume, double);
  ///@}

  ///@{
  /**
   * Upper bound of a tet's volume as a fraction of the total enclosed volume, so that the
   * same value gives the same mesh density in any unit (1e-3: at least about a thousand
   * tets). Used when MaxVolume is not set; zero or less means no bound. Default 0.
   */
  vtkSetMacro(RelativeMaxVolume, double);
  vtkGetMacro(RelativeMaxVolume, double);
  ///@}

  ///@{
  /**
   * Keep the input surface triangles as the boundary: TetGen adds no points on the
   * surface (TetGen `Y`). Default off.
   */
  vtkSetMacro(PreserveSurface, bool);
  vtkGetMacro(PreserveSurface, bool);
  vtkBooleanMacro(PreserveSurface, bool);
  ///@}

  ///@{
  /**
   * Repair a real-world surface before meshing (default off): merge points closer than
   * RepairTolerance times the bounding box's diagonal (default 1e-6; the gaps CAD exports
   * leave between faces), drop the triangles that collapse and duplicate triangles, fill
   * holes, make the orientation consistent and outward, and replace closed shells that cross
   * each other by their union. The output's field data `RepairReport` (one tuple:
   * MergedPoints, DegenerateTriangles, DuplicateTriangles, HoleTriangles, FlippedTriangles,
   * UnitedShells) and one warning line say what changed. A single shell that crosses itself
   * is still refused (TetGen's own detection) with an error.
   */
  vtkSetMacro(Repair, bool);
  vtkGetMacro(Repair, bool);
  vtkBooleanMacro(Repair, bool);
  vtkSetClampMacro(RepairTolerance, double, 0.0, 0.1);
  vtkGetMacro(RepairTolerance, double);
  ///@}

  ///@{
  /**
   * TetGen's mesh optimisation after meshing (TetGen `O`, `o/`): OptimizationLevel 0 (none)
   * to 9 (most passes of edge/face flips, smoothing and vertex insertion), TetGen's default
   * 2; MaxDihedralAngle (degrees, TetGen `o/`) the largest dihedral angle those passes aim
   * below, 0 keeping TetGen's default (165 with quality refinement). A simulation's explicit
   * step is set by its worst tet: optimising removes the flattest ones.
   */
  vtkSetClampMacro(OptimizationLevel, int, 0, 9);
  vtkGetMacro(OptimizationLevel, int);
  vtkSetClampMacro(MaxDihedralAngle, double, 0.0, 179.0);
  vtkGetMacro(MaxDihedralAngle, double);
  ///@}

  ///@{
  /**
   * Raw TetGen switches (e.g. "pq1.414a0.0001"). When set and not empty they replace the
   * named parameters above. Default none.
   */
  vtkSetStringMacro(Switches);
  vtkGetStringMacro(Switches);
  ///@}

  /**
   * The switches the next (or last) run passes to TetGen, built from the parameters.
   */
  std::string GetEffectiveSwitches(
    double enclosedVolume, bool severalRegions, bool sized = false) const;

protected:
  vtkTetGenTetrahedralize();
  ~vtkTetGenTetrahedralize() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double RadiusEdgeRatio = 2.0;
  double MinDihedralAngle = 0.0;
  double MaxVolume = 0.0;
  double RelativeMaxVolume = 0.0;
  bool PreserveSurface = false;
  bool Repair = false;
  double RepairTolerance = 1e-6;
  int OptimizationLevel = 2;
  double MaxDihedralAngle = 0.0;
  char* Switches = nullptr;

private:
  vtkTetGenTetrahedralize(const vtkTetGenTetrahedralize&) = delete;
  void operator=(const vtkTetGenTetrahedralize&) = delete;

  ///@{
  /**
   * The steps of RequestData, in order. MeshingState carries what one step hands the next;
   * a step that returns false has reported its error.
   */
  struct MeshingState;
  bool ExtractPolygons(vtkDataSet* input, MeshingState& state);
  void Triangulate(MeshingState& state);
  bool CheckMeshSize(MeshingState& state);
  bool CheckTopology(MeshingState& state);
  bool FindHolesAndRegions(MeshingState& state);
  bool Tetrahedralize(MeshingState& state, const std::string& switches, bool severalRegions);
  void BuildOutput(const MeshingState& state, vtkUnstructuredGrid* output);
  void AddRepairReport(const MeshingState& state, vtkUnstructuredGrid* output);
  ///@}
};

#endif
