// Every bad input gives its own error message, an empty output and a failed request;
// nothing ends the process.
#include "vtkTetGenTetrahedralize.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"
#include "vtkTriangleFilter.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <iostream>
#include <limits>

namespace
{
vtkSmartPointer<vtkPolyData> Cube(double x, double y, double z, double side)
{
  vtkNew<vtkCubeSource> c;
  c->SetBounds(x, x + side, y, y + side, z, z + side);
  c->Update();
  return c->GetOutput();
}

vtkSmartPointer<vtkPolyData> Append(vtkPolyData* a, vtkPolyData* b)
{
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(a);
  append->AddInputData(b);
  append->Update();
  return append->GetOutput();
}

int ExpectError(const char* name, vtkDataObject* input, const char* message)
{
  vtkNew<vtkTetGenTetrahedralize> tetgen;
  vtkNew<vtkTest::ErrorObserver> errors;
  tetgen->AddObserver(vtkCommand::ErrorEvent, errors);
  tetgen->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  tetgen->SetInputData(input);
  const int status = tetgen->GetExecutive()->Update();
  int failures = errors->CheckErrorMessage(message);
  if (status != 0)
  {
    std::cout << "ERROR: " << name << ": the request succeeded\n";
    ++failures;
  }
  if (tetgen->GetOutput()->GetNumberOfCells() != 0 || tetgen->GetOutput()->GetNumberOfPoints() != 0)
  {
    std::cout << "ERROR: " << name << ": the output is not empty\n";
    ++failures;
  }
  std::cout << name << ": " << (failures ? "FAILED" : "ok") << "\n";
  return failures;
}
}

int TestTetGenBadInput(int, char*[])
{
  int failures = 0;

  vtkNew<vtkPolyData> empty;
  failures += ExpectError("empty", empty, "The input is empty");

  // A cube with its top face removed.
  vtkSmartPointer<vtkPolyData> open = Cube(0, 0, 0, 1);
  open->BuildCells();
  open->DeleteCell(5);
  open->RemoveDeletedCells();
  failures += ExpectError("open", open, "The surface is open: 4 edges");

  // Two cubes overlapping by half.
  failures += ExpectError(
    "self-intersecting", Append(Cube(0, 0, 0, 1), Cube(0.5, 0.5, 0.5, 1)), "intersects itself");

  // Two cubes sharing an edge: after merging, that edge has four triangles.
  failures +=
    ExpectError("non-manifold", Append(Cube(0, 0, 0, 1), Cube(1, 1, 0, 1)), "not manifold");

  // Lines only, vertices only.
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell({ 0, 1 });
  lines->InsertNextCell({ 1, 2 });
  vtkNew<vtkPolyData> wire;
  wire->SetPoints(points);
  wire->SetLines(lines);
  failures += ExpectError("lines", wire, "no polygons (2 lines, 0 vertices)");
  vtkNew<vtkCellArray> verts;
  verts->InsertNextCell({ 0 });
  vtkNew<vtkPolyData> dots;
  dots->SetPoints(points);
  dots->SetVerts(verts);
  failures += ExpectError("vertices", dots, "no polygons (0 lines, 1 vertices)");

  // A NaN coordinate.
  vtkSmartPointer<vtkPolyData> nan = Cube(0, 0, 0, 1);
  nan->GetPoints()->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  failures += ExpectError("NaN", nan, "NaN or infinite coordinate");

  // A mesh size array with a zero edge length.
  {
    vtkSmartPointer<vtkPolyData> cube = Cube(0, 0, 0, 1);
    vtkNew<vtkDoubleArray> size;
    size->SetName("MeshSize");
    size->SetNumberOfValues(cube->GetNumberOfPoints());
    size->Fill(0.1);
    size->SetValue(5, 0.0);
    cube->GetPointData()->AddArray(size);
    failures += ExpectError("zero mesh size", cube, "every edge length must be positive");
  }

  // Raw switches asking for quadratic tets.
  {
    vtkNew<vtkTetGenTetrahedralize> tetgen;
    vtkNew<vtkTest::ErrorObserver> errors;
    tetgen->AddObserver(vtkCommand::ErrorEvent, errors);
    tetgen->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
    tetgen->SetInputData(Cube(0, 0, 0, 1));
    tetgen->SetSwitches("po2");
    const int status = tetgen->GetExecutive()->Update();
    failures += errors->CheckErrorMessage("linear tetrahedra");
    failures += status != 0 ? 1 : 0;
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
