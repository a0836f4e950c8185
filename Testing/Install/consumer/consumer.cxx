// Meshes a unit cube with vtkTetGenTetrahedralize and stresses it with vtkElasticStress,
// from the installed Fracture package; prints the tets and their total volume (1).
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkElasticStress.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTetGenTetrahedralize.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <iostream>

int main()
{
  vtkNew<vtkPoints> points;
  for (int k = 0; k < 8; ++k)
  {
    points->InsertNextPoint(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  }
  const vtkIdType quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  vtkNew<vtkCellArray> polys;
  for (const auto& q : quads)
  {
    polys->InsertNextCell(4, q);
  }
  vtkNew<vtkPolyData> cube;
  cube->SetPoints(points);
  cube->SetPolys(polys);

  vtkNew<vtkTetGenTetrahedralize> tetgen;
  tetgen->SetInputData(cube);
  tetgen->SetMaxVolume(0.01);
  tetgen->Update();
  vtkUnstructuredGrid* mesh = tetgen->GetOutput();

  vtkNew<vtkDoubleArray> u; // a uniform stretch of 1 % along x
  u->SetName("Displacement");
  u->SetNumberOfComponents(3);
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    u->InsertNextTuple3(0.01 * mesh->GetPoint(p)[0], 0.0, 0.0);
  }
  mesh->GetPointData()->AddArray(u);
  vtkNew<vtkElasticStress> stress;
  stress->SetInputData(mesh);
  stress->Update();

  double volume = 0.0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* v;
    mesh->GetCellPoints(c, n, v);
    double x[4][3];
    for (int k = 0; k < 4; ++k)
    {
      mesh->GetPoint(v[k], x[k]);
    }
    double a[3], b[3], d[3];
    for (int i = 0; i < 3; ++i)
    {
      a[i] = x[1][i] - x[0][i];
      b[i] = x[2][i] - x[0][i];
      d[i] = x[3][i] - x[0][i];
    }
    volume += (a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) +
                a[2] * (b[0] * d[1] - b[1] * d[0])) /
      6.0;
  }
  const bool stressed = stress->GetOutput()->GetCellData() != nullptr &&
    stress->GetOutput()->GetNumberOfCells() == mesh->GetNumberOfCells();
  std::cout << mesh->GetNumberOfCells() << " tets, volume " << volume << "\n";
  return mesh->GetNumberOfCells() >= 100 && std::abs(volume - 1.0) < 1e-12 && stressed ? 0 : 1;
}
