#include "vtkElasticStress.h"

#include "Elasticity.h"
#include "ElasticityBatch.h"
#include "FractureDistributed.h"
#include "FractureMaterialProperties.h"
#include "FractureMeshAccess.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkGenericCell.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#if defined(__linux__)
#include <sys/mman.h>
#endif
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace
{
// Where the generic path writes (null: not wanted).
struct CellStressTargets
{
  double *F, *GreenStrain, *PK2, *Cauchy, *Principal, *MaxPrincipal, *MaxDirection, *VonMises,
    *VolumeRatio;
};

// What CellCentreStresses counts, by index: degenerate and inside-out reference cells, cells
// with an impossible material, inverted deformed cells.
enum CellCount
{
  DegenerateCell = 0,
  InsideOutCell = 1,
  BadMaterialCell = 2,
  InvertedCell = 3
};

// CellCentreStresses' first step: the shape functions' derivatives at the cell's parametric
// centre into `derivs` (VTK's layout: dN_i/dr, then ds, then dt) and the reference Jacobian
// J = sum X_i (dN_i/dxi)^T.
fracture::Matrix3 CentreJacobian(vtkGenericCell* cell, std::vector<double>& derivs)
{
  const int n = cell->GetNumberOfPoints();
  double pcoords[3];
  cell->GetParametricCenter(pcoords);
  derivs.resize(3 * n);
  cell->InterpolateDerivs(pcoords, derivs.data());
  fracture::Matrix3 J = fracture::Matrix3::Zero();
  for (int i = 0; i < n; ++i)
  {
    double X[3];
    cell->GetPoints()->GetPoint(i, X);
    for (int a = 0; a < 3; ++a)
    {
      for (int b = 0; b < 3; ++b)
      {
        J(a, b) += X[a] * derivs[b * n + i];
      }
    }
  }
  return J;
}

// The second: whether the reference cell is degenerate (DegenerateCell) or inside out
// (InsideOutCell) at its centre; -1 when it is fine. det J > 0 in VTK's node order, but for
// wedges, whose parametric base triangle turns the other way (vtkCellTypeSource's wedges have
// det J < 0): the other sign is a cell turned inside out.
int ReferenceProblem(const fracture::Matrix3& J, int type)
{
  const double detJ = J.determinant();
  if (!(std::abs(detJ) > 1e-14 * std::pow(J.norm(), 3)))
  {
    return DegenerateCell;
  }
  const bool wedge = type == VTK_WEDGE || type == VTK_QUADRATIC_WEDGE ||
    type == VTK_QUADRATIC_LINEAR_WEDGE || type == VTK_BIQUADRATIC_QUADRATIC_WEDGE;
  return (detJ < 0.0) != wedge ? InsideOutCell : -1;
}

// The third: the displacement gradient H = sum u_i grad N_i^T, grad N_i = J^-T dN_i/dxi, and
// with velocities (V not null) its rate Hdot.
void DisplacementGradient(vtkGenericCell* cell, const std::vector<double>& derivs,
  const fracture::Matrix3& J, const double* U, const double* V, fracture::Matrix3& H,
  fracture::Matrix3& Hdot)
{
  using fracture::Vector3;
  const int n = cell->GetNumberOfPoints();
  const fracture::Matrix3 JinvT = J.inverse().transpose();
  H = fracture::Matrix3::Zero();
  Hdot = fracture::Matrix3::Zero();
  for (int i = 0; i < n; ++i)
  {
    const Vector3 grad = JinvT * Vector3(derivs[i], derivs[n + i], derivs[2 * n + i]);
    const vtkIdType p = cell->GetPointId(i);
    H += Vector3(U[3 * p], U[3 * p + 1], U[3 * p + 2]) * grad.transpose();
    if (V)
    {
      Hdot += Vector3(V[3 * p], V[3 * p + 1], V[3 * p + 2]) * grad.transpose();
    }
  }
}

// The last: cell c's outputs, the wanted ones.
void StoreCellStress(vtkIdType c, const fracture::Matrix3& F, const fracture::TetStress& s,
  double strainScale, const CellStressTargets& out)
{
  if (out.F)
  {
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(out.F + 9 * c) = F;
  }
  if (out.GreenStrain)
  {
    fracture::StoreSymmetric(strainScale * s.GreenStrain, out.GreenStrain + 6 * c);
  }
  if (out.PK2)
  {
    fracture::StoreSymmetric(s.PK2, out.PK2 + 6 * c);
  }
  if (out.Cauchy)
  {
    fracture::StoreSymmetric(s.Cauchy, out.Cauchy + 6 * c);
  }
  const fracture::Vector3& l = s.Principal;
  if (out.Principal)
  {
    std::copy(l.data(), l.data() + 3, out.Principal + 3 * c);
    out.MaxPrincipal[c] = l(0);
    std::copy(s.Directions.col(0).data(), s.Directions.col(0).data() + 3, out.MaxDirection + 3 * c);
  }
  if (out.VonMises)
  {
    out.VonMises[c] = std::sqrt(0.5 *
      ((l(0) - l(1)) * (l(0) - l(1)) + (l(1) - l(2)) * (l(1) - l(2)) +
        (l(2) - l(0)) * (l(2) - l(0))));
  }
  if (out.VolumeRatio)
  {
    out.VolumeRatio[c] = s.J;
  }
}

// Stresses at the centre of every cell, from the isoparametric derivatives of its shape
// functions (vtkCell::InterpolateDerivs): grad N = J^-T dN/dxi with J = sum X_i (dN_i/dxi)^T,
// F = I + sum u_i grad N_i^T. Exact for a linear displacement on every cell type (the patch
// test). Returns the counts of CellCount.
std::array<vtkIdType, 4> CellCentreStresses(vtkUnstructuredGrid* grid, const double* U,
  const double* V, const fracture::CellMaterials& materials, fracture::MaterialLaw law,
  double strainScale, const CellStressTargets& out)
{
  using fracture::Matrix3;
  vtkNew<vtkGenericCell> first;
  grid->GetCell(0, first); // builds what GetCell needs before the threads share the grid
  vtkSMPThreadLocalObject<vtkGenericCell> cells;
  vtkSMPThreadLocal<std::array<vtkIdType, 4>> counts(std::array<vtkIdType, 4>{ 0, 0, 0, 0 });
  vtkSMPTools::For(0, grid->GetNumberOfCells(),
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkGenericCell* cell = cells.Local();
      std::array<vtkIdType, 4>& count = counts.Local();
      std::vector<double> derivs;
      for (vtkIdType c = begin; c < end; ++c)
      {
        grid->GetCell(c, cell);
        const Matrix3 J = CentreJacobian(cell, derivs);
        const int problem = ReferenceProblem(J, cell->GetCellType());
        if (problem >= 0)
        {
          ++count[problem];
          continue;
        }
        Matrix3 H, Hdot;
        DisplacementGradient(cell, derivs, J, U, V, H, Hdot);
        fracture::ElasticMaterial m;
        if (!materials.At(c, m))
        {
          ++count[BadMaterialCell];
          continue;
        }
        fracture::TetStress s;
        Matrix3 G;
        const Matrix3 F = Matrix3::Identity() + H;
        fracture::EvaluateStress(F, V ? &Hdot : nullptr, m, law, s, G);
        count[InvertedCell] += s.J <= 0.0 ? 1 : 0;
        StoreCellStress(c, F, s, strainScale, out);
      }
    });
  std::array<vtkIdType, 4> total{ 0, 0, 0, 0 };
  for (const auto& c : counts)
  {
    for (int k = 0; k < 4; ++k)
    {
      total[k] += c[k];
    }
  }
  return total;
}
}

namespace
{
// Gauss rules in VTK's parametric coordinates (r, s, t, weight; the weights add up to the
// parametric cell's volume), for the cells whose nodal forces the filter integrates:
// 2 x 2 x 2 on linear hexahedra and voxels, 3 x 3 x 3 on quadratic ones, the 4-point rule on
// quadratic tets, 3 (triangle) x 2 or 3 (line) on wedges, the centroid on linear tets. Null
// for the others (pyramids: their rational shape functions need a rule of their own).
const std::vector<std::array<double, 4>>* IntegrationRule(int type)
{
  auto line = [](int n)
  {
    const double a = std::sqrt(3.0 / 5.0), b = 1.0 / std::sqrt(3.0);
    return n == 2
      ? std::vector<std::array<double, 2>>{ { 0.5 - 0.5 * b, 0.5 }, { 0.5 + 0.5 * b, 0.5 } }
      : std::vector<std::array<double, 2>>{ { 0.5 - 0.5 * a, 5.0 / 18 }, { 0.5, 8.0 / 18 },
          { 0.5 + 0.5 * a, 5.0 / 18 } };
  };
  auto box = [&](int n)
  {
    std::vector<std::array<double, 4>> rule;
    for (const auto& x : line(n))
      for (const auto& y : line(n))
        for (const auto& z : line(n))
          rule.push_back({ x[0], y[0], z[0], x[1] * y[1] * z[1] });
    return rule;
  };
  auto wedge = [&](int n)
  {
    std::vector<std::array<double, 4>> rule;
    const double triangle[3][2] = { { 1.0 / 6, 1.0 / 6 }, { 2.0 / 3, 1.0 / 6 },
      { 1.0 / 6, 2.0 / 3 } };
    for (const auto& p : triangle)
      for (const auto& z : line(n))
        rule.push_back({ p[0], p[1], z[0], z[1] / 6.0 });
    return rule;
  };
  static const std::vector<std::array<double, 4>> hex2 = box(2), hex3 = box(3), wedge2 = wedge(2),
                                                  wedge3 = wedge(3);
  static const std::vector<std::array<double, 4>> tet1 = { { 0.25, 0.25, 0.25, 1.0 / 6 } };
  static const std::vector<std::array<double, 4>> tet4 = []
  {
    const double a = 0.5854101966249685, b = 0.1381966011250105;
    return std::vector<std::array<double, 4>>{ { b, b, b, 1.0 / 24 }, { a, b, b, 1.0 / 24 },
      { b, a, b, 1.0 / 24 }, { b, b, a, 1.0 / 24 } };
  }();
  switch (type)
  {
    case VTK_TETRA:
      return &tet1;
    case VTK_QUADRATIC_TETRA:
      return &tet4;
    case VTK_HEXAHEDRON:
    case VTK_VOXEL:
      return &hex2;
    case VTK_QUADRATIC_HEXAHEDRON:
    case VTK_TRIQUADRATIC_HEXAHEDRON:
      return &hex3;
    case VTK_WEDGE:
      return &wedge2;
    case VTK_QUADRATIC_WEDGE:
      return &wedge3;
    default:
      return nullptr;
  }
}

bool EveryCellHasARule(vtkUnstructuredGrid* grid)
{
  for (vtkIdType c = 0; grid && c < grid->GetNumberOfCells(); ++c)
  {
    if (!IntegrationRule(grid->GetCellType(c)))
    {
      return false;
    }
  }
  return true;
}

// The nodal forces of every cell integrated at its Gauss points,
// f_i = -sum_q w_q |det J_q| sigma_q G_q grad N_i(q) (P = sigma G, as for tets), split into the
// tensile part (sigma's positive part) and the rest, and added into the node sums the tet
// kernel makes: tensile (3), compressive (3) and m(f+) - m(f-) (6) per node.
void CellNodalForces(vtkUnstructuredGrid* grid, const double* U, const double* V,
  const fracture::CellMaterials& materials, fracture::MaterialLaw law, double* tensile,
  double* compressive, double* mDifference)
{
  using fracture::Matrix3;
  using fracture::Vector3;
  vtkNew<vtkGenericCell> cell;
  std::vector<double> derivs;
  std::vector<Vector3> grad, plus, minus;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    grid->GetCell(c, cell);
    const std::vector<std::array<double, 4>>& rule = *IntegrationRule(cell->GetCellType());
    const int n = cell->GetNumberOfPoints();
    derivs.resize(3 * n);
    grad.resize(n);
    plus.assign(n, Vector3::Zero());
    minus.assign(n, Vector3::Zero());
    fracture::ElasticMaterial m;
    materials.At(c, m); // every cell's material is possible here (CellCentreStresses said so)
    for (const auto& q : rule)
    {
      cell->InterpolateDerivs(const_cast<double*>(q.data()), derivs.data());
      Matrix3 J = Matrix3::Zero();
      for (int i = 0; i < n; ++i)
      {
        const double* X = cell->GetPoints()->GetPoint(i);
        for (int a = 0; a < 3; ++a)
        {
          J.row(a) += X[a] * Vector3(derivs[i], derivs[n + i], derivs[2 * n + i]).transpose();
        }
      }
      const Matrix3 JinvT = J.inverse().transpose();
      Matrix3 H = Matrix3::Zero(), Hdot = Matrix3::Zero();
      for (int i = 0; i < n; ++i)
      {
        grad[i] = JinvT * Vector3(derivs[i], derivs[n + i], derivs[2 * n + i]);
        const vtkIdType p = cell->GetPointId(i);
        H += Vector3(U[3 * p], U[3 * p + 1], U[3 * p + 2]) * grad[i].transpose();
        if (V)
        {
          Hdot += Vector3(V[3 * p], V[3 * p + 1], V[3 * p + 2]) * grad[i].transpose();
        }
      }
      fracture::TetStress s;
      Matrix3 G;
      fracture::EvaluateStress(Matrix3::Identity() + H, V ? &Hdot : nullptr, m, law, s, G);
      const double weight = q[3] * std::abs(J.determinant());
      const Matrix3 positive = fracture::PositivePart(s.Cauchy);
      const Matrix3 Pplus = -weight * positive * G, Pminus = -weight * (s.Cauchy - positive) * G;
      for (int i = 0; i < n; ++i)
      {
        plus[i] += Pplus * grad[i];
        minus[i] += Pminus * grad[i];
      }
    }
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType p = cell->GetPointId(i);
      for (int a = 0; a < 3; ++a)
      {
        tensile[3 * p + a] += plus[i](a);
        compressive[3 * p + a] += minus[i](a);
      }
      if (mDifference)
      {
        fracture::AddOuterOverNorm(plus[i].data(), 1.0, mDifference + 6 * p);
        fracture::AddOuterOverNorm(minus[i].data(), -1.0, mDifference + 6 * p);
      }
    }
  }
}
}

vtkStandardNewMacro(vtkElasticStress);

namespace
{
// A flat double view of an array: its own memory when it is a vtkDoubleArray, a copy
// otherwise (float input, or another layout).
struct DoubleView
{
  const double* Data = nullptr;
  std::vector<double> Copy;

  explicit DoubleView(vtkDataArray* array)
  {
    if (!array)
    {
      return;
    }
    if (vtkDoubleArray* d = vtkDoubleArray::FastDownCast(array))
    {
      this->Data = d->GetPointer(0);
      return;
    }
    const vtkIdType n = array->GetNumberOfTuples() * array->GetNumberOfComponents();
    this->Copy.resize(n);
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    {
      array->GetTuple(i, &this->Copy[i * array->GetNumberOfComponents()]);
    }
    this->Data = this->Copy.data();
  }
};

// An array of the previous output (see vtkElasticStress::ProcessRequest) with this name and
// shape that nothing else holds any more, taken out of `previous`; else null. Re-executing on
// a mesh of the same size (a new displacement, a time step in ParaView) then writes into
// memory already mapped instead of faulting in fresh pages, whose zeroing by the kernel is
// the largest single cost of a first execution.
vtkSmartPointer<vtkDoubleArray> TakePrevious(
  vtkFieldData* previous, const char* name, int components, vtkIdType tuples)
{
  vtkSmartPointer<vtkDoubleArray> a =
    vtkDoubleArray::SafeDownCast(previous->GetAbstractArray(name));
  if (!a || a->GetReferenceCount() != 2 || a->GetNumberOfComponents() != components ||
    a->GetNumberOfTuples() != tuples)
  {
    return nullptr; // 2: `previous` and `a`; more means someone else still uses it
  }
  previous->RemoveArray(name);
  return a;
}

// An output array: a recycled one, else new. Large new ones get memory that the kernel may
// back with transparent huge pages (Linux, THP in `madvise` mode): fresh output memory then
// faults in 2 MB at a time instead of 4 kB, which halves the cost of its first write.
// `zeroed` arrays start at zero; new ones come from calloc (fresh pages are zero already,
// and they fault in where the threads first add to them instead of in a serial fill).
vtkSmartPointer<vtkDoubleArray> NewArray(bool wanted, const char* name, int components,
  vtkIdType tuples, vtkFieldData* previous, bool zeroed = false)
{
  if (!wanted)
  {
    return nullptr;
  }
  if (auto a = TakePrevious(previous, name, components, tuples))
  {
    if (zeroed)
    {
      a->FillValue(0.0);
    }
    return a;
  }
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  // Tensors name their components, so that readers (vtkFractureCriterion, ParaView) know
  // the layout: symmetric in VTK's order, full row-major.
  static const char* const symmetric[6] = { "XX", "YY", "ZZ", "XY", "YZ", "XZ" };
  static const char* const full[9] = { "XX", "XY", "XZ", "YX", "YY", "YZ", "ZX", "ZY", "ZZ" };
  for (int k = 0; (components == 6 || components == 9) && k < components; ++k)
  {
    a->SetComponentName(k, components == 6 ? symmetric[k] : full[k]);
  }
  const vtkIdType values = static_cast<vtkIdType>(components) * tuples;
  if (zeroed)
  {
    if (void* memory = std::calloc(static_cast<std::size_t>(values) + 1, sizeof(double)))
    {
      a->SetArray(static_cast<double*>(memory), values, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
      return a;
    }
  }
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::size_t hugePage = std::size_t(2) << 20;
  const std::size_t bytes =
    (static_cast<std::size_t>(values) * sizeof(double) + hugePage - 1) / hugePage * hugePage;
  if (bytes >= 8 * hugePage)
  {
    if (void* memory = std::aligned_alloc(hugePage, bytes))
    {
      madvise(memory, bytes, MADV_HUGEPAGE); // advice only: failure leaves normal pages
      a->SetArray(static_cast<double*>(memory), values, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
      return a;
    }
  }
#endif
  a->SetNumberOfTuples(tuples);
  return a;
}

// Copies n doubles to `out` with non-temporal stores where it is 16-byte aligned.
inline void StreamCopy(const double* in, int n, double* out)
{
#if defined(__SSE2__)
  if (reinterpret_cast<std::uintptr_t>(out) % 16 == 0 && n % 2 == 0)
  {
    for (int i = 0; i < n; i += 2)
    {
      _mm_stream_pd(out + i, _mm_load_pd(in + i));
    }
    return;
  }
#endif
  std::copy(in, in + n, out);
}

double* Pointer(vtkDoubleArray* a)
{
  return a ? a->GetPointer(0) : nullptr;
}

// Per-node sums of the tensile forces, compressive forces and m(f+) - m(f-).
struct NodalSums
{
  double* Tensile = nullptr;
  double* Compressive = nullptr;
  double* MDifference = nullptr;
  std::vector<double> Own;
  bool Ready = false;
};

// Where the sums go: the first thread writes into the output arrays themselves, each
// further thread into a buffer of its own that Reduce() adds in. So one thread needs no
// memory beyond the outputs, and each extra thread 12 doubles per node.
struct NodalTargets
{
  double* Tensile;
  double* Compressive;
  double* MDifference; // null when the separation tensor is off
  vtkIdType NumberOfPoints;
};

template <typename TId>
struct StressWorker
{
  // Input.
  fracture::TetMeshArrays<TId> Mesh;
  fracture::MaterialLaw Law;
  double StrainScale; // 2 with the paper's strain convention: it scales the reported strain only
  // Cell outputs (null when off).
  double *F, *GreenStrain, *PK2, *Cauchy, *Principal, *MaxPrincipal, *MaxDirection, *VonMises,
    *VolumeRatio;
  bool Scatter;
  NodalTargets Targets;
  std::atomic<bool> TargetsTaken{ false };
  vtkSMPThreadLocal<NodalSums> Sums;
  vtkSMPThreadLocal<vtkIdType> Inverted{ 0 }, Degenerate{ 0 }, InvertedReference{ 0 },
    BadMaterial{ 0 };

  // Lazily, per thread; the worker lives across the batches of one execution, so a
  // thread keeps its buffer from batch to batch and ReduceSums() runs once at the end.
  void PrepareSums(NodalSums& sums)
  {
    sums.Ready = true;
    if (!this->TargetsTaken.exchange(true))
    {
      sums.Tensile = this->Targets.Tensile;
      sums.Compressive = this->Targets.Compressive;
      sums.MDifference = this->Targets.MDifference;
      return;
    }
    const vtkIdType n = this->Targets.NumberOfPoints;
    sums.Own.assign((this->Targets.MDifference ? 12 : 6) * n, 0.0);
    sums.Tensile = sums.Own.data();
    sums.Compressive = sums.Tensile + 3 * n;
    sums.MDifference = this->Targets.MDifference ? sums.Compressive + 3 * n : nullptr;
  }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    NodalSums* sums = this->Scatter ? &this->Sums.Local() : nullptr;
    if (sums && !sums->Ready)
    {
      this->PrepareSums(*sums);
    }
    vtkIdType& inverted = this->Inverted.Local();
    vtkIdType& degenerate = this->Degenerate.Local();
    vtkIdType& invertedReference = this->InvertedReference.Local();
    vtkIdType& badMaterial = this->BadMaterial.Local();
    constexpr int W = fracture::TetBatchWidth;
    fracture::TetBatch b;
    const bool damped = this->Mesh.Damped();
    // Batches start at multiples of W, so whole batches cover whole cache lines of the outputs.
    for (vtkIdType c0 = begin, c1; c0 < end; c0 = c1)
    {
      c1 = std::min(end, (c0 / W + 1) * W);
      const int count = static_cast<int>(c1 - c0);
      bool goodMaterial[W];
      fracture::GatherTets(this->Mesh, c0, count, damped, b, goodMaterial);
      fracture::EvaluateBatch(b, count, this->Law, damped, sums && sums->MDifference);
      bool keep[W];
      for (int l = 0; l < W; ++l)
      {
        keep[l] = l < count && goodMaterial[l] && b.Status[l] == fracture::TetEvaluated;
      }
      this->StoreBatch(
        c0, b, keep, count == W && std::all_of(keep, keep + W, [](bool k) { return k; }));
      for (int l = 0; l < count; ++l)
      {
        if (!goodMaterial[l])
        {
          ++badMaterial;
          continue;
        }
        if (b.Status[l] != fracture::TetEvaluated)
        {
          ++(b.Status[l] == fracture::TetDegenerateReference ? degenerate : invertedReference);
          continue;
        }
        inverted += b.J[l] <= 0.0 ? 1 : 0;
        if (sums)
        {
          fracture::AddLaneForces(b, l, this->Mesh.Tets + 4 * (c0 + l), sums->Tensile,
            sums->Compressive, sums->MDifference);
        }
      }
    }
#if defined(__SSE2__)
    _mm_sfence(); // streamed stores become visible before the threads are joined
#endif
  }

  // The outputs of the lanes `keep` marks, lane l being tet c0 + l. `stream`: all W lanes
  // are kept and c0 is a multiple of W, so each array's block is written whole with
  // non-temporal stores (outputs are not read back here, and streaming skips reading every
  // cache line before writing it).
  void StoreBatch(vtkIdType c0, const fracture::TetBatch& b, const bool* keep, bool stream) const
  {
    constexpr int W = fracture::TetBatchWidth;
    alignas(64) double block[9 * W];
    const auto put = [&](double* out, const double(*lanes)[W], int n, double scale = 1.0)
    {
      if (!out)
      {
        return;
      }
      for (int l = 0; l < W; ++l)
      {
        for (int k = 0; k < n; ++k)
        {
          block[n * l + k] = scale * lanes[k][l];
        }
      }
      if (stream)
      {
        StreamCopy(block, n * W, out + n * c0);
        return;
      }
      for (int l = 0; l < W; ++l)
      {
        if (keep[l])
        {
          std::copy(block + n * l, block + n * (l + 1), out + n * (c0 + l));
        }
      }
    };
    put(this->F, b.F, 9);
    put(this->GreenStrain, b.GreenStrain, 6, this->StrainScale);
    put(this->PK2, b.PK2, 6);
    put(this->Cauchy, b.Cauchy, 6);
    put(this->Principal, b.Principal, 3);
    put(this->MaxDirection, b.Direction, 3);
    put(this->MaxPrincipal, b.Principal, 1);
    if (this->VonMises)
    {
      double vonMises[1][W];
      for (int l = 0; l < W; ++l)
      {
        const double p0 = b.Principal[0][l], p1 = b.Principal[1][l], p2 = b.Principal[2][l];
        vonMises[0][l] =
          std::sqrt(0.5 * ((p0 - p1) * (p0 - p1) + (p1 - p2) * (p1 - p2) + (p2 - p0) * (p2 - p0)));
      }
      put(this->VonMises, vonMises, 1);
    }
    put(this->VolumeRatio, &b.J, 1);
  }

  // Adds the other threads' buffers into the outputs, in parallel over the nodes.
  void ReduceSums()
  {
    if (!this->Scatter)
    {
      return;
    }
    std::vector<const NodalSums*> buffers;
    for (NodalSums& sums : this->Sums)
    {
      if (!sums.Own.empty())
      {
        buffers.push_back(&sums);
      }
    }
    if (buffers.empty())
    {
      return;
    }
    const NodalTargets& t = this->Targets;
    vtkSMPTools::For(0, t.NumberOfPoints,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (const NodalSums* sums : buffers)
        {
          for (vtkIdType i = 3 * begin; i < 3 * end; ++i)
          {
            t.Tensile[i] += sums->Tensile[i];
            t.Compressive[i] += sums->Compressive[i];
          }
          for (vtkIdType i = 6 * begin; t.MDifference && i < 6 * end; ++i)
          {
            t.MDifference[i] += sums->MDifference[i];
          }
        }
      });
    for (NodalSums& sums : this->Sums)
    {
      std::vector<double>().swap(sums.Own);
    }
  }

  static vtkIdType Total(vtkSMPThreadLocal<vtkIdType>& counts)
  {
    vtkIdType total = 0;
    for (vtkIdType c : counts)
    {
      total += c;
    }
    return total;
  }
};

template <typename TId>
const TId* Connectivity(vtkCellArray* cells);
template <>
const vtkTypeInt64* Connectivity<vtkTypeInt64>(vtkCellArray* cells)
{
  return cells->GetConnectivityArray64()->GetPointer(0);
}
template <>
const vtkTypeInt32* Connectivity<vtkTypeInt32>(vtkCellArray* cells)
{
  return cells->GetConnectivityArray32()->GetPointer(0);
}

}

//------------------------------------------------------------------------------
vtkElasticStress::vtkElasticStress()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Displacement");
  this->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
}

//------------------------------------------------------------------------------
void vtkElasticStress::SetLameParameters(double lambda, double mu)
{
  fracture_vtk::SetLameParameters(this, lambda, mu);
}

//------------------------------------------------------------------------------
int vtkElasticStress::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo)
{
  this->PreviousOutputArrays->Initialize();
  if (vtkDataSet* previous = vtkDataSet::GetData(outInfo))
  {
    for (vtkFieldData* data : { static_cast<vtkFieldData*>(previous->GetCellData()),
           static_cast<vtkFieldData*>(previous->GetPointData()) })
    {
      for (int i = 0; i < data->GetNumberOfArrays(); ++i)
      {
        if (vtkDoubleArray* a = vtkDoubleArray::SafeDownCast(data->GetAbstractArray(i)))
        {
          this->PreviousOutputArrays->AddArray(a);
        }
      }
    }
  }
  (void)request;
  // On distributed data, one more ghost level: a point's sums need all of its cells.
  fracture_vtk::RequestOneMoreGhostLevel(inInfo, outInfo);
  return 1;
}

//------------------------------------------------------------------------------
int vtkElasticStress::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

//------------------------------------------------------------------------------
// One execution: the input's views, the output arrays (null where not wanted) and what
// the checks decided. TensileForce, CompressiveForce and SeparationTensor hold the nodal
// sums whenever they are needed, as scratch when their own outputs are off.
struct vtkElasticStress::Execution
{
  vtkUnstructuredGrid* Input = nullptr;
  vtkIdType Tets = 0;
  vtkIdType Points = 0;
  bool TetsOnly = true;   // linear tets only, on every piece: the vectorised path
  bool Integrable = true; // every cell has an integration rule for its nodal forces
  bool Forces = false;
  bool Separation = false;
  bool Scatter = false; // sums into the points at all
  vtkDataArray* Displacement = nullptr;
  vtkDataArray* Velocity = nullptr;
  DoubleView X{ nullptr }, U{ nullptr }, V{ nullptr }, CellYoung{ nullptr }, CellPoisson{ nullptr };
  vtkSmartPointer<vtkDoubleArray> F, GreenStrain, PK2, Cauchy, Principal, MaxPrincipal,
    MaxDirection, VonMises, VolumeRatio, NodalForce, Tensile, Compressive, SeparationTensor;
  std::array<vtkIdType, 3> Bad{ 0, 0, 0 }; // degenerate, inverted, bad material
};

namespace
{
// ComputePointStresses: the cell arrays averaged over the cells around each point (summed
// across pieces at the points they share). wanted: GreenStrain, PK2Stress, CauchyStress and
// VonMisesStress. On distributed data every piece calls it, with its mesh or without one.
void AverageToPoints(const bool wanted[4], fracture_vtk::SharedPoints& shared,
  vtkUnstructuredGrid* mesh, vtkCellData* cellData, vtkPointData* pointData)
{
  const char* const names[4] = { "GreenStrain", "PK2Stress", "CauchyStress", "VonMisesStress" };
  for (int k = 0; k < 4; ++k)
  {
    if (!wanted[k])
    {
      continue;
    }
    const char* name = names[k];
    vtkDoubleArray* cellArray =
      cellData ? vtkDoubleArray::SafeDownCast(cellData->GetArray(name)) : nullptr;
    const int width = k == 3 ? 1 : 6;
    const vtkIdType points = mesh ? mesh->GetNumberOfPoints() : 0;
    std::vector<double> sums((width + 1) * points, 0.0);
    for (vtkIdType c = 0; cellArray && c < mesh->GetNumberOfCells(); ++c)
    {
      vtkIdType n;
      const vtkIdType* ids;
      mesh->GetCellPoints(c, n, ids);
      const double* v = cellArray->GetPointer(width * c);
      for (vtkIdType j = 0; j < n; ++j)
      {
        double* sum = &sums[(width + 1) * ids[j]];
        for (int i = 0; i < width; ++i)
        {
          sum[i] += v[i];
        }
        sum[width] += 1.0;
      }
    }
    shared.Combine(sums.data(), width + 1, false);
    if (!cellArray)
    {
      continue;
    }
    vtkNew<vtkDoubleArray> average;
    average->SetName(name);
    average->SetNumberOfComponents(width);
    average->SetNumberOfTuples(points);
    for (int i = 0; i < width && width == 6; ++i)
    {
      average->SetComponentName(i, cellArray->GetComponentName(i));
    }
    for (vtkIdType p = 0; p < points; ++p)
    {
      const double* sum = &sums[(width + 1) * p];
      for (int i = 0; i < width; ++i)
      {
        average->SetTypedComponent(p, i, sum[width] > 0.0 ? sum[i] / sum[width] : 0.0);
      }
    }
    pointData->AddArray(average);
  }
}

// The nodal sums of every piece at the points they share (collective: every piece calls it,
// with null sums where it has none).
void CombineSums(fracture_vtk::SharedPoints& shared, bool scatter, bool separation, double* tensile,
  double* compressive, double* mDifference)
{
  if (scatter)
  {
    shared.Combine(tensile, 3, false);
    shared.Combine(compressive, 3, false);
  }
  if (separation)
  {
    shared.Combine(mDifference, 6, false);
  }
}

// Per node: the total force and the separation tensor from the sums.
void FinishNodalSums(
  double* tensile, double* compressive, double* force, double* separation, vtkIdType points)
{
  vtkSMPTools::For(0, points,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType p = begin; p < end; ++p)
      {
        if (force)
        {
          for (int i = 0; i < 3; ++i)
          {
            force[3 * p + i] = tensile[3 * p + i] + compressive[3 * p + i];
          }
        }
        if (separation)
        {
          double sum[6];
          std::copy(separation + 6 * p, separation + 6 * p + 6, sum);
          fracture::SeparationTensor(tensile + 3 * p, compressive + 3 * p, sum, separation + 6 * p);
        }
      }
    });
}

bool AllFinite(const double* values, vtkIdType count)
{
  return !values || std::all_of(values, values + count, [](double a) { return std::isfinite(a); });
}
}

//------------------------------------------------------------------------------
int vtkElasticStress::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  // One piece of distributed data: the points it shares get their sums from every piece
  // (collective calls, the same on every piece; see FractureDistributed.h).
  fracture_vtk::SharedPoints shared(input, outputVector);
  Execution e;
  e.Input = input;
  // Nodal forces and the separation tensor need linear tets (see the generic path below);
  // every piece of distributed data takes the same path.
  e.TetsOnly = shared.Max(input && !fracture_vtk::NonTetMessage(input).empty() ? 1 : 0) == 0;
  // Other cells integrate their nodal forces at Gauss points, when every cell has a rule.
  e.Integrable = e.TetsOnly || shared.Max(EveryCellHasARule(input) ? 0 : 1) == 0;
  e.Forces = this->ComputeNodalForces && e.Integrable;
  e.Separation = this->ComputeSeparationTensor && e.Integrable;
  e.Scatter = e.Forces || e.Separation;
  bool pointStresses[4] = { this->ComputeGreenStrain, this->ComputePK2Stress,
    this->ComputeCauchyStress, this->ComputeVonMisesStress };
  if (!this->ComputePointStresses)
  {
    std::fill(pointStresses, pointStresses + 4, false);
  }
  this->NumberOfInvertedTets = 0;
  // The previous results are not kept past this execution, whatever its outcome.
  struct ReleasePrevious
  {
    vtkFieldData* Arrays;
    ~ReleasePrevious() { this->Arrays->Initialize(); }
  } releasePrevious{ this->PreviousOutputArrays };
  e.Tets = input ? input->GetNumberOfCells() : 0;
  e.Points = input ? input->GetNumberOfPoints() : 0;
  if (input && e.Tets == 0 && fracture_vtk::NumberOfPieces(outputVector) > 1)
  {
    output->ShallowCopy(input); // an empty piece of distributed data
    if (shared.AllSucceeded(true))
    {
      CombineSums(shared, e.Scatter, e.Separation, nullptr, nullptr, nullptr);
      AverageToPoints(pointStresses, shared, nullptr, nullptr, nullptr);
    }
    return 1;
  }
  if (!this->CheckInput(e))
  {
    return 0;
  }

  output->ShallowCopy(input);
  this->MakeOutputArrays(e);
  if (e.TetsOnly)
  {
    this->EvaluateTets(e);
  }
  else
  {
    this->EvaluateOtherCells(e);
  }
  const bool failedHere = this->GetAbortExecute() || e.Bad[0] || e.Bad[1] || e.Bad[2];
  if (shared.IsActive() && !shared.AllSucceeded(!failedHere) && !failedHere)
  {
    vtkErrorMacro("Another piece of the distributed data failed (see its errors); no piece "
                  "has complete sums at the points they share.");
    output->Initialize();
    return 0;
  }
  if (failedHere)
  {
    output->Initialize();
    if (!this->GetAbortExecute())
    {
      this->ReportBadCells(e);
    }
    return 0;
  }

  CombineSums(shared, e.Scatter, e.Separation, Pointer(e.Tensile), Pointer(e.Compressive),
    Pointer(e.SeparationTensor));
  shared.MarkDuplicates(output);
  if (e.Scatter)
  {
    FinishNodalSums(Pointer(e.Tensile), Pointer(e.Compressive), Pointer(e.NodalForce),
      Pointer(e.SeparationTensor), e.Points);
  }
  this->AddOutputArrays(e, output);
  AverageToPoints(pointStresses, shared, input, output->GetCellData(), output->GetPointData());
  if (this->NumberOfInvertedTets > 0)
  {
    vtkWarningMacro(<< this->NumberOfInvertedTets
                    << " deformed tets are inverted or flat (VolumeRatio <= 0); their "
                       "stresses are finite but describe a non-physical state.");
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkElasticStress::CheckInput(Execution& e)
{
  vtkUnstructuredGrid* input = e.Input;
  if (e.Tets == 0 || e.Points == 0)
  {
    vtkErrorMacro("The input has no cells: give a tetrahedral mesh, e.g. the output of "
                  "vtkTetGenTetrahedralize.");
    return false;
  }

  // Other 3D cells (hexahedra, wedges, pyramids, quadratic cells) take the generic path.
  if (!e.TetsOnly)
  {
    for (vtkIdType c = 0; c < e.Tets; ++c)
    {
      const int type = input->GetCellType(c);
      if (vtkCellTypes::GetDimension(type) != 3 || type == VTK_POLYHEDRON ||
        type == VTK_CONVEX_POINT_SET)
      {
        vtkErrorMacro("Cell " << c << " is a " << vtkCellTypes::GetClassNameFromTypeId(type)
                              << ": the filter needs 3D cells with shape functions (tetrahedra, "
                                 "hexahedra, wedges, pyramids and their quadratic forms).");
        return false;
      }
    }
  }

  int association = -1;
  vtkDataArray* displacement = this->GetInputArrayToProcess(0, input, association);
  if (!displacement || association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    vtkErrorMacro("No point displacement array (input array 0, default name `Displacement`"
                  "): add one, or select the point vector array that holds u = x - X.");
    return false;
  }
  if (displacement->GetNumberOfComponents() != 3)
  {
    vtkErrorMacro("The displacement array `"
      << (displacement->GetName() ? displacement->GetName() : "") << "` has "
      << displacement->GetNumberOfComponents() << " components; it needs 3 (u = x - X).");
    return false;
  }
  vtkDataArray* velocity = this->GetInputArrayToProcess(1, input, association);
  if (velocity &&
    (velocity->GetNumberOfComponents() != 3 ||
      association != vtkDataObject::FIELD_ASSOCIATION_POINTS))
  {
    vtkWarningMacro("The velocity array is not a 3-component point array: damping is off.");
    velocity = nullptr;
  }
  const std::string material = fracture_vtk::MaterialProperties::Of(this).Problem();
  if (!material.empty())
  {
    vtkErrorMacro(<< material);
    return false;
  }

  e.X = DoubleView(input->GetPoints()->GetData());
  e.U = DoubleView(displacement);
  e.V = DoubleView(velocity);
  vtkCellData* inCD = input->GetCellData();
  e.CellYoung = DoubleView(inCD->GetArray("YoungsModulus"));
  e.CellPoisson = DoubleView(inCD->GetArray("PoissonRatio"));
  if (!AllFinite(e.X.Data, 3 * e.Points) || !AllFinite(e.U.Data, 3 * e.Points) ||
    !AllFinite(e.V.Data, 3 * e.Points))
  {
    vtkErrorMacro("The points, the displacement or the velocity hold NaN or infinite values; "
                  "fix the input (e.g. with the Calculator, or by masking failed nodes).");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkElasticStress::MakeOutputArrays(Execution& e)
{
  vtkFieldData* recycler = this->PreviousOutputArrays;
  const bool principal = this->ComputePrincipalStresses;
  const vtkIdType tets = e.Tets, points = e.Points;
  e.F = NewArray(this->ComputeDeformationGradient, "DeformationGradient", 9, tets, recycler);
  e.GreenStrain = NewArray(this->ComputeGreenStrain, "GreenStrain", 6, tets, recycler);
  e.PK2 = NewArray(this->ComputePK2Stress, "PK2Stress", 6, tets, recycler);
  e.Cauchy = NewArray(this->ComputeCauchyStress, "CauchyStress", 6, tets, recycler);
  e.Principal = NewArray(principal, "PrincipalStresses", 3, tets, recycler);
  e.MaxPrincipal = NewArray(principal, "MaxPrincipalStress", 1, tets, recycler);
  e.MaxDirection = NewArray(principal, "MaxPrincipalDirection", 3, tets, recycler);
  e.VonMises = NewArray(this->ComputeVonMisesStress, "VonMisesStress", 1, tets, recycler);
  e.VolumeRatio = NewArray(this->ComputeVolumeRatio, "VolumeRatio", 1, tets, recycler);
  e.NodalForce = NewArray(e.Forces, "NodalForce", 3, points, recycler);
  // Tensile and compressive sums are needed for the separation tensor even when their own
  // outputs are off: then they live in scratch arrays that are not added to the output.
  e.Tensile = NewArray(e.Scatter, "TensileForce", 3, points, recycler, true);
  e.Compressive = NewArray(e.Scatter, "CompressiveForce", 3, points, recycler, true);
  e.SeparationTensor = NewArray(e.Separation, "SeparationTensor", 6, points, recycler, true);
}

//------------------------------------------------------------------------------
void vtkElasticStress::EvaluateTets(Execution& e)
{
  auto run = [&](auto* tets)
  {
    using TId = std::remove_const_t<std::remove_pointer_t<decltype(tets)>>;
    const auto material = fracture_vtk::MaterialProperties::Of(this);
    StressWorker<TId> w;
    w.Mesh.Tets = tets;
    w.Mesh.X = e.X.Data;
    w.Mesh.U = e.U.Data;
    w.Mesh.V = e.V.Data;
    w.Mesh.Materials = material.Cells(e.CellYoung.Data, e.CellPoisson.Data);
    w.Law = material.Law();
    w.StrainScale = material.StrainScale();
    w.F = Pointer(e.F);
    w.GreenStrain = Pointer(e.GreenStrain);
    w.PK2 = Pointer(e.PK2);
    w.Cauchy = Pointer(e.Cauchy);
    w.Principal = Pointer(e.Principal);
    w.MaxPrincipal = Pointer(e.MaxPrincipal);
    w.MaxDirection = Pointer(e.MaxDirection);
    w.VonMises = Pointer(e.VonMises);
    w.VolumeRatio = Pointer(e.VolumeRatio);
    w.Scatter = e.Scatter;
    w.Targets = { Pointer(e.Tensile), Pointer(e.Compressive), Pointer(e.SeparationTensor),
      e.Points };
    // Batches between progress reports and abort checks.
    const vtkIdType batches = std::min<vtkIdType>(10, e.Tets);
    for (vtkIdType b = 0; b < batches && !this->GetAbortExecute(); ++b)
    {
      vtkSMPTools::For(b * e.Tets / batches, (b + 1) * e.Tets / batches, w);
      this->UpdateProgress(0.9 * (b + 1) / batches);
    }
    w.ReduceSums();
    this->NumberOfInvertedTets = w.Total(w.Inverted);
    e.Bad = { w.Total(w.Degenerate), w.Total(w.InvertedReference), w.Total(w.BadMaterial) };
  };
  vtkCellArray* cells = e.Input->GetCells();
  if (cells->IsStorage64Bit())
  {
    run(Connectivity<vtkTypeInt64>(cells));
  }
  else
  {
    run(Connectivity<vtkTypeInt32>(cells));
  }
}

//------------------------------------------------------------------------------
void vtkElasticStress::EvaluateOtherCells(Execution& e)
{
  // Other 3D cells: the cell outputs at each cell's centre, the nodal forces integrated at
  // its Gauss points (when every cell has a rule).
  if (!e.Integrable && (this->ComputeNodalForces || this->ComputeSeparationTensor))
  {
    vtkWarningMacro("NodalForce, TensileForce, CompressiveForce and SeparationTensor are "
                    "integrated on tets, hexahedra, voxels, wedges and their quadratic forms; "
                    "skipped here: some cells have no integration rule (pyramids).");
  }
  const CellStressTargets targets{ Pointer(e.F), Pointer(e.GreenStrain), Pointer(e.PK2),
    Pointer(e.Cauchy), Pointer(e.Principal), Pointer(e.MaxPrincipal), Pointer(e.MaxDirection),
    Pointer(e.VonMises), Pointer(e.VolumeRatio) };
  const auto material = fracture_vtk::MaterialProperties::Of(this);
  const fracture::CellMaterials materials = material.Cells(e.CellYoung.Data, e.CellPoisson.Data);
  const std::array<vtkIdType, 4> counts = CellCentreStresses(
    e.Input, e.U.Data, e.V.Data, materials, material.Law(), material.StrainScale(), targets);
  this->NumberOfInvertedTets = counts[InvertedCell];
  e.Bad = { counts[DegenerateCell], counts[InsideOutCell], counts[BadMaterialCell] };
  if (e.Scatter && !e.Bad[0] && !e.Bad[1] && !e.Bad[2])
  {
    CellNodalForces(e.Input, e.U.Data, e.V.Data, materials, material.Law(), Pointer(e.Tensile),
      Pointer(e.Compressive), e.Separation ? Pointer(e.SeparationTensor) : nullptr);
  }
}

//------------------------------------------------------------------------------
void vtkElasticStress::ReportBadCells(const Execution& e)
{
  if (e.Bad[0])
  {
    vtkErrorMacro(<< e.Bad[0]
                  << (e.TetsOnly ? " reference tets have (nearly) zero volume"
                                 : " reference cells are degenerate at their centre "
                                   "(Jacobian determinant 0)")
                  << "; remove them or "
                     "remesh (vtkTetGenTetrahedralize with a quality bound).");
  }
  if (e.Bad[1])
  {
    vtkErrorMacro(<< e.Bad[1]
                  << (e.TetsOnly ? " reference tets are inverted (negative volume in VTK's "
                                   "vertex order); swap two vertices of each."
                                 : " reference cells are inside out at their centre (VTK's "
                                   "node order turned over); renumber their nodes."));
  }
  if (e.Bad[2])
  {
    vtkErrorMacro(<< e.Bad[2]
                  << " cells have an impossible material in the `YoungsModulus` "
                     "(must be > 0) or `PoissonRatio` (must lie in (-1, 0.5)) "
                     "cell arrays.");
  }
}

//------------------------------------------------------------------------------
void vtkElasticStress::AddOutputArrays(const Execution& e, vtkUnstructuredGrid* output)
{
  vtkCellData* outCD = output->GetCellData();
  vtkPointData* outPD = output->GetPointData();
  for (vtkDoubleArray* a :
    { e.F.Get(), e.GreenStrain.Get(), e.PK2.Get(), e.Cauchy.Get(), e.Principal.Get(),
      e.MaxPrincipal.Get(), e.MaxDirection.Get(), e.VonMises.Get(), e.VolumeRatio.Get() })
  {
    if (a)
    {
      outCD->AddArray(a);
    }
  }
  for (vtkDoubleArray* a : { e.NodalForce.Get(), e.Forces ? e.Tensile.Get() : nullptr,
         e.Forces ? e.Compressive.Get() : nullptr, e.SeparationTensor.Get() })
  {
    if (a)
    {
      outPD->AddArray(a);
    }
  }
  // The stresses as the active tensors: what tensor glyphs, ParaView's array defaults and
  // vtkFractureCriterion's fallback pick.
  if (e.Cauchy)
  {
    outCD->SetActiveTensors("CauchyStress");
  }
  if (e.SeparationTensor)
  {
    outPD->SetActiveTensors("SeparationTensor");
  }
}

//------------------------------------------------------------------------------
void vtkElasticStress::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  fracture_vtk::MaterialProperties::Of(this).Print(os, indent);
  os << indent << "PaperStrainConvention: " << this->PaperStrainConvention << "\n";
  os << indent << "ComputeDeformationGradient: " << this->ComputeDeformationGradient << "\n";
  os << indent << "ComputeGreenStrain: " << this->ComputeGreenStrain << "\n";
  os << indent << "ComputePK2Stress: " << this->ComputePK2Stress << "\n";
  os << indent << "ComputeCauchyStress: " << this->ComputeCauchyStress << "\n";
  os << indent << "ComputePrincipalStresses: " << this->ComputePrincipalStresses << "\n";
  os << indent << "ComputeVonMisesStress: " << this->ComputeVonMisesStress << "\n";
  os << indent << "ComputeVolumeRatio: " << this->ComputeVolumeRatio << "\n";
  os << indent << "ComputeNodalForces: " << this->ComputeNodalForces << "\n";
  os << indent << "ComputeSeparationTensor: " << this->ComputeSeparationTensor << "\n";
  os << indent << "ComputePointStresses: " << this->ComputePointStresses << "\n";
}
