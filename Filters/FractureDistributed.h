// What the filters that sum cells into points need on distributed data (one piece of several,
// as in `mpiexec -n N pvbatch` or pvserver): every point that several pieces share must get
// its sums over all of its cells, on every piece.
//
// With ghost cells from upstream (asked for like vtkGradientFilter does) the points a piece
// owns already see all their cells. Without them, SharedPoints finds the points that pieces
// share (by their exact coordinates, among the points inside another piece's bounding box), adds up
// their partial sums across the processes, and flags the copies that a lower-ranked piece also
// holds as vtkGhostType DUPLICATEPOINT, so that each point is owned once.
#ifndef FractureDistributed_h
#define FractureDistributed_h

#include "FractureMeshAccess.h"

#include "vtkAppendFilter.h"
#include "vtkAppendPolyData.h"
#include "vtkCommunicator.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

namespace fracture_vtk
{
using SDDP = vtkStreamingDemandDrivenPipeline;

// The number of pieces the output is one of.
inline int NumberOfPieces(vtkInformationVector* outputVector)
{
  vtkInformation* out = outputVector->GetInformationObject(0);
  return out->Has(SDDP::UPDATE_NUMBER_OF_PIECES()) ? out->Get(SDDP::UPDATE_NUMBER_OF_PIECES()) : 1;
}

// For RequestUpdateExtent: the downstream request plus one ghost level when there are pieces.
inline void RequestOneMoreGhostLevel(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  vtkInformation* out = outputVector->GetInformationObject(0);
  const int pieces = NumberOfPieces(outputVector);
  const int ghosts = out->Has(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
    ? out->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
    : 0;
  in->Set(SDDP::UPDATE_PIECE_NUMBER(),
    out->Has(SDDP::UPDATE_PIECE_NUMBER()) ? out->Get(SDDP::UPDATE_PIECE_NUMBER()) : 0);
  in->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), pieces);
  in->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), ghosts + (pieces > 1 ? 1 : 0));
}

inline bool HasGhostCells(vtkDataSet* data)
{
  vtkUnsignedCharArray* ghosts = data ? data->GetCellGhostArray() : nullptr;
  const unsigned char* g = ghosts ? ghosts->GetPointer(0) : nullptr;
  return g &&
    std::any_of(g, g + ghosts->GetNumberOfValues(),
      [](unsigned char v) { return (v & vtkDataSetAttributes::DUPLICATECELL) != 0; });
}

// For the filters that need the whole mesh in one piece (splitting, the simulation): where the
// mesh of a distributed run is. Collective. Without MPI, or with one piece, it is Here.
enum class WholeMesh
{
  Here,      // go on
  Elsewhere, // an empty piece while another process holds the mesh: an empty output
  Spread     // over several pieces: refuse, with SpreadMessage
};
inline WholeMesh WhereIsTheMesh(vtkDataSet* piece, vtkInformationVector* outputVector, int& holders)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  int mine = piece && piece->GetNumberOfCells() > 0 ? 1 : 0;
  holders = mine;
  if (NumberOfPieces(outputVector) <= 1 || !controller || controller->GetNumberOfProcesses() <= 1)
  {
    return WholeMesh::Here;
  }
  controller->AllReduce(&mine, &holders, 1, vtkCommunicator::SUM_OP);
  return holders > 1        ? WholeMesh::Spread
    : holders == 1 && !mine ? WholeMesh::Elsewhere
                            : WholeMesh::Here;
}
inline std::string SpreadMessage(int holders, const char* what)
{
  return "The mesh is spread over " + std::to_string(holders) + " pieces of a distributed run; " +
    what +
    " needs it whole on one process. Run it without MPI (pvpython, or a builtin ParaView "
    "session), or on data that one process reads alone.";
}

// The checks splitting and the simulation start with, each refusal reported on `self`: the
// mesh in one piece (Elsewhere: an empty piece while another process holds it: an empty
// output), with cells (noCells says what to give), every cell a linear tet. Collective.
enum class WholeTetMesh
{
  Here,
  Elsewhere,
  Refused
};
inline WholeTetMesh CheckWholeTetMesh(vtkObject* self, vtkUnstructuredGrid* input,
  vtkInformationVector* outputVector, const char* what, const char* noCells)
{
  int holders = 0;
  switch (WhereIsTheMesh(input, outputVector, holders))
  {
    case WholeMesh::Spread:
      vtkErrorWithObjectMacro(self, << SpreadMessage(holders, what));
      return WholeTetMesh::Refused;
    case WholeMesh::Elsewhere:
      return WholeTetMesh::Elsewhere;
    case WholeMesh::Here:
      break;
  }
  if (!input || input->GetNumberOfCells() == 0)
  {
    vtkErrorWithObjectMacro(self, << noCells);
    return WholeTetMesh::Refused;
  }
  const std::string nonTets = NonTetMessage(input);
  if (!nonTets.empty())
  {
    vtkErrorWithObjectMacro(self, << nonTets);
    return WholeTetMesh::Refused;
  }
  return WholeTetMesh::Here;
}

// For the filters that need all of the data on one process (meshing a surface, a fragment's
// level set): on a distributed run, every piece gathered on the first process, appended with
// the shared points merged; null on the other processes (they output nothing), the input
// itself without MPI or with one piece. Collective.
inline vtkSmartPointer<vtkDataSet> GatherOnFirstProcess(
  vtkDataSet* piece, vtkInformationVector* outputVector)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (NumberOfPieces(outputVector) <= 1 || !controller || controller->GetNumberOfProcesses() <= 1)
  {
    return piece;
  }
  std::vector<vtkSmartPointer<vtkDataObject>> pieces;
  vtkSmartPointer<vtkDataObject> mine;
  if (piece)
  {
    mine.TakeReference(piece->NewInstance());
    if (HasGhostCells(piece)) // their owners send them
    {
      mine->DeepCopy(piece);
      if (auto* grid = vtkUnstructuredGrid::SafeDownCast(mine))
      {
        grid->RemoveGhostCells();
      }
      else if (auto* polys = vtkPolyData::SafeDownCast(mine))
      {
        polys->RemoveGhostCells();
      }
    }
    else
    {
      mine->ShallowCopy(piece);
    }
  }
  else
  {
    mine = vtkSmartPointer<vtkUnstructuredGrid>::New();
  }
  controller->Gather(mine, pieces, 0);
  if (controller->GetLocalProcessId() != 0)
  {
    return nullptr;
  }
  const bool polygons = piece && vtkPolyData::SafeDownCast(piece);
  vtkSmartPointer<vtkAlgorithm> append;
  if (polygons)
  {
    auto appendPolys = vtkSmartPointer<vtkAppendPolyData>::New();
    for (const auto& p : pieces)
    {
      appendPolys->AddInputData(vtkPolyData::SafeDownCast(p));
    }
    append = appendPolys;
  }
  else
  {
    auto appendCells = vtkSmartPointer<vtkAppendFilter>::New();
    appendCells->MergePointsOn();
    for (const auto& p : pieces)
    {
      appendCells->AddInputData(p);
    }
    append = appendCells;
  }
  append->Update();
  return vtkDataSet::SafeDownCast(append->GetOutputDataObject(0));
}

// Every call below is collective: each process of a distributed run makes the same calls in
// the same order, empty pieces and failed ones included. The protocol: construct, then
// AllSucceeded once (the destructor says "failed" for a piece that returns early), then,
// only when all succeeded, Combine once per array.
class SharedPoints
{
public:
  SharedPoints(vtkDataSet* piece, vtkInformationVector* outputVector)
  {
    vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
    if (NumberOfPieces(outputVector) <= 1 || !controller || controller->GetNumberOfProcesses() <= 1)
    {
      return;
    }
    int ghosts = HasGhostCells(piece) ? 1 : 0, everywhere = 0;
    controller->AllReduce(&ghosts, &everywhere, 1, vtkCommunicator::MIN_OP);
    if (everywhere)
    {
      return; // owned points see all their cells already
    }
    this->Controller = controller;
    // The points another piece may hold: those inside another piece's bounding box (a point
    // two pieces share lies in both boxes). Cheap: a box per process, then one scan.
    const int processes = controller->GetNumberOfProcesses();
    const int me = controller->GetLocalProcessId();
    const vtkIdType numberOfPoints = piece ? piece->GetNumberOfPoints() : 0;
    double box[6] = { 1.0, -1.0, 1.0, -1.0, 1.0, -1.0 }; // empty
    if (numberOfPoints > 0)
    {
      piece->GetBounds(box);
    }
    std::vector<double> boxes(6 * processes);
    controller->AllGather(box, boxes.data(), 6);
    for (vtkIdType p = 0; p < numberOfPoints; ++p)
    {
      double x[3];
      piece->GetPoint(p, x);
      for (int r = 0; r < processes; ++r)
      {
        const double* b = &boxes[6 * r];
        if (r != me && x[0] >= b[0] && x[0] <= b[1] && x[1] >= b[2] && x[1] <= b[3] &&
          x[2] >= b[4] && x[2] <= b[5])
        {
          this->Boundary.push_back(p);
          break;
        }
      }
    }
    std::vector<double> xyz(3 * this->Boundary.size());
    for (std::size_t i = 0; i < this->Boundary.size(); ++i)
    {
      piece->GetPoint(this->Boundary[i], &xyz[3 * i]);
    }
    const std::vector<double> all = this->GatherAll(xyz.data(), 3);
    std::unordered_map<Key, std::size_t, KeyHash> mine;
    for (std::size_t i = 0; i < this->Boundary.size(); ++i)
    {
      mine.emplace(KeyOf(&xyz[3 * i]), i);
    }
    this->Copies.assign(this->Boundary.size(), {});
    this->Owned.assign(this->Boundary.size(), 1);
    for (int r = 0; r < processes; ++r)
    {
      for (vtkIdType k = 0; k < this->Counts[r]; ++k)
      {
        const auto it = mine.find(KeyOf(&all[3 * (this->Offsets[r] + k)]));
        if (it != mine.end() && r != me)
        {
          this->Copies[it->second].push_back(this->Offsets[r] + k);
          this->Owned[it->second] &= r > me ? 1 : 0;
        }
      }
    }
  }
  ~SharedPoints()
  {
    if (this->Controller && !this->Agreed)
    {
      this->AllSucceeded(false);
    }
  }
  SharedPoints(const SharedPoints&) = delete;
  SharedPoints& operator=(const SharedPoints&) = delete;

  bool IsActive() const { return this->Controller != nullptr; }

  // False on every process when any piece failed.
  bool AllSucceeded(bool ok)
  {
    if (!this->Controller)
    {
      return ok;
    }
    this->Agreed = true;
    int mine = ok ? 1 : 0, all = 0;
    this->Controller->AllReduce(&mine, &all, 1, vtkCommunicator::MIN_OP);
    return all == 1;
  }

  // The largest of every piece's value (to agree on a choice).
  int Max(int value)
  {
    int all = value;
    if (this->Controller)
    {
      this->Controller->AllReduce(&value, &all, 1, vtkCommunicator::MAX_OP);
    }
    return all;
  }

  // values: width doubles per point id of the piece. Each shared point gets the sum over all
  // pieces' copies (in process order, the same on every piece), or with keepLargestFirst the
  // whole entry of the copy whose first value is largest (NaN counts as smallest).
  void Combine(double* values, int width, bool keepLargestFirst)
  {
    if (!this->Controller)
    {
      return;
    }
    std::vector<double> local(width * this->Boundary.size());
    for (std::size_t i = 0; i < this->Boundary.size(); ++i)
    {
      std::copy(values + width * this->Boundary[i], values + width * (this->Boundary[i] + 1),
        &local[width * i]);
    }
    const std::vector<double> all = this->GatherAll(local.data(), width);
    const vtkIdType me = this->Offsets[this->Controller->GetLocalProcessId()];
    for (std::size_t i = 0; i < this->Boundary.size(); ++i)
    {
      if (this->Copies[i].empty())
      {
        continue;
      }
      std::vector<vtkIdType> copies = this->Copies[i];
      copies.push_back(me + static_cast<vtkIdType>(i));
      std::sort(copies.begin(), copies.end()); // process order
      double* v = values + width * this->Boundary[i];
      if (keepLargestFirst)
      {
        const double* best = nullptr;
        for (vtkIdType c : copies)
        {
          const double* entry = &all[width * c];
          best = !best || entry[0] > best[0] || (std::isnan(best[0]) && !std::isnan(entry[0]))
            ? entry
            : best;
        }
        std::copy(best, best + width, v);
      }
      else
      {
        std::fill(v, v + width, 0.0);
        for (vtkIdType c : copies)
        {
          for (int j = 0; j < width; ++j)
          {
            v[j] += all[width * c + j];
          }
        }
      }
    }
  }

  // vtkGhostType DUPLICATEPOINT on the shared points that a lower-ranked piece also holds.
  void MarkDuplicates(vtkDataSet* output) const
  {
    if (!this->Controller || this->Boundary.empty())
    {
      return;
    }
    // A copy: the input's ghost array, if any, is shared with the output.
    vtkNew<vtkUnsignedCharArray> ghosts;
    ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
    if (vtkUnsignedCharArray* given = output->GetPointGhostArray())
    {
      ghosts->DeepCopy(given);
    }
    else
    {
      ghosts->SetNumberOfValues(output->GetNumberOfPoints());
      ghosts->Fill(0);
    }
    output->GetPointData()->AddArray(ghosts);
    for (std::size_t i = 0; i < this->Boundary.size(); ++i)
    {
      if (!this->Owned[i])
      {
        ghosts->SetValue(this->Boundary[i],
          ghosts->GetValue(this->Boundary[i]) | vtkDataSetAttributes::DUPLICATEPOINT);
      }
    }
  }

private:
  using Key = std::array<std::uint64_t, 3>;
  struct KeyHash
  {
    std::size_t operator()(const Key& k) const
    {
      return static_cast<std::size_t>(
        k[0] * 0x9E3779B97F4A7C15ull ^ (k[1] + 0x632BE59BD9B4E019ull) * 31 ^ k[2]);
    }
  };
  static Key KeyOf(const double* x)
  {
    Key k;
    for (int i = 0; i < 3; ++i)
    {
      const double v = x[i] == 0.0 ? 0.0 : x[i]; // -0 and +0 are one point
      std::memcpy(&k[i], &v, sizeof(double));
    }
    return k;
  }
  // Every process's `width` doubles per boundary point, in process order (Counts, Offsets in
  // points per process).
  std::vector<double> GatherAll(const double* local, int width)
  {
    const int n = this->Controller->GetNumberOfProcesses();
    vtkIdType count = static_cast<vtkIdType>(this->Boundary.size());
    this->Counts.assign(n, 0);
    this->Controller->AllGather(&count, this->Counts.data(), 1);
    this->Offsets.assign(n, 0);
    std::vector<vtkIdType> lengths(n), offsets(n);
    vtkIdType total = 0;
    for (int r = 0; r < n; ++r)
    {
      this->Offsets[r] = total;
      lengths[r] = width * this->Counts[r];
      offsets[r] = width * total;
      total += this->Counts[r];
    }
    std::vector<double> all(width * total);
    this->Controller->AllGatherV(local, all.data(), width * count, lengths.data(), offsets.data());
    return all;
  }

  vtkMultiProcessController* Controller = nullptr;
  bool Agreed = false;
  std::vector<vtkIdType> Boundary;            // this piece's points that another piece may hold
  std::vector<std::vector<vtkIdType>> Copies; // per boundary point: its copies' indices in all
  std::vector<char> Owned;                    // no lower-ranked piece holds it
  std::vector<vtkIdType> Counts, Offsets;     // boundary points per process
};
}

#endif
