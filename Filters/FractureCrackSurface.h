// The crack surface of a remeshed body as vtkPolyData (private to the filters): the crack
// faces over the given points, cell `CrackId` numbering the connected crack sheets (the
// kernel's FractureSplit::CrackSheets: both sides of a crack share an id) and `OpeningTime`
// per face.
#ifndef FractureCrackSurface_h
#define FractureCrackSurface_h

#include "FractureSplit.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <functional>
#include <vector>

namespace fracture_vtk
{
// openingTime(face's three point ids) gives the face's OpeningTime.
inline void BuildCrackSurface(const fracture::FractureSplit& mesh, vtkPoints* points,
  const std::function<double(const fracture::FractureSplit::Id*)>& openingTime, vtkPolyData* cracks)
{
  using Id = fracture::FractureSplit::Id;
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
  const std::vector<Id> sheetOfFace = mesh.CrackSheets(faces, crackFaces);
  vtkNew<vtkIdTypeArray> crackId;
  crackId->SetName("CrackId");
  crackId->SetNumberOfValues(static_cast<vtkIdType>(crackFaces.size()));
  vtkNew<vtkDoubleArray> opening;
  opening->SetName("OpeningTime");
  opening->SetNumberOfValues(crackId->GetNumberOfValues());
  for (std::size_t c = 0; c < crackFaces.size(); ++c)
  {
    crackId->SetValue(c, sheetOfFace[c]);
    opening->SetValue(c, openingTime(&faces[3 * crackFaces[c]]));
  }
  cracks->SetPoints(points);
  cracks->SetPolys(polys);
  cracks->GetCellData()->AddArray(crackId);
  cracks->GetCellData()->AddArray(opening);
}
}

#endif
