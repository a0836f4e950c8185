// The crack surface of a remeshed body as vtkPolyData (private to the filters): the crack
// faces over the given points, cell `CrackId` numbering the connected crack sheets (through
// canonical edges, so both sides of a crack share an id) and `OpeningTime` per face.
#ifndef FractureCrackSurface_h
#define FractureCrackSurface_h

#include "CrackRemesher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cstdint>
#include <functional>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace fracture_vtk
{
// openingTime(face's three point ids) gives the face's OpeningTime.
inline void BuildCrackSurface(const fracture::CrackRemesher& mesh, vtkPoints* points,
  const std::function<double(const fracture::CrackRemesher::Id*)>& openingTime, vtkPolyData* cracks)
{
  using Id = fracture::CrackRemesher::Id;
  std::vector<Id> faces;
  std::vector<char> isCrack;
  mesh.ComputeBoundary(faces, isCrack);
  vtkNew<vtkCellArray> polys;
  std::vector<Id> crackFaces;
  for (std::size_t f = 0; f < isCrack.size(); ++f)
  {
    if (isCrack[f])
    {
      crackFaces.push_back(static_cast<Id>(f));
      polys->InsertNextCell({ faces[3 * f], faces[3 * f + 1], faces[3 * f + 2] });
    }
  }
  std::vector<Id> parent(crackFaces.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&parent](Id i)
  {
    while (parent[i] != i)
    {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  };
  std::unordered_map<std::uint64_t, Id> edgeOwner;
  for (std::size_t c = 0; c < crackFaces.size(); ++c)
  {
    const Id* f = &faces[3 * crackFaces[c]];
    for (int k = 0; k < 3; ++k)
    {
      Id a = mesh.GetCanonical(f[k]), b = mesh.GetCanonical(f[(k + 1) % 3]);
      if (a > b)
      {
        std::swap(a, b);
      }
      const std::uint64_t key =
        (static_cast<std::uint64_t>(a) << 32) ^ static_cast<std::uint64_t>(b);
      auto [it, first] = edgeOwner.emplace(key, static_cast<Id>(c));
      if (!first)
      {
        const Id ra = root(it->second), rb = root(static_cast<Id>(c));
        parent[std::max(ra, rb)] = std::min(ra, rb);
      }
    }
  }
  vtkNew<vtkIdTypeArray> crackId;
  crackId->SetName("CrackId");
  crackId->SetNumberOfValues(static_cast<vtkIdType>(crackFaces.size()));
  vtkNew<vtkDoubleArray> opening;
  opening->SetName("OpeningTime");
  opening->SetNumberOfValues(crackId->GetNumberOfValues());
  std::unordered_map<Id, Id> sheet;
  for (std::size_t c = 0; c < crackFaces.size(); ++c)
  {
    crackId->SetValue(
      c, sheet.emplace(root(static_cast<Id>(c)), static_cast<Id>(sheet.size())).first->second);
    opening->SetValue(c, openingTime(&faces[3 * crackFaces[c]]));
  }
  cracks->SetPoints(points);
  cracks->SetPolys(polys);
  cracks->GetCellData()->AddArray(crackId);
  cracks->GetCellData()->AddArray(opening);
}
}

#endif
