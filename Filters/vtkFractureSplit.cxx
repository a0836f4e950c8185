#include "vtkFractureSplit.h"

#include "FractureCrackSurface.h"
#include "FractureDistributed.h"
#include "FractureMeshAccess.h"
#include "FractureSplit.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkFractureSplit);

namespace
{
using fracture::FractureSplit;
using Id = FractureSplit::Id;

// Extend `array` (one tuple per input point) to every output point: copies copy, edge
// points interpolate with the edge parameter. Origins refer to earlier points only.
vtkSmartPointer<vtkAbstractArray> ExtendPointArray(
  vtkAbstractArray* array, const FractureSplit& mesh)
{
  vtkSmartPointer<vtkAbstractArray> out;
  out.TakeReference(array->NewInstance());
  out->SetName(array->GetName());
  out->SetNumberOfComponents(array->GetNumberOfComponents());
  out->SetNumberOfTuples(mesh.GetNumberOfPoints());
  for (Id p = 0; p < mesh.GetNumberOfOriginalPoints(); ++p)
  {
    out->SetTuple(p, p, array);
  }
  const std::vector<FractureSplit::PointOrigin>& origins = mesh.GetOrigins();
  for (Id p = mesh.GetNumberOfOriginalPoints(); p < mesh.GetNumberOfPoints(); ++p)
  {
    const FractureSplit::PointOrigin& o = origins[p];
    if (o.B < 0)
    {
      out->SetTuple(p, o.A, out);
    }
    else
    {
      out->InterpolateTuple(p, o.A, out, o.B, out, o.T);
    }
  }
  return out;
}

vtkDataArray* PointVectors(vtkPointData* pd, const char* name)
{
  vtkDataArray* a = pd->GetArray(name);
  return a && a->GetNumberOfComponents() == 3 ? a : nullptr;
}

// Material positions X (ReferencePosition, else the points) and world positions x = X + u
// (Displacement, else the points), 3 per point.
void Positions(vtkUnstructuredGrid* input, vtkDataArray* reference, vtkDataArray* displacement,
  std::vector<double>& material, std::vector<double>& world)
{
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  material.resize(3 * numberOfPoints);
  world.resize(3 * numberOfPoints);
  for (vtkIdType p = 0; p < numberOfPoints; ++p)
  {
    double point[3];
    input->GetPoint(p, point);
    double* X = &material[3 * p];
    double* x = &world[3 * p];
    if (reference)
    {
      reference->GetTuple(p, X);
    }
    else
    {
      std::copy(point, point + 3, X);
    }
    if (displacement)
    {
      const double* u = displacement->GetTuple3(p);
      x[0] = X[0] + u[0];
      x[1] = X[1] + u[1];
      x[2] = X[2] + u[2];
    }
    else
    {
      std::copy(point, point + 3, x);
    }
  }
}

// The candidates, largest margin first; those with a zero or NaN normal or a NaN margin are
// left out and counted in `unusable`.
std::vector<Id> OrderCandidates(vtkDataArray* candidate, vtkDataArray* normal, vtkDataArray* margin,
  vtkIdType numberOfPoints, vtkIdType& unusable)
{
  struct Candidate
  {
    double Margin;
    Id Node;
  };
  std::vector<Candidate> order;
  unusable = 0;
  for (vtkIdType p = 0; p < numberOfPoints; ++p)
  {
    if (candidate->GetComponent(p, 0) == 0.0)
    {
      continue;
    }
    const double* n = normal->GetTuple3(p);
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double m = margin->GetComponent(p, 0);
    if (!(length > 0.0) || !std::isfinite(length) || std::isnan(m))
    {
      ++unusable;
      continue;
    }
    order.push_back({ m, p });
  }
  std::stable_sort(order.begin(), order.end(),
    [](const Candidate& a, const Candidate& b) { return a.Margin > b.Margin; });
  std::vector<Id> nodes(order.size());
  std::transform(
    order.begin(), order.end(), nodes.begin(), [](const Candidate& c) { return c.Node; });
  return nodes;
}

// Splits the first `count` candidates in order, each on the mesh as the splits before it left
// it, with progress; false when aborted. isolated: candidates that belong to no tet.
bool SplitInOrder(vtkAlgorithm* self, FractureSplit& mesh, const std::vector<Id>& order,
  std::size_t count, vtkDataArray* normal, const fracture::SplitOptions& options, vtkIdType& splits,
  vtkIdType& isolated)
{
  for (std::size_t i = 0; i < count; ++i)
  {
    if (i % 64 == 0)
    {
      self->UpdateProgress(0.8 * i / std::max<std::size_t>(1, count));
      if (self->GetAbortExecute())
      {
        return false;
      }
    }
    const Id node = order[i];
    if (mesh.GetPointTets(node).empty())
    {
      ++isolated;
      continue;
    }
    const double* n = normal->GetTuple3(node);
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double unit[3] = { n[0] / length, n[1] / length, n[2] / length };
    splits += mesh.Split(node, unit, options) ? 1 : 0;
  }
  return true;
}

// Output 0 from the split mesh: points and point data extended, tets with their parents'
// cell data, ReferencePosition when the input had none, FragmentId. Returns the fragments.
Id WriteMesh(const FractureSplit& mesh, vtkUnstructuredGrid* input, bool hadReference,
  vtkPoints* points, vtkUnstructuredGrid* output)
{
  const Id outPoints = mesh.GetNumberOfPoints(), outTets = mesh.GetNumberOfTets();
  points->SetData(
    vtkDataArray::SafeDownCast(ExtendPointArray(input->GetPoints()->GetData(), mesh)));
  output->SetPoints(points);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(4 * outTets);
  std::copy(mesh.GetTets().begin(), mesh.GetTets().end(), connectivity->GetPointer(0));
  vtkNew<vtkCellArray> cells;
  cells->SetData(4, connectivity);
  output->SetCells(VTK_TETRA, cells);
  vtkPointData* inPD = input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  for (int a = 0; a < inPD->GetNumberOfArrays(); ++a)
  {
    outPD->AddArray(ExtendPointArray(inPD->GetAbstractArray(a), mesh));
  }
  if (!hadReference)
  {
    vtkNew<vtkDoubleArray> X;
    X->SetName("ReferencePosition");
    X->SetNumberOfComponents(3);
    X->SetNumberOfTuples(outPoints);
    std::copy(mesh.GetMaterialPoints().begin(), mesh.GetMaterialPoints().end(), X->GetPointer(0));
    outPD->AddArray(X);
  }
  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = output->GetCellData();
  const std::vector<Id>& parents = mesh.GetParents();
  for (int a = 0; a < inCD->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* in = inCD->GetAbstractArray(a);
    if (in->GetName() && std::string(in->GetName()) == "FragmentId")
    {
      continue;
    }
    vtkSmartPointer<vtkAbstractArray> out;
    out.TakeReference(in->NewInstance());
    out->SetName(in->GetName());
    out->SetNumberOfComponents(in->GetNumberOfComponents());
    out->SetNumberOfTuples(outTets);
    for (Id t = 0; t < outTets; ++t)
    {
      out->SetTuple(t, parents[t], in);
    }
    outCD->AddArray(out);
  }
  std::vector<Id> fragmentOfTet;
  const Id fragments = mesh.ComputeFragments(fragmentOfTet);
  vtkNew<vtkIdTypeArray> fragment;
  fragment->SetName("FragmentId");
  fragment->SetNumberOfValues(outTets);
  std::copy(fragmentOfTet.begin(), fragmentOfTet.end(), fragment->GetPointer(0));
  outCD->AddArray(fragment);
  return fragments;
}
}

//------------------------------------------------------------------------------
vtkFractureSplit::vtkFractureSplit()
{
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkPolyData* vtkFractureSplit::GetCrackSurface()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

//------------------------------------------------------------------------------
int vtkFractureSplit::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

//------------------------------------------------------------------------------
int vtkFractureSplit::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkFractureSplit::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* cracks = vtkPolyData::GetData(outputVector, 1);
  this->NumberOfSplits = 0;
  this->NumberOfFragments = 0;
  // The remesher works on the whole mesh: distributed data must be in one piece (an empty
  // piece of such a run gives an empty output).
  switch (fracture_vtk::CheckWholeTetMesh(this, input, outputVector, "splitting",
    "The input has no cells: give a tetrahedral mesh with fracture candidates (e.g. "
    "vtkFractureCriterion's output)."))
  {
    case fracture_vtk::WholeTetMesh::Refused:
      return 0;
    case fracture_vtk::WholeTetMesh::Elsewhere:
      return 1;
    case fracture_vtk::WholeTetMesh::Here:
      break;
  }
  vtkPointData* inPD = input->GetPointData();
  vtkDataArray* candidate = inPD->GetArray("FractureCandidate");
  vtkDataArray* normal = PointVectors(inPD, "FractureNormal");
  vtkDataArray* margin = inPD->GetArray("FractureMargin");
  if (!candidate || !normal || !margin)
  {
    vtkErrorMacro("The input lacks the point array"
      << (!candidate ? " FractureCandidate" : "")
      << (!normal ? " FractureNormal (3 components)" : "") << (!margin ? " FractureMargin" : "")
      << "; run vtkFractureCriterion first, or add them (candidate flag, unit plane normal, "
         "margin that orders the splits).");
    return 0;
  }

  std::vector<double> material, world;
  vtkDataArray* reference = PointVectors(inPD, "ReferencePosition");
  Positions(input, reference, PointVectors(inPD, "Displacement"), material, world);
  vtkIdType unusable = 0;
  const std::vector<Id> order =
    OrderCandidates(candidate, normal, margin, input->GetNumberOfPoints(), unusable);
  if (unusable > 0)
  {
    vtkWarningMacro(<< unusable << " candidates have a zero or NaN FractureNormal or a NaN "
                    << "FractureMargin; they were skipped.");
  }

  FractureSplit mesh(material, world, fracture_vtk::TetConnectivity(input));
  fracture::SplitOptions options;
  options.SnapDistance = this->SnapDistance;
  options.SnapAngle = this->SnapAngle;
  options.MinimumQuality = this->MinimumQuality;
  options.MinimumSize = this->MinimumSize;
  options.MaximumSnapDistance = std::max(this->MaximumSnapDistance, this->SnapDistance);
  options.RefuseScore = this->RefuseScore;
  vtkIdType isolated = 0;
  const std::size_t count =
    std::min<std::size_t>(order.size(), static_cast<std::size_t>(this->MaxSplits));
  if (!SplitInOrder(this, mesh, order, count, normal, options, this->NumberOfSplits, isolated))
  {
    return 0;
  }
  if (isolated > 0)
  {
    vtkWarningMacro(<< isolated << " candidates belong to no tet; they were skipped.");
  }

  vtkNew<vtkPoints> points;
  this->NumberOfFragments = WriteMesh(mesh, input, reference != nullptr, points, output);
  this->UpdateProgress(0.9);

  // Output 1: crack faces, numbered by connected sheet, opened at the input's time.
  vtkInformation* dataInfo = input->GetInformation();
  const double time = dataInfo->Has(vtkDataObject::DATA_TIME_STEP())
    ? dataInfo->Get(vtkDataObject::DATA_TIME_STEP())
    : 0.0;
  fracture_vtk::BuildCrackSurface(
    mesh, points, [time](const Id*) { return time; }, cracks);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkFractureSplit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SnapDistance: " << this->SnapDistance << "\n";
  os << indent << "SnapAngle: " << this->SnapAngle << "\n";
  os << indent << "MinimumQuality: " << this->MinimumQuality << "\n";
  os << indent << "MinimumSize: " << this->MinimumSize << "\n";
  os << indent << "MaximumSnapDistance: " << this->MaximumSnapDistance << "\n";
  os << indent << "RefuseScore: " << this->RefuseScore << "\n";
  os << indent << "MaxSplits: " << this->MaxSplits << "\n";
  os << indent << "NumberOfSplits: " << this->NumberOfSplits << "\n";
  os << indent << "NumberOfFragments: " << this->NumberOfFragments << "\n";
}
