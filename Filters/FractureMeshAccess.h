// What the tet filters share when they read a vtkUnstructuredGrid: the check that every cell
// is a linear tet, and the connectivity as 4 ids per tet.
#ifndef FractureMeshAccess_h
#define FractureMeshAccess_h

#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace fracture_vtk
{
// Empty when every cell is VTK_TETRA, else a message for vtkErrorMacro.
inline std::string NonTetMessage(vtkUnstructuredGrid* grid)
{
  const vtkIdType n = grid->GetNumberOfCells();
  const unsigned char* type = grid->GetCellTypesArray()->GetPointer(0);
  const vtkIdType nonTets = n - std::count(type, type + n, VTK_TETRA);
  if (nonTets == 0)
  {
    return std::string();
  }
  const vtkIdType first =
    std::find_if(type, type + n, [](unsigned char t) { return t != VTK_TETRA; }) - type;
  std::ostringstream message;
  message << nonTets << " of " << n << " cells are not linear tetrahedra (the first is cell "
          << first << ", VTK cell type " << int(type[first])
          << "). Tetrahedralize the mesh first (vtkTetGenTetrahedralize, or "
             "vtkDataSetTriangleFilter for volume cells).";
  return message.str();
}

// 4 point ids per tet (the grid must hold tets only).
inline std::vector<std::int64_t> TetConnectivity(vtkUnstructuredGrid* grid)
{
  vtkCellArray* cells = grid->GetCells();
  std::vector<std::int64_t> ids(4 * grid->GetNumberOfCells());
  if (cells->IsStorage64Bit())
  {
    const vtkTypeInt64* c = cells->GetConnectivityArray64()->GetPointer(0);
    std::copy(c, c + ids.size(), ids.begin());
  }
  else
  {
    const vtkTypeInt32* c = cells->GetConnectivityArray32()->GetPointer(0);
    std::copy(c, c + ids.size(), ids.begin());
  }
  return ids;
}
}

#endif
