#include "vtkTetGenTetrahedralize.h"

#include "FractureDistributed.h"
#include "FractureTetGenRunner.h"
#include "TetGenTetrahedralize.h"

#include "vtkAppendPolyData.h"
#include "vtkBooleanOperationPolyDataFilter.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkDataArray.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkFieldData.h"
#include "vtkFillHolesFilter.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkIntersectionPolyDataFilter.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataConnectivityFilter.h"
#include "vtkPolyDataNormals.h"
#include "vtkRemoveDuplicatePolys.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCleanPolyData.h"
#include "vtkTriangleFilter.h"
#include "vtkUnstructuredGrid.h"

#include <tetgen.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

vtkStandardNewMacro(vtkTetGenTetrahedralize);

namespace
{
// What Repair changed, in the order of RepairReport's components.
struct RepairCounts
{
  vtkIdType MergedPoints = 0, Degenerate = 0, Duplicates = 0, FilledTriangles = 0, Flipped = 0,
            UnitedShells = 0;
};

// Closed shells that cross each other are replaced by their union (VTK's
// vtkBooleanOperationPolyDataFilter), one crossing pair at a time; nested or apart, they stay.
vtkSmartPointer<vtkPolyData> UniteCrossingShells(vtkPolyData* surface, vtkIdType& united)
{
  vtkNew<vtkPolyDataConnectivityFilter> regions;
  regions->SetInputData(surface);
  regions->SetExtractionModeToAllRegions();
  regions->Update();
  const int count = regions->GetNumberOfExtractedRegions();
  vtkSmartPointer<vtkPolyData> result = surface;
  if (count < 2)
  {
    return result;
  }
  std::vector<vtkSmartPointer<vtkPolyData>> shells;
  for (int r = 0; r < count; ++r)
  {
    vtkNew<vtkPolyDataConnectivityFilter> one;
    one->SetInputData(surface);
    one->SetExtractionModeToSpecifiedRegions();
    one->AddSpecifiedRegion(r);
    vtkNew<vtkCleanPolyData> compact; // drop the other shells' points
    compact->SetInputConnection(one->GetOutputPort());
    compact->PointMergingOff();
    compact->Update();
    shells.push_back(compact->GetOutput());
  }
  auto overlap = [](vtkPolyData* a, vtkPolyData* b)
  {
    double p[6], q[6];
    a->GetBounds(p);
    b->GetBounds(q);
    return p[0] <= q[1] && q[0] <= p[1] && p[2] <= q[3] && q[2] <= p[3] && p[4] <= q[5] &&
      q[4] <= p[5];
  };
  for (bool changed = true; changed;)
  {
    changed = false;
    for (std::size_t i = 0; i < shells.size() && !changed; ++i)
    {
      for (std::size_t j = i + 1; j < shells.size() && !changed; ++j)
      {
        if (!overlap(shells[i], shells[j]))
        {
          continue;
        }
        vtkNew<vtkIntersectionPolyDataFilter> crossing;
        crossing->SetInputData(0, shells[i]);
        crossing->SetInputData(1, shells[j]);
        crossing->SplitFirstOutputOff();
        crossing->SplitSecondOutputOff();
        crossing->Update();
        if (crossing->GetNumberOfIntersectionPoints() == 0)
        {
          continue;
        }
        vtkNew<vtkBooleanOperationPolyDataFilter> unite;
        unite->SetOperationToUnion();
        unite->SetInputData(0, shells[i]);
        unite->SetInputData(1, shells[j]);
        unite->Update();
        shells[i] = unite->GetOutput();
        shells.erase(shells.begin() + static_cast<std::ptrdiff_t>(j));
        ++united;
        changed = true;
      }
    }
  }
  if (united == 0)
  {
    return result;
  }
  vtkNew<vtkAppendPolyData> append;
  for (const auto& shell : shells)
  {
    append->AddInputData(shell);
  }
  vtkNew<vtkStaticCleanPolyData> merge; // the union's seams share points again
  merge->SetInputConnection(append->GetOutputPort());
  merge->SetTolerance(0.0);
  merge->Update();
  result = merge->GetOutput();
  return result;
}

vtkIdType CountTriangles(vtkPolyData* p)
{
  return p->GetNumberOfPolys();
}

// The repairs of real-world surfaces, each a VTK filter: points closer than `tolerance` (a
// fraction of the bounding box's diagonal) merged, the triangles that collapse dropped,
// duplicate triangles removed, holes filled, orientation made consistent and outward.
vtkSmartPointer<vtkPolyData> Repair(vtkPolyData* polygons, double tolerance, RepairCounts& counts)
{
  vtkNew<vtkTriangleFilter> split;
  split->SetInputData(polygons);
  split->PassLinesOff();
  split->PassVertsOff();
  split->Update();
  const vtkIdType pointsBefore = split->GetOutput()->GetNumberOfPoints();
  const vtkIdType trianglesBefore = CountTriangles(split->GetOutput());

  vtkNew<vtkStaticCleanPolyData> merge;
  merge->SetInputConnection(split->GetOutputPort());
  merge->ToleranceIsAbsoluteOff();
  merge->SetTolerance(tolerance);
  merge->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  vtkNew<vtkTriangleFilter> dropCollapsed; // collapsed triangles became lines or vertices
  dropCollapsed->SetInputConnection(merge->GetOutputPort());
  dropCollapsed->PassLinesOff();
  dropCollapsed->PassVertsOff();
  dropCollapsed->Update();
  counts.MergedPoints = pointsBefore - dropCollapsed->GetOutput()->GetNumberOfPoints();
  counts.Degenerate = trianglesBefore - CountTriangles(dropCollapsed->GetOutput());

  vtkNew<vtkRemoveDuplicatePolys> unique;
  unique->SetInputConnection(dropCollapsed->GetOutputPort());
  unique->Update();
  counts.Duplicates =
    CountTriangles(dropCollapsed->GetOutput()) - CountTriangles(unique->GetOutput());

  vtkNew<vtkFillHolesFilter> fill;
  fill->SetInputConnection(unique->GetOutputPort());
  double bounds[6];
  unique->GetOutput()->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  fill->SetHoleSize(10.0 * diagonal); // any hole
  vtkNew<vtkTriangleFilter> fillTriangles;
  fillTriangles->SetInputConnection(fill->GetOutputPort());
  fillTriangles->Update();
  counts.FilledTriangles =
    CountTriangles(fillTriangles->GetOutput()) - CountTriangles(unique->GetOutput());

  vtkNew<vtkPolyDataNormals> orient;
  orient->SetInputConnection(fillTriangles->GetOutputPort());
  orient->ConsistencyOn();
  orient->AutoOrientNormalsOn();
  orient->SplittingOff();
  orient->ComputePointNormalsOff();
  orient->ComputeCellNormalsOn(); // without any normals to compute the filter reorders nothing
  orient->Update();
  vtkPolyData* before = fillTriangles->GetOutput();
  vtkPolyData* after = orient->GetOutput();
  for (vtkIdType c = 0; c < std::min(before->GetNumberOfCells(), after->GetNumberOfCells()); ++c)
  {
    vtkIdType n0, n1;
    const vtkIdType *a, *b;
    before->GetCellPoints(c, n0, a);
    after->GetCellPoints(c, n1, b);
    counts.Flipped += n0 == 3 && n1 == 3 && !(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) &&
        !(a[0] == b[1] && a[1] == b[2] && a[2] == b[0]) &&
        !(a[0] == b[2] && a[1] == b[0] && a[2] == b[1])
      ? 1
      : 0;
  }
  vtkSmartPointer<vtkPolyData> repaired = vtkSmartPointer<vtkPolyData>::New();
  repaired->ShallowCopy(after);
  repaired->GetCellData()->RemoveArray("Normals");
  return UniteCrossingShells(repaired, counts.UnitedShells);
}
}

//------------------------------------------------------------------------------
vtkTetGenTetrahedralize::vtkTetGenTetrahedralize()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MeshSize");
}

//------------------------------------------------------------------------------
vtkTetGenTetrahedralize::~vtkTetGenTetrahedralize()
{
  this->SetSwitches(nullptr);
}

//------------------------------------------------------------------------------
int vtkTetGenTetrahedralize::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

//------------------------------------------------------------------------------
std::string vtkTetGenTetrahedralize::GetEffectiveSwitches(
  double enclosedVolume, bool severalRegions, bool sized) const
{
  std::string s = "z";
  const std::string raw = this->Switches ? this->Switches : "";
  if (!raw.empty())
  {
    if (raw.find('V') == std::string::npos && raw.find('Q') == std::string::npos)
    {
      s += 'Q';
    }
    s += raw;
  }
  else
  {
    char buffer[64];
    s += "pQ";
    if (this->RadiusEdgeRatio > 0.0)
    {
      std::snprintf(buffer, sizeof(buffer), "q%.9g", this->RadiusEdgeRatio);
      s += buffer;
      if (this->MinDihedralAngle > 0.0)
      {
        std::snprintf(buffer, sizeof(buffer), "/%.9g", this->MinDihedralAngle);
        s += buffer;
      }
    }
    double maxVolume = this->MaxVolume;
    if (maxVolume <= 0.0 && this->RelativeMaxVolume > 0.0)
    {
      maxVolume = this->RelativeMaxVolume * enclosedVolume;
    }
    if (maxVolume > 0.0)
    {
      // TetGen reads plain decimals only: no exponent.
      std::snprintf(buffer, sizeof(buffer), "a%.*f",
        std::max(0, 6 - static_cast<int>(std::floor(std::log10(maxVolume)))), maxVolume);
      s += buffer;
    }
    if (this->PreserveSurface)
    {
      s += 'Y';
    }
    if (sized)
    {
      s += 'm';
    }
    s += "O" + std::to_string(this->OptimizationLevel);
    if (this->MaxDihedralAngle > 0.0)
    {
      std::snprintf(buffer, sizeof(buffer), "o/%.9g", this->MaxDihedralAngle);
      s += buffer;
    }
  }
  if (severalRegions && s.find('A') == std::string::npos)
  {
    s += 'A';
  }
  return s;
}

//------------------------------------------------------------------------------
// What the steps of RequestData hand on to each other: the surface TetGen meshes, what the
// checks learned about it, and TetGen's mesh.
struct vtkTetGenTetrahedralize::MeshingState
{
  vtkSmartPointer<vtkPolyData> Polygons;  // the input's polygons, repaired when asked for
  RepairCounts Repairs;                   // what Repair changed
  vtkSmartPointer<vtkPolyData> Triangles; // merged and triangulated; its point data is passed on
  vtkIdType NumberOfPoints = 0;
  std::size_t NumberOfTriangles = 0;
  std::vector<double> Points;       // the triangles' points, 3 coordinates each
  std::vector<std::int64_t> Tris;   // 3 point ids per triangle
  vtkDataArray* MeshSize = nullptr; // the wanted edge length per point, when given
  fracture::SurfaceAnalysis Topology;
  std::vector<double> ShellVolume;
  double EnclosedVolume = 0.0;
  std::vector<double> Holes;   // a point inside each hole
  std::vector<double> Regions; // TetGen's region list: a point inside, the region, no bound
  fracture_vtk::TetGenResult Result;
};

//------------------------------------------------------------------------------
int vtkTetGenTetrahedralize::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  output->Initialize();
  // Distributed: the surface's pieces gathered and meshed on the first process (collective).
  const vtkSmartPointer<vtkDataSet> whole = fracture_vtk::GatherOnFirstProcess(input, outputVector);
  if (input && !whole)
  {
    return 1; // the first process meshes the whole surface
  }
  input = whole;
  if (!input || input->GetNumberOfPoints() == 0 || input->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The input is empty (no points or no cells). Give a closed surface, e.g. a "
                  "vtkPolyData of triangles read from an STL, OBJ, PLY or VTP file.");
    return 0;
  }

  // The surface TetGen meshes: its polygons (repaired when asked for) as checked triangles.
  MeshingState state;
  if (!this->ExtractPolygons(input, state))
  {
    return 0;
  }
  if (this->Repair)
  {
    state.Polygons = ::Repair(state.Polygons, this->RepairTolerance, state.Repairs);
  }
  this->Triangulate(state);
  if (!this->CheckMeshSize(state) || !this->CheckTopology(state) ||
    !this->FindHolesAndRegions(state))
  {
    return 0;
  }
  const bool severalRegions = state.Regions.size() > 5;
  const std::string switches =
    this->GetEffectiveSwitches(state.EnclosedVolume, severalRegions, state.MeshSize != nullptr);
  vtkDebugMacro("TetGen switches: " << switches);

  this->UpdateProgress(0.1);
  if (this->GetAbortExecute())
  {
    return 0;
  }

  // TetGen runs in a child process (FractureTetGenRunner.h); the filter needs linear tets.
  if (!this->Tetrahedralize(state, switches, severalRegions))
  {
    return 0;
  }
  this->UpdateProgress(0.9);
  if (this->GetAbortExecute())
  {
    return 0;
  }
  const fracture_vtk::TetGenResult& result = state.Result;
  const vtkIdType numberOfTets = static_cast<vtkIdType>(result.Tets.size() / 4);
  if (numberOfTets == 0 || result.Corners != 4)
  {
    vtkErrorMacro("TetGen produced " << numberOfTets << " tetrahedra with " << result.Corners
                                     << " corners (switches \"" << switches
                                     << "\"); the filter needs linear tetrahedra, so drop "
                                        "`o2` and keep `p`.");
    return 0;
  }

  this->BuildOutput(state, output);
  if (this->Repair)
  {
    this->AddRepairReport(state, output);
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
// 1. The surface as polygons only (lines and vertices are not part of a boundary).
bool vtkTetGenTetrahedralize::ExtractPolygons(vtkDataSet* input, MeshingState& state)
{
  vtkSmartPointer<vtkPolyData> surface = vtkPolyData::SafeDownCast(input);
  if (!surface)
  {
    vtkNew<vtkDataSetSurfaceFilter> extract;
    extract->SetInputData(input);
    extract->Update();
    surface = extract->GetOutput();
  }
  const vtkIdType numberOfPolygons = surface->GetNumberOfPolys() + surface->GetNumberOfStrips();
  if (numberOfPolygons == 0)
  {
    vtkErrorMacro("The input has no polygons (" << surface->GetNumberOfLines() << " lines, "
                                                << surface->GetNumberOfVerts()
                                                << " vertices): a volume can only be meshed "
                                                   "inside a closed surface of polygons.");
    return false;
  }
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double x[3];
    surface->GetPoint(i, x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      vtkErrorMacro("Point " << i << " of the surface has a NaN or infinite coordinate; "
                             << "fix or remove it before tetrahedralizing.");
      return false;
    }
  }
  vtkSmartPointer<vtkPolyData> polygons = vtkSmartPointer<vtkPolyData>::New();
  polygons->SetPoints(surface->GetPoints());
  polygons->SetPolys(surface->GetPolys());
  polygons->SetStrips(surface->GetStrips());
  polygons->GetPointData()->PassData(surface->GetPointData());
  state.Polygons = polygons;
  return true;
}

//------------------------------------------------------------------------------
// 2. Merge exactly coincident points (faces written separately, e.g. by vtkCubeSource)
// and split polygons into triangles; TetGen gets their points and ids as flat arrays.
void vtkTetGenTetrahedralize::Triangulate(MeshingState& state)
{
  vtkNew<vtkStaticCleanPolyData> clean;
  clean->SetInputData(state.Polygons);
  clean->SetTolerance(0.0);
  clean->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputConnection(clean->GetOutputPort());
  triangulate->PassLinesOff();
  triangulate->PassVertsOff();
  triangulate->Update();
  vtkPolyData* triangles = triangulate->GetOutput();
  state.Triangles = triangles;
  this->UpdateProgress(0.05);

  const vtkIdType numberOfPoints = triangles->GetNumberOfPoints();
  std::vector<double>& points = state.Points;
  points.resize(3 * numberOfPoints);
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    triangles->GetPoint(i, &points[3 * i]);
  }
  std::vector<std::int64_t>& tris = state.Tris;
  tris.reserve(3 * triangles->GetNumberOfPolys());
  {
    vtkIdType npts;
    const vtkIdType* pts;
    vtkCellArray* polys = triangles->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
    {
      tris.insert(tris.end(), pts, pts + 3);
    }
  }
  state.NumberOfPoints = numberOfPoints;
  state.NumberOfTriangles = tris.size() / 3;
}

//------------------------------------------------------------------------------
// The wanted edge length per surface point, when the surface has the array.
bool vtkTetGenTetrahedralize::CheckMeshSize(MeshingState& state)
{
  vtkDataArray* meshSize = this->GetInputArrayToProcess(0, state.Triangles);
  state.MeshSize = meshSize;
  if (meshSize)
  {
    if (meshSize->GetNumberOfComponents() != 1)
    {
      vtkErrorMacro("The mesh size array " << meshSize->GetName() << " has "
                                           << meshSize->GetNumberOfComponents()
                                           << " components; give one edge length per point.");
      return false;
    }
    for (vtkIdType i = 0; i < state.NumberOfPoints; ++i)
    {
      const double h = meshSize->GetComponent(i, 0);
      if (!(h > 0.0) || !std::isfinite(h))
      {
        vtkErrorMacro("The mesh size array " << meshSize->GetName() << " is " << h << " at point "
                                             << i
                                             << "; every edge length must be positive and "
                                                "finite.");
        return false;
      }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
// 3. Topology: closed, manifold shells.
bool vtkTetGenTetrahedralize::CheckTopology(MeshingState& state)
{
  const std::size_t numberOfTriangles = state.NumberOfTriangles;
  state.Topology = fracture::AnalyzeSurface(state.Tris.data(), numberOfTriangles);
  const fracture::SurfaceAnalysis& topology = state.Topology;
  if (numberOfTriangles == 0 || topology.BoundaryEdges > 0)
  {
    vtkErrorMacro("The surface is open: " << topology.BoundaryEdges
                                          << " edges belong to only one triangle. Turn on "
                                             "Repair (it merges near points and fills holes), "
                                             "or close the holes (e.g. vtkFillHolesFilter) "
                                             "first.");
    return false;
  }
  if (topology.NonManifoldEdges > 0)
  {
    vtkErrorMacro("The surface is not manifold: " << topology.NonManifoldEdges
                                                  << " edges are shared by three or more "
                                                     "triangles. Separate the shells that "
                                                     "touch along those edges.");
    return false;
  }
  state.ShellVolume =
    fracture::ShellVolumes(state.Points.data(), state.Tris.data(), numberOfTriangles, topology);
  double enclosedVolume = 0.0;
  for (double v : state.ShellVolume)
  {
    enclosedVolume += std::abs(v);
  }
  state.EnclosedVolume = enclosedVolume;
  return true;
}

//------------------------------------------------------------------------------
// 4. Several shells: the kernel's nesting depth decides between hole (odd) and region (even).
bool vtkTetGenTetrahedralize::FindHolesAndRegions(MeshingState& state)
{
  const fracture::SurfaceAnalysis& topology = state.Topology;
  const std::vector<double>& points = state.Points;
  const std::vector<std::int64_t>& tris = state.Tris;
  std::vector<double>& holes = state.Holes;
  std::vector<double>& regions = state.Regions;
  if (topology.NumberOfShells > 1)
  {
    const fracture::ShellNesting nesting =
      fracture::NestShells(points.data(), tris.data(), state.NumberOfTriangles, topology);
    if (nesting.EmptyShell >= 0)
    {
      vtkErrorMacro(
        "Shell " << nesting.EmptyShell << " of the surface encloses no volume; remove it.");
      return false;
    }
    int region = 0;
    for (int s = 0; s < topology.NumberOfShells; ++s)
    {
      const double* seed = &nesting.InteriorPoints[3 * s];
      if (nesting.Depth[s] % 2 == 1)
      {
        holes.insert(holes.end(), seed, seed + 3);
        state.EnclosedVolume -= 2.0 * std::abs(state.ShellVolume[s]);
      }
      else
      {
        regions.insert(regions.end(), seed, seed + 3);
        regions.push_back(region++);
        regions.push_back(-1.0); // no volume constraint of its own
      }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
// 5. TetGen. tetgenio frees its lists with delete[], so they are allocated with new[].
bool vtkTetGenTetrahedralize::Tetrahedralize(
  MeshingState& state, const std::string& switches, bool severalRegions)
{
  const vtkIdType numberOfPoints = state.NumberOfPoints;
  const std::size_t numberOfTriangles = state.NumberOfTriangles;
  const std::vector<double>& points = state.Points;
  const std::vector<double>& holes = state.Holes;
  const std::vector<double>& regions = state.Regions;
  vtkDataArray* meshSize = state.MeshSize;
  tetgenio in;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(numberOfPoints);
  in.pointlist = new REAL[points.size()];
  std::copy(points.begin(), points.end(), in.pointlist);
  in.numberoffacets = static_cast<int>(numberOfTriangles);
  in.facetlist = new tetgenio::facet[numberOfTriangles];
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    tetgenio::facet& f = in.facetlist[t];
    tetgenio::init(&f);
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(f.polygonlist);
    f.polygonlist->numberofvertices = 3;
    f.polygonlist->vertexlist = new int[3];
    for (int k = 0; k < 3; ++k)
    {
      f.polygonlist->vertexlist[k] = static_cast<int>(state.Tris[3 * t + k]);
    }
  }
  if (meshSize)
  {
    in.numberofpointmtrs = 1;
    in.pointmtrlist = new REAL[numberOfPoints];
    for (vtkIdType i = 0; i < numberOfPoints; ++i)
    {
      in.pointmtrlist[i] = meshSize->GetComponent(i, 0);
    }
  }
  if (!holes.empty())
  {
    in.numberofholes = static_cast<int>(holes.size() / 3);
    in.holelist = new REAL[holes.size()];
    std::copy(holes.begin(), holes.end(), in.holelist);
  }
  if (severalRegions)
  {
    in.numberofregions = static_cast<int>(regions.size() / 5);
    in.regionlist = new REAL[regions.size()];
    std::copy(regions.begin(), regions.end(), in.regionlist);
  }

  fracture_vtk::TetGenResult& result = state.Result;
  if (!fracture_vtk::RunTetGen(
        switches, in, result, [this]() { return this->GetAbortExecute() != 0; }))
  {
    if (this->GetAbortExecute())
    {
      return false;
    }
    if (result.Signal != 0)
    {
      vtkErrorMacro("TetGen crashed (signal " << result.Signal << ") with switches \"" << switches
                                              << "\"; clean or remesh the surface, or try "
                                                 "other switches.");
    }
    else
    {
      vtkErrorMacro("TetGen failed (code " << result.Code << ") with switches \"" << switches
                                           << "\": " << fracture_vtk::TetGenErrorText(result.Code)
                                           << ".");
    }
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
// 6. The output grid, every tet positive in VTK's order.
void vtkTetGenTetrahedralize::BuildOutput(const MeshingState& state, vtkUnstructuredGrid* output)
{
  const fracture_vtk::TetGenResult& result = state.Result;
  const vtkIdType numberOfTets = static_cast<vtkIdType>(result.Tets.size() / 4);
  const vtkIdType numberOfOutputPoints = static_cast<vtkIdType>(result.Points.size() / 3);
  const double* outXYZ = result.Points.data();
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataTypeToDouble();
  outPoints->SetNumberOfPoints(numberOfOutputPoints);
  std::copy(
    outXYZ, outXYZ + 3 * numberOfOutputPoints, static_cast<double*>(outPoints->GetVoidPointer(0)));
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(4 * numberOfTets);
  vtkIdType* conn = connectivity->GetPointer(0);
  for (vtkIdType c = 0; c < numberOfTets; ++c)
  {
    const int* v = result.Tets.data() + 4 * c;
    using Vec = Eigen::Vector3d;
    const Vec p0 = Vec::Map(outXYZ + 3 * v[0]);
    const double volume6 = (Vec::Map(outXYZ + 3 * v[1]) - p0)
                             .cross(Vec::Map(outXYZ + 3 * v[2]) - p0)
                             .dot(Vec::Map(outXYZ + 3 * v[3]) - p0);
    const bool flip = volume6 < 0.0;
    conn[4 * c + 0] = v[flip ? 1 : 0];
    conn[4 * c + 1] = v[flip ? 0 : 1];
    conn[4 * c + 2] = v[2];
    conn[4 * c + 3] = v[3];
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(4, connectivity);
  output->SetPoints(outPoints);
  output->SetCells(VTK_TETRA, cells);

  vtkNew<vtkIntArray> regionId;
  regionId->SetName("RegionId");
  regionId->SetNumberOfValues(numberOfTets);
  for (vtkIdType c = 0; c < numberOfTets; ++c)
  {
    regionId->SetValue(c, result.Regions.empty() ? 0 : result.Regions[c]);
  }
  output->GetCellData()->AddArray(regionId);

  // TetGen keeps the input points first and in order; added points get null values.
  vtkPointData* inPD = state.Triangles->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(inPD, numberOfOutputPoints);
  for (vtkIdType i = 0; i < numberOfOutputPoints; ++i)
  {
    if (i < state.NumberOfPoints)
    {
      outPD->CopyData(inPD, i, i);
    }
    else
    {
      outPD->NullData(i);
    }
  }
}

//------------------------------------------------------------------------------
// What the repair changed: a one-row table in field data, and one warning line.
void vtkTetGenTetrahedralize::AddRepairReport(
  const MeshingState& state, vtkUnstructuredGrid* output)
{
  const RepairCounts& repairs = state.Repairs;
  const vtkIdType changed[6] = { repairs.MergedPoints, repairs.Degenerate, repairs.Duplicates,
    repairs.FilledTriangles, repairs.Flipped, repairs.UnitedShells };
  const char* names[6] = { "MergedPoints", "DegenerateTriangles", "DuplicateTriangles",
    "HoleTriangles", "FlippedTriangles", "UnitedShells" };
  vtkNew<vtkIdTypeArray> report;
  report->SetName("RepairReport");
  report->SetNumberOfComponents(6);
  for (int k = 0; k < 6; ++k)
  {
    report->SetComponentName(k, names[k]);
  }
  report->InsertNextTypedTuple(changed);
  output->GetFieldData()->AddArray(report);
  if (std::any_of(changed, changed + 6, [](vtkIdType n) { return n > 0; }))
  {
    vtkWarningMacro("Repair merged "
      << repairs.MergedPoints << " points, dropped " << repairs.Degenerate << " degenerate and "
      << repairs.Duplicates
      << " duplicate triangles, filled "
         "holes with "
      << repairs.FilledTriangles << " triangles, flipped " << repairs.Flipped << " and united "
      << repairs.UnitedShells << " pairs of crossing shells (field data RepairReport).");
  }
}

//------------------------------------------------------------------------------
void vtkTetGenTetrahedralize::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RadiusEdgeRatio: " << this->RadiusEdgeRatio << "\n";
  os << indent << "MinDihedralAngle: " << this->MinDihedralAngle << "\n";
  os << indent << "OptimizationLevel: " << this->OptimizationLevel << "\n";
  os << indent << "MaxDihedralAngle: " << this->MaxDihedralAngle << "\n";
  os << indent << "MaxVolume: " << this->MaxVolume << "\n";
  os << indent << "RelativeMaxVolume: " << this->RelativeMaxVolume << "\n";
  os << indent << "PreserveSurface: " << this->PreserveSurface << "\n";
  os << indent << "Repair: " << this->Repair << " (tolerance " << this->RepairTolerance << ")\n";
  os << indent << "Switches: " << (this->Switches ? this->Switches : "(none)") << "\n";
}
