#include "vtkFractureCriterion.h"

#include "FractureCriterion.h"
#include "FractureDistributed.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkFractureCriterion);

namespace
{
const double NaN = std::numeric_limits<double>::quiet_NaN();

vtkSmartPointer<vtkDoubleArray> NewDoubles(const char* name, int components, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(n);
  return a;
}

vtkSmartPointer<vtkUnsignedCharArray> NewFlags(const char* name, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkUnsignedCharArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(n);
  return a;
}

// Calls visit(cell, npts, pts) for every cell; straight from the connectivity of an
// unstructured grid, through the dataset's virtual interface otherwise.
template <typename Visit>
void ForEachCell(vtkDataSet* data, Visit&& visit)
{
  vtkIdType npts;
  const vtkIdType* pts;
  if (vtkUnstructuredGrid* grid = vtkUnstructuredGrid::SafeDownCast(data))
  {
    vtkCellArray* cells = grid->GetCells();
    vtkNew<vtkIdList> scratch;
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
    {
      cells->GetCellAtId(c, npts, pts, scratch);
      visit(c, npts, pts);
    }
    return;
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c)
  {
    data->GetCellPoints(c, npts, pts, ids);
    visit(c, npts, pts);
  }
}

// The tensor as 6 doubles per entity in VTK's order, symmetric component k from input
// component order[k]: the array's own memory when it already is that, else a copy.
std::vector<double> SymmetricTensors(vtkDataArray* a, const int order[6], const double*& data)
{
  std::vector<double> copy;
  vtkDoubleArray* d = vtkDoubleArray::FastDownCast(a);
  const bool full = a->GetNumberOfComponents() == 9;
  const bool inOrder = std::is_sorted(order, order + 6);
  if (d && !full && inOrder)
  {
    data = d->GetPointer(0);
    return copy;
  }
  const vtkIdType n = a->GetNumberOfTuples();
  copy.resize(6 * n);
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      double t[9];
      for (vtkIdType i = begin; i < end; ++i)
      {
        a->GetTuple(i, t);
        if (full)
        {
          fracture::SymmetricPart(t, &copy[6 * i]);
        }
        else
        {
          for (int k = 0; k < 6; ++k)
          {
            copy[6 * i + k] = t[order[k]];
          }
        }
      }
    });
  data = copy.data();
  return copy;
}

const char* LayoutText(int layout)
{
  static const char* const text[3] = { "VTK (XX YY ZZ XY YZ XZ)",
    "Abaqus (S11 S22 S33 S12 S13 S23)", "Voigt (XX YY ZZ YZ XZ XY)" };
  return text[layout];
}
}

//------------------------------------------------------------------------------
vtkFractureCriterion::vtkFractureCriterion()
{
  // The default selection; when the input has no such point array the filter falls back to
  // CauchyStress (RequestData). ParaView's proxy has the same default.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "SeparationTensor");
}

//------------------------------------------------------------------------------
int vtkFractureCriterion::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  fracture_vtk::RequestOneMoreGhostLevel(inputVector, outputVector);
  return 1;
}

namespace
{
// The criterion's results on every point or cell.
struct Tags
{
  vtkSmartPointer<vtkDoubleArray> Margin, Normal;
  vtkSmartPointer<vtkUnsignedCharArray> Fails;
  vtkIdType NaNs = 0;
};

// Thresholds from the cell `Toughness` (a node takes its cells' minimum); none without it.
// Returns the number of cells whose toughness is not positive (then nothing is filled).
vtkIdType ToughnessThresholds(
  vtkDataSet* input, bool onCells, double fixed, std::vector<double>& threshold)
{
  vtkDataArray* toughness = input->GetCellData()->GetArray("Toughness");
  if (!toughness)
  {
    return 0;
  }
  const vtkIdType cells = input->GetNumberOfCells();
  vtkIdType bad = 0;
  for (vtkIdType c = 0; c < cells; ++c)
  {
    bad += toughness->GetComponent(c, 0) > 0.0 ? 0 : 1;
  }
  if (bad)
  {
    return bad;
  }
  if (onCells)
  {
    threshold.resize(cells);
    for (vtkIdType c = 0; c < cells; ++c)
    {
      threshold[c] = toughness->GetComponent(c, 0);
    }
    return 0;
  }
  const vtkIdType points = input->GetNumberOfPoints();
  threshold.assign(points, fixed);
  std::vector<bool> seen(points, false);
  ForEachCell(input,
    [&](vtkIdType c, vtkIdType npts, const vtkIdType* pts)
    {
      const double t = toughness->GetComponent(c, 0);
      for (vtkIdType k = 0; k < npts; ++k)
      {
        threshold[pts[k]] = seen[pts[k]] ? std::min(threshold[pts[k]], t) : t;
        seen[pts[k]] = true;
      }
    });
  return 0;
}

// The criterion on n symmetric tensors (6 each, VTK's order): its value less the fixed
// threshold or each entity's own is the margin; NaN tensors are counted, never tagged.
Tags Evaluate(const double* tensors, vtkIdType n, const fracture::CriterionParameters& parameters,
  double fixedThreshold, const std::vector<double>& threshold, bool onCells)
{
  Tags tags;
  tags.Margin = NewDoubles("FractureMargin", 1, n);
  tags.Normal = NewDoubles("FractureNormal", 3, n);
  tags.Fails = NewFlags(onCells ? "CellFails" : "FractureCandidate", n);
  double* m = tags.Margin->GetPointer(0);
  double* nrm = tags.Normal->GetPointer(0);
  unsigned char* f = tags.Fails->GetPointer(0);
  vtkSMPThreadLocal<vtkIdType> nanCount(0);
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkIdType& nans = nanCount.Local();
      fracture::EvaluateCriteria(
        tensors + 6 * begin, end - begin, parameters, m + begin, nrm + 3 * begin);
      for (vtkIdType i = begin; i < end; ++i)
      {
        nans += std::isnan(m[i]) ? 1 : 0;
        m[i] -= threshold.empty() ? fixedThreshold : threshold[i]; // the value, then the margin
        f[i] = m[i] > 0.0 ? 1 : 0;                                 // false for NaN
      }
    });
  for (vtkIdType c : nanCount)
  {
    tags.NaNs += c;
  }
  return tags;
}

// The node's worst cell decides (on every piece of distributed data: margin and normal
// together). False when another piece failed.
bool WorstCellsToPoints(
  vtkDataSet* input, const Tags& cells, fracture_vtk::SharedPoints& shared, vtkPointData* outPD)
{
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  const double* m = cells.Margin->GetPointer(0);
  const double* nrm = cells.Normal->GetPointer(0);
  auto pointMargin = NewDoubles("FractureMargin", 1, numberOfPoints);
  auto pointNormal = NewDoubles("FractureNormal", 3, numberOfPoints);
  auto candidate = NewFlags("FractureCandidate", numberOfPoints);
  pointMargin->FillValue(NaN);
  pointNormal->FillValue(0.0);
  double* pm = pointMargin->GetPointer(0);
  double* pn = pointNormal->GetPointer(0);
  ForEachCell(input,
    [&](vtkIdType c, vtkIdType npts, const vtkIdType* pts)
    {
      if (std::isnan(m[c]))
      {
        return;
      }
      for (vtkIdType k = 0; k < npts; ++k)
      {
        const vtkIdType p = pts[k];
        if (!(pm[p] >= m[c]))
        {
          pm[p] = m[c];
          std::copy(nrm + 3 * c, nrm + 3 * c + 3, pn + 3 * p);
        }
      }
    });
  if (shared.IsActive())
  {
    if (!shared.AllSucceeded(true))
    {
      return false;
    }
    shared.Max(1);
    std::vector<double> entry(4 * numberOfPoints);
    for (vtkIdType p = 0; p < numberOfPoints; ++p)
    {
      entry[4 * p] = pm[p];
      std::copy(pn + 3 * p, pn + 3 * p + 3, &entry[4 * p + 1]);
    }
    shared.Combine(entry.data(), 4, true);
    for (vtkIdType p = 0; p < numberOfPoints; ++p)
    {
      pm[p] = entry[4 * p];
      std::copy(&entry[4 * p + 1], &entry[4 * p + 4], pn + 3 * p);
    }
  }
  unsigned char* pc = candidate->GetPointer(0);
  for (vtkIdType p = 0; p < numberOfPoints; ++p)
  {
    pc[p] = pm[p] > 0.0 ? 1 : 0;
  }
  outPD->AddArray(pointMargin);
  outPD->AddArray(pointNormal);
  outPD->AddArray(candidate);
  return true;
}
}

//------------------------------------------------------------------------------
int vtkFractureCriterion::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkDataSet* output = vtkDataSet::GetData(outputVector);
  this->NumberOfCandidates = 0;
  this->WorstMargin = NaN;
  // One piece of distributed data: a node takes the worst of its cells on every piece
  // (collective calls, the same on every piece; see FractureDistributed.h). Whether the
  // tensor is on cells is decided alike on every piece, from the selection and the arrays.
  fracture_vtk::SharedPoints shared(input, outputVector);
  if (input && input->GetNumberOfPoints() == 0 && fracture_vtk::NumberOfPieces(outputVector) > 1)
  {
    output->ShallowCopy(input); // an empty piece of distributed data
    if (shared.AllSucceeded(true) && shared.Max(0))
    {
      shared.Combine(nullptr, 4, true); // the other pieces' cell tensor
    }
    return 1;
  }
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("The input is empty: give a dataset with a stress or separation tensor.");
    return 0;
  }

  // 1. The tensor, the parameters and the thresholds.
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* tensor = this->SelectTensor(input, association);
  if (!tensor)
  {
    return 0;
  }
  if (!(this->Threshold > 0.0) ||
    (this->Criterion == MOHR_COULOMB && !(this->CompressiveStrength > 0.0)))
  {
    vtkErrorMacro("The threshold (" << this->Threshold << ") and, for Mohr-Coulomb, the "
                                    << "compressive strength (" << this->CompressiveStrength
                                    << ") must be positive.");
    return 0;
  }
  const bool onCells = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  const vtkIdType n = onCells ? input->GetNumberOfCells() : input->GetNumberOfPoints();
  std::vector<double> threshold;
  if (const vtkIdType bad = ToughnessThresholds(input, onCells, this->Threshold, threshold))
  {
    vtkErrorMacro(<< bad << " cells have a `Toughness` that is not positive.");
    return 0;
  }

  // 2. Evaluate every entity, its components in the order their names give, else the
  // layout property's (said in a warning).
  int order[6];
  this->ComponentOrder(tensor, order);
  const double* tensors = nullptr;
  const std::vector<double> copy = SymmetricTensors(tensor, order, tensors);
  fracture::CriterionParameters parameters;
  parameters.Kind = static_cast<fracture::Criterion>(this->Criterion);
  parameters.TensileToCompressive = this->Threshold / this->CompressiveStrength;
  const Tags tags = Evaluate(tensors, n, parameters, this->Threshold, threshold, onCells);

  // 3. The tags on the output; a cell tensor's also on the points.
  output->ShallowCopy(input);
  vtkPointData* outPD = output->GetPointData();
  vtkDataSetAttributes* own = onCells ? static_cast<vtkDataSetAttributes*>(output->GetCellData())
                                      : static_cast<vtkDataSetAttributes*>(outPD);
  own->AddArray(tags.Margin);
  own->AddArray(tags.Normal);
  own->AddArray(tags.Fails);
  if (onCells && !WorstCellsToPoints(input, tags, shared, outPD))
  {
    vtkErrorMacro("Another piece of the distributed data failed (see its errors).");
    return 0;
  }
  // A point tensor is complete at shared points already (vtkElasticStress sums across
  // pieces); the pieces only agree that no cell tensor is combined.
  if (!onCells && shared.IsActive() && shared.AllSucceeded(true) && shared.Max(0))
  {
    vtkErrorMacro("Other pieces of the distributed data evaluate a cell tensor, this one a "
                  "point tensor: select the same array on every piece.");
    std::vector<double> unused(4 * input->GetNumberOfPoints(), NaN);
    shared.Combine(unused.data(), 4, true);
    return 0;
  }
  shared.MarkDuplicates(output);

  // 4. Summary in field data, of the points this piece owns.
  this->Summarize(output);
  if (tags.NaNs > 0)
  {
    vtkWarningMacro(<< tags.NaNs << (onCells ? " cells" : " points") << " have NaN in the tensor `"
                    << (tensor->GetName() ? tensor->GetName() : "")
                    << "`; they are not tagged (FractureMargin NaN).");
  }
  return 1;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkFractureCriterion::SelectTensor(vtkDataSet* input, int& association)
{
  // The selected array, or the first of the usual names.
  vtkDataArray* tensor = nullptr;
  vtkInformation* selection = this->GetInputArrayInformation(0);
  const bool byDefault = !selection || !selection->Has(vtkDataObject::FIELD_NAME()) ||
    (std::strcmp(selection->Get(vtkDataObject::FIELD_NAME()), "SeparationTensor") == 0 &&
      selection->Get(vtkDataObject::FIELD_ASSOCIATION()) ==
        vtkDataObject::FIELD_ASSOCIATION_POINTS);
  if (!byDefault)
  {
    tensor = this->GetInputArrayToProcess(0, input, association);
    if (!tensor)
    {
      vtkErrorMacro("The selected tensor array `" << selection->Get(vtkDataObject::FIELD_NAME())
                                                  << "` is not in the input.");
      return nullptr;
    }
  }
  else if ((tensor = input->GetPointData()->GetArray("SeparationTensor")))
  {
    association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  }
  else if ((tensor = input->GetCellData()->GetArray("CauchyStress")))
  {
    association = vtkDataObject::FIELD_ASSOCIATION_CELLS;
  }
  else if ((tensor = input->GetPointData()->GetArray("CauchyStress")))
  {
    association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  }
  else
  {
    vtkErrorMacro("No tensor to evaluate: the input has no point `SeparationTensor` and no "
                  "`CauchyStress`. Select a 6- or 9-component point or cell stress array "
                  "(SetInputArrayToProcess), or run vtkElasticStress first.");
    return nullptr;
  }
  const int components = tensor->GetNumberOfComponents();
  if (components != 6 && components != 9)
  {
    vtkErrorMacro("The tensor array `" << (tensor->GetName() ? tensor->GetName() : "") << "` has "
                                       << components
                                       << " components; a symmetric tensor needs 6 (XX YY ZZ "
                                          "XY YZ XZ) or 9 (row-major).");
    return nullptr;
  }
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS &&
    association != vtkDataObject::FIELD_ASSOCIATION_CELLS)
  {
    vtkErrorMacro("The tensor must be a point or a cell array.");
    return nullptr;
  }
  return tensor;
}

//------------------------------------------------------------------------------
void vtkFractureCriterion::ComponentOrder(vtkDataArray* tensor, int order[6])
{
  fracture::SymmetricTensorOrder(static_cast<fracture::TensorLayout>(this->TensorLayout), order);
  if (tensor->GetNumberOfComponents() != 6)
  {
    return;
  }
  const char* names[6];
  for (int k = 0; k < 6; ++k)
  {
    names[k] = tensor->GetComponentName(k);
  }
  if (!fracture::SymmetricTensorOrderFromNames(names, order))
  {
    vtkWarningMacro("The tensor array `" << (tensor->GetName() ? tensor->GetName() : "")
                                         << "` does not name its components as axis pairs; "
                                            "it is read in the "
                                         << LayoutText(this->TensorLayout)
                                         << " layout. Set TensorLayout (VTK, Abaqus, Voigt) "
                                            "if the solver wrote another order.");
  }
}

//------------------------------------------------------------------------------
void vtkFractureCriterion::Summarize(vtkDataSet* output)
{
  vtkPointData* outPD = output->GetPointData();
  const double* pointMargins =
    vtkDoubleArray::SafeDownCast(outPD->GetArray("FractureMargin"))->GetPointer(0);
  const unsigned char* candidates =
    vtkUnsignedCharArray::SafeDownCast(outPD->GetArray("FractureCandidate"))->GetPointer(0);
  vtkUnsignedCharArray* ghostPoints = output->GetPointGhostArray();
  const unsigned char* ghost = ghostPoints ? ghostPoints->GetPointer(0) : nullptr;
  for (vtkIdType p = 0; p < output->GetNumberOfPoints(); ++p)
  {
    if (ghost && (ghost[p] & vtkDataSetAttributes::DUPLICATEPOINT))
    {
      continue;
    }
    this->NumberOfCandidates += candidates[p];
    const double pm = pointMargins[p];
    if (!std::isnan(pm) && !(this->WorstMargin >= pm))
    {
      this->WorstMargin = pm;
    }
  }
  vtkNew<vtkIdTypeArray> count;
  count->SetName("NumberOfFractureCandidates");
  count->InsertNextValue(this->NumberOfCandidates);
  vtkNew<vtkDoubleArray> worst;
  worst->SetName("WorstFractureMargin");
  worst->InsertNextValue(this->WorstMargin);
  output->GetFieldData()->AddArray(count);
  output->GetFieldData()->AddArray(worst);
}

//------------------------------------------------------------------------------
void vtkFractureCriterion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Criterion: " << this->Criterion << "\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "CompressiveStrength: " << this->CompressiveStrength << "\n";
  os << indent << "TensorLayout: " << LayoutText(this->TensorLayout) << "\n";
  os << indent << "NumberOfCandidates: " << this->NumberOfCandidates << "\n";
  os << indent << "WorstMargin: " << this->WorstMargin << "\n";
}
