#include "vtkFractureCriterion.h"

#include "FractureCriteria.h"
#include "FractureDistributed.h"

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
#include "vtkCellArray.h"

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
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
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
  static const char* const text[3] = { "VTK (XX YY ZZ XY YZ XZ)", "Abaqus (S11 S22 S33 S12 S13 S23)",
    "Voigt (XX YY ZZ YZ XZ XY)" };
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

  // 1. The tensor: the selected array, or the first of the usual names.
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* tensor = nullptr;
  vtkInformation* selection = this->GetInputArrayInformation(0);
  const bool byDefault = !selection || !selection->Has(vtkDataObject::FIELD_NAME()) ||
    (std::strcmp(selection->Get(vtkDataObject::FIELD_NAME()), "SeparationTensor") == 0 &&
      selection->Get(vtkDataObject::FIELD_ASSOCIATION()) == vtkDataObject::FIELD_ASSOCIATION_POINTS);
  if (!byDefault)
  {
    tensor = this->GetInputArrayToProcess(0, input, association);
    if (!tensor)
    {
      vtkErrorMacro("The selected tensor array `" << selection->Get(vtkDataObject::FIELD_NAME())
                                                  << "` is not in the input.");
      return 0;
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
    return 0;
  }
  const int components = tensor->GetNumberOfComponents();
  if (components != 6 && components != 9)
  {
    vtkErrorMacro("The tensor array `" << (tensor->GetName() ? tensor->GetName() : "")
                                       << "` has " << components
                                       << " components; a symmetric tensor needs 6 (XX YY ZZ "
                                          "XY YZ XZ) or 9 (row-major).");
    return 0;
  }
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS &&
    association != vtkDataObject::FIELD_ASSOCIATION_CELLS)
  {
    vtkErrorMacro("The tensor must be a point or a cell array.");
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
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  const vtkIdType numberOfCells = input->GetNumberOfCells();
  const vtkIdType n = onCells ? numberOfCells : numberOfPoints;

  // 2. Thresholds: the parameter, or the cell `Toughness` (a node takes its cells' minimum).
  vtkDataArray* toughness = input->GetCellData()->GetArray("Toughness");
  std::vector<double> threshold;
  if (toughness)
  {
    vtkIdType bad = 0;
    for (vtkIdType c = 0; c < numberOfCells; ++c)
    {
      bad += toughness->GetComponent(c, 0) > 0.0 ? 0 : 1;
    }
    if (bad)
    {
      vtkErrorMacro(<< bad << " cells have a `Toughness` that is not positive.");
      return 0;
    }
    if (onCells)
    {
      threshold.resize(n);
      for (vtkIdType c = 0; c < n; ++c)
      {
        threshold[c] = toughness->GetComponent(c, 0);
      }
    }
    else
    {
      threshold.assign(n, this->Threshold);
      std::vector<bool> seen(n, false);
      ForEachCell(input, [&](vtkIdType c, vtkIdType npts, const vtkIdType* pts) {
        const double t = toughness->GetComponent(c, 0);
        for (vtkIdType k = 0; k < npts; ++k)
        {
          threshold[pts[k]] = seen[pts[k]] ? std::min(threshold[pts[k]], t) : t;
          seen[pts[k]] = true;
        }
      });
    }
  }

  // 3. Evaluate every entity.
  const double* tensors = nullptr;
  // The components' order: from their names, else the layout property (said in a warning).
  int order[6];
  fracture::SymmetricTensorOrder(static_cast<fracture::TensorLayout>(this->TensorLayout), order);
  if (components == 6)
  {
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
  const std::vector<double> copy = SymmetricTensors(tensor, order, tensors);
  fracture::CriterionParameters parameters;
  parameters.Kind = static_cast<fracture::Criterion>(this->Criterion);
  parameters.TensileToCompressive = this->Threshold / this->CompressiveStrength;
  auto margin = NewDoubles("FractureMargin", 1, n);
  auto normal = NewDoubles("FractureNormal", 3, n);
  auto fails = NewFlags(onCells ? "CellFails" : "FractureCandidate", n);
  double* m = margin->GetPointer(0);
  double* nrm = normal->GetPointer(0);
  unsigned char* f = fails->GetPointer(0);
  vtkSMPThreadLocal<vtkIdType> nanCount(0);
  const double fixedThreshold = this->Threshold;
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    vtkIdType& nans = nanCount.Local();
    fracture::EvaluateCriteria(tensors + 6 * begin, end - begin, parameters, m + begin, nrm + 3 * begin);
    for (vtkIdType i = begin; i < end; ++i)
    {
      nans += std::isnan(m[i]) ? 1 : 0;
      m[i] -= threshold.empty() ? fixedThreshold : threshold[i]; // the value, then the margin
      f[i] = m[i] > 0.0 ? 1 : 0; // false for NaN
    }
  });
  vtkIdType nans = 0;
  for (vtkIdType c : nanCount)
  {
    nans += c;
  }

  output->ShallowCopy(input);
  vtkPointData* outPD = output->GetPointData();
  if (onCells)
  {
    output->GetCellData()->AddArray(margin);
    output->GetCellData()->AddArray(normal);
    output->GetCellData()->AddArray(fails);
    // The node's worst cell decides.
    auto pointMargin = NewDoubles("FractureMargin", 1, numberOfPoints);
    auto pointNormal = NewDoubles("FractureNormal", 3, numberOfPoints);
    auto candidate = NewFlags("FractureCandidate", numberOfPoints);
    pointMargin->FillValue(NaN);
    pointNormal->FillValue(0.0);
    double* pm = pointMargin->GetPointer(0);
    double* pn = pointNormal->GetPointer(0);
    ForEachCell(input, [&](vtkIdType c, vtkIdType npts, const vtkIdType* pts) {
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
        vtkErrorMacro("Another piece of the distributed data failed (see its errors).");
        return 0;
      }
      shared.Max(1);
      // A shared node takes the worst cell of every piece: margin and normal together.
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
  }
  else
  {
    outPD->AddArray(margin);
    outPD->AddArray(normal);
    outPD->AddArray(fails);
    // A point tensor is complete at shared points already (vtkElasticStress sums across
    // pieces); the pieces only agree that no cell tensor is combined.
    if (shared.IsActive() && shared.AllSucceeded(true) && shared.Max(0))
    {
      vtkErrorMacro("Other pieces of the distributed data evaluate a cell tensor, this one a "
                    "point tensor: select the same array on every piece.");
      std::vector<double> unused(4 * numberOfPoints, NaN);
      shared.Combine(unused.data(), 4, true);
      return 0;
    }
  }
  shared.MarkDuplicates(output);

  // 4. Summary in field data, of the points this piece owns.
  const double* pointMargins =
    vtkDoubleArray::SafeDownCast(outPD->GetArray("FractureMargin"))->GetPointer(0);
  const unsigned char* candidates =
    vtkUnsignedCharArray::SafeDownCast(outPD->GetArray("FractureCandidate"))->GetPointer(0);
  vtkUnsignedCharArray* ghostPoints = output->GetPointGhostArray();
  const unsigned char* ghost = ghostPoints ? ghostPoints->GetPointer(0) : nullptr;
  for (vtkIdType p = 0; p < numberOfPoints; ++p)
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
  if (nans > 0)
  {
    vtkWarningMacro(<< nans << (onCells ? " cells" : " points")
                    << " have NaN in the tensor `" << (tensor->GetName() ? tensor->GetName() : "")
                    << "`; they are not tagged (FractureMargin NaN).");
  }
  return 1;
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
