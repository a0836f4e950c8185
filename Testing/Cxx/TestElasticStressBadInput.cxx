// vtkElasticStress refuses bad input with a message naming the problem, and reports but
// survives inverted deformed tets.
#include "vtkElasticStress.h"

#include "vtkCellData.h"
#include "vtkCellTypeSource.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

namespace
{
vtkSmartPointer<vtkUnstructuredGrid> Block(int cellType, int components = 3)
{
  vtkNew<vtkCellTypeSource> source;
  source->SetCellType(cellType);
  source->SetBlocksDimensions(2, 2, 2);
  source->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  source->Update();
  vtkSmartPointer<vtkUnstructuredGrid> grid = source->GetOutput();
  vtkNew<vtkDoubleArray> u;
  u->SetName("Displacement");
  u->SetNumberOfComponents(components);
  u->SetNumberOfTuples(grid->GetNumberOfPoints());
  u->FillValue(0.001);
  grid->GetPointData()->AddArray(u);
  return grid;
}

int Expect(const char* name, vtkUnstructuredGrid* grid, const char* message,
  void (*configure)(vtkElasticStress*) = nullptr)
{
  vtkNew<vtkElasticStress> stress;
  vtkNew<vtkTest::ErrorObserver> errors;
  stress->AddObserver(vtkCommand::ErrorEvent, errors);
  stress->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  stress->SetInputData(grid);
  if (configure)
  {
    configure(stress);
  }
  const int status = stress->GetExecutive()->Update();
  int failures = errors->CheckErrorMessage(message) + (status != 0 ? 1 : 0);
  std::cout << name << ": " << (failures ? "FAILED" : "ok") << "\n";
  return failures;
}
}

int TestElasticStressBadInput(int, char*[])
{
  int failures = 0;
  vtkNew<vtkUnstructuredGrid> empty;
  failures += Expect("empty", empty, "The input has no cells");
  failures += Expect("quadrilaterals", Block(VTK_QUAD), "is a vtkQuad: the filter needs 3D cells");
  {
    // A hexahedron flattened: its top face's points on its bottom face's.
    auto grid = Block(VTK_HEXAHEDRON);
    vtkIdType n;
    const vtkIdType* ids;
    grid->GetCellPoints(0, n, ids);
    std::vector<vtkIdType> flat(ids, ids + n);
    std::copy(flat.begin(), flat.begin() + 4, flat.begin() + 4);
    grid->ReplaceCell(0, n, flat.data());
    failures += Expect("flat hexahedron", grid, "1 reference cells are degenerate");
  }
  {
    // A hexahedron inside out: its bottom and top faces swapped.
    auto grid = Block(VTK_HEXAHEDRON);
    vtkIdType n;
    const vtkIdType* ids;
    grid->GetCellPoints(0, n, ids);
    std::vector<vtkIdType> turned(ids + 4, ids + 8);
    turned.insert(turned.end(), ids, ids + 4);
    grid->ReplaceCell(0, n, turned.data());
    failures += Expect("inside-out hexahedron", grid, "1 reference cells are inside out");
  }
  {
    auto grid = Block(VTK_TETRA);
    grid->GetPointData()->RemoveArray("Displacement");
    failures += Expect("no displacement", grid, "No point displacement array");
  }
  failures += Expect("2-component displacement", Block(VTK_TETRA, 2), "needs 3");
  {
    auto grid = Block(VTK_TETRA);
    vtkDoubleArray::SafeDownCast(grid->GetPointData()->GetArray("Displacement"))
      ->SetValue(4, std::numeric_limits<double>::quiet_NaN());
    failures += Expect("NaN displacement", grid, "NaN or infinite");
  }
  {
    // Collapse the first tet: its first vertex onto its second.
    auto grid = Block(VTK_TETRA);
    vtkIdType npts;
    const vtkIdType* pts;
    grid->GetCellPoints(0, npts, pts);
    grid->GetPoints()->SetPoint(pts[0], grid->GetPoint(pts[1]));
    failures += Expect("degenerate tet", grid, "reference tets have (nearly) zero volume");
  }
  {
    // Swap two vertices of one tet.
    auto grid = Block(VTK_TETRA);
    vtkIdType npts;
    const vtkIdType* pts;
    grid->GetCellPoints(3, npts, pts);
    vtkIdType swapped[4] = { pts[1], pts[0], pts[2], pts[3] };
    grid->ReplaceCell(3, 4, swapped);
    failures += Expect("inverted reference tet", grid, "1 reference tets are inverted");
  }
  failures += Expect("E <= 0", Block(VTK_TETRA), "Impossible material",
    [](vtkElasticStress* s) { s->SetYoungsModulus(-1.0); });
  failures += Expect("nu = 0.5", Block(VTK_TETRA), "Impossible material",
    [](vtkElasticStress* s) { s->SetPoissonRatio(0.5); });
  {
    auto grid = Block(VTK_TETRA);
    vtkNew<vtkDoubleArray> nu;
    nu->SetName("PoissonRatio");
    nu->SetNumberOfTuples(grid->GetNumberOfCells());
    nu->FillValue(0.3);
    nu->SetValue(5, 0.7);
    grid->GetCellData()->AddArray(nu);
    failures += Expect("per-cell Poisson ratio", grid, "1 cells have an impossible material");
  }

  // An inverted deformed tet: a warning and finite outputs.
  {
    auto grid = Block(VTK_TETRA);
    vtkDataArray* u = grid->GetPointData()->GetArray("Displacement");
    u->SetTuple3(0, 1.5, 1.5, 1.5); // pushes corner 0 through its tets
    vtkNew<vtkElasticStress> stress;
    vtkNew<vtkTest::ErrorObserver> warnings;
    stress->AddObserver(vtkCommand::WarningEvent, warnings);
    stress->SetInputData(grid);
    const int status = stress->GetExecutive()->Update();
    failures += warnings->CheckWarningMessage("deformed tets are inverted");
    failures += status == 1 ? 0 : 1;
    failures += stress->GetNumberOfInvertedTets() > 0 ? 0 : 1;
    for (const char* name : { "CauchyStress", "PK2Stress", "VonMisesStress" })
    {
      double range[2];
      stress->GetOutput()->GetCellData()->GetArray(name)->GetRange(range, -1);
      if (!std::isfinite(range[0]) || !std::isfinite(range[1]))
      {
        std::cout << "ERROR: " << name << " is not finite for inverted tets\n";
        ++failures;
      }
    }
    std::cout << "inverted deformed tets: " << stress->GetNumberOfInvertedTets() << "\n";
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
