// Baseline image for the README: one split, before (left) and after (right). The tets near an
// interior node of a TetGen cube (orange) and the neighbours the split bisects (grey wireframe);
// after the split the tets holding n+ (red) and n- (blue) are pulled apart along the plane normal,
// the bisected neighbours stay grey and in place.
// Paired with numbers: volume conserved, n's tets all went to one side or the other, the red
// (n+) and blue (n-) tets' centroids on their sides of the plane and their volume n's tets',
// the crack surface twice the faces they share; and the tight colour comparison.
#include "FractureTestHelpers.h"
#include "vtkFractureSplit.h"
#include "vtkTetGenTetrahedralize.h"

#include "FractureTestRendering.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCubeSource.h"
#include "vtkDataSetMapper.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <set>
#include <vector>

namespace
{
// The cells of `grid` whose input cell is in `keep`, each point moved by `offset(cell)`.
vtkSmartPointer<vtkUnstructuredGrid> Piece(vtkUnstructuredGrid* grid,
  const std::set<vtkIdType>& keep, const std::function<int(vtkIdType)>& side, const double* normal,
  double shift, int which)
{
  vtkDataArray* origin = grid->GetCellData()->GetArray("InputCellId");
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (!keep.count(static_cast<vtkIdType>(origin->GetTuple1(c))) || side(c) != which)
    {
      continue;
    }
    vtkIdType npts;
    const vtkIdType* pts;
    grid->GetCellPoints(c, npts, pts);
    vtkIdType ids[4];
    for (int k = 0; k < 4; ++k)
    {
      const double* x = grid->GetPoint(pts[k]);
      ids[k] = points->InsertNextPoint(x[0] + which * shift * normal[0],
        x[1] + which * shift * normal[1], x[2] + which * shift * normal[2]);
    }
    out->InsertNextCell(VTK_TETRA, 4, ids);
  }
  out->SetPoints(points);
  return out;
}

void Show(vtkRenderer* renderer, vtkUnstructuredGrid* piece, double r, double g, double b,
  bool wireframe = false)
{
  vtkNew<vtkDataSetMapper> mapper;
  mapper->SetInputData(piece);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.1, 0.1, 0.1);
  if (wireframe)
  {
    actor->GetProperty()->SetRepresentationToWireframe();
  }
  renderer->AddActor(actor);
}
}

int TestFractureSplitOneNode(int argc, char* argv[])
{
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(0, 1, 0, 1, 0, 1);
  vtkNew<vtkTetGenTetrahedralize> tetgen;
  tetgen->SetInputConnection(cube->GetOutputPort());
  tetgen->SetMaxVolume(0.004);
  tetgen->Update();
  vtkNew<vtkUnstructuredGrid> mesh;
  mesh->ShallowCopy(tetgen->GetOutput());

  // The node nearest the centre fails along a tilted plane.
  vtkIdType node = 0;
  double best = 1e300;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    const double* x = mesh->GetPoint(p);
    const double d = std::hypot(x[0] - 0.5, x[1] - 0.5, x[2] - 0.5);
    if (d < best)
    {
      best = d;
      node = p;
    }
  }
  const double normal[3] = { 0.8, 0.36, 0.48 };
  vtkNew<vtkUnsignedCharArray> candidate;
  candidate->SetName("FractureCandidate");
  candidate->SetNumberOfTuples(mesh->GetNumberOfPoints());
  candidate->FillValue(0);
  candidate->SetValue(node, 1);
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("FractureNormal");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(mesh->GetNumberOfPoints());
  normals->FillValue(0.0);
  normals->SetTuple(node, normal);
  vtkNew<vtkDoubleArray> margin;
  margin->SetName("FractureMargin");
  margin->SetNumberOfTuples(mesh->GetNumberOfPoints());
  margin->FillValue(1.0);
  vtkNew<vtkIdTypeArray> inputCell;
  inputCell->SetName("InputCellId");
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    inputCell->InsertNextValue(c);
  }
  mesh->GetPointData()->AddArray(candidate);
  mesh->GetPointData()->AddArray(normals);
  mesh->GetPointData()->AddArray(margin);
  mesh->GetCellData()->AddArray(inputCell);

  vtkNew<vtkFractureSplit> split;
  split->SetInputData(mesh);
  split->Update();
  vtkUnstructuredGrid* out = split->GetOutput();
  const vtkIdType copy = out->GetNumberOfPoints() - 1; // n-, the last point made

  // What the split touched: the node's tets and every tet that was bisected (its input id
  // appears more than once in the output).
  std::set<vtkIdType> keep;
  const double* xn = mesh->GetPoint(node);
  {
    std::map<vtkIdType, int> pieces;
    vtkDataArray* origin = out->GetCellData()->GetArray("InputCellId");
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      ++pieces[static_cast<vtkIdType>(origin->GetTuple1(c))];
    }
    for (const auto& [cell, count] : pieces)
    {
      if (count > 1)
      {
        keep.insert(cell);
      }
    }
  }
  auto holds = [](vtkUnstructuredGrid* g, vtkIdType c, vtkIdType p)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    g->GetCellPoints(c, npts, pts);
    return std::find(pts, pts + npts, p) != pts + npts;
  };
  auto side = [&](vtkIdType c) { return holds(out, c, node) ? 1 : holds(out, c, copy) ? -1 : 0; };
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    if (holds(mesh, c, node))
    {
      keep.insert(c);
    }
  }
  vtkIdType plus = 0, minus = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    plus += side(c) == 1 ? 1 : 0;
    minus += side(c) == -1 ? 1 : 0;
  }
  std::cout << mesh->GetNumberOfCells() << " -> " << out->GetNumberOfCells() << " tets; n+ has "
            << plus << ", n- has " << minus << " tets\n";
  if (split->GetNumberOfSplits() != 1 || plus == 0 || minus == 0 ||
    !fracture_test::Near("volume", fracture_test::MeasureTets(out).TotalVolume, 1.0, 1e-12))
  {
    std::cerr << "ERROR: the single split did not separate the node's tets\n";
    return EXIT_FAILURE;
  }

  // The red and blue pieces, in numbers: their volumes, which side of the plane through n
  // each tet's centroid lies on (red: +, blue: -), and the crack between them (both sides).
  {
    double volume[2] = { 0, 0 }, worst[2] = { 1e300, 1e300 }, star = 0.0;
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      const int s = side(c);
      if (s == 0)
      {
        continue;
      }
      vtkIdType npts;
      const vtkIdType* pts;
      out->GetCellPoints(c, npts, pts);
      double x[4][3], d = 0.0;
      for (int k = 0; k < 4; ++k)
      {
        out->GetPoint(pts[k], x[k]);
      }
      for (int i = 0; i < 3; ++i)
      {
        d += ((x[0][i] + x[1][i] + x[2][i] + x[3][i]) / 4 - xn[i]) * normal[i];
      }
      volume[s > 0] += fracture_test::SixVolume(x[0], x[1], x[2], x[3]) / 6;
      worst[s > 0] = std::min(worst[s > 0], s * d);
    }
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    {
      if (holds(mesh, c, node))
      {
        double x[4][3];
        star += fracture_test::TetCorners(mesh, c, x);
      }
    }
    const double crack = fracture_test::TriangleArea(split->GetCrackSurface());
    // The crack by hand: the faces an n+ tet and an n- tet share in space (n+ and n- coincide).
    double between = 0.0;
    {
      std::map<std::array<double, 9>, double> plusFaces;
      for (int pass = 0; pass < 2; ++pass)
      {
        for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
        {
          if (side(c) != (pass == 0 ? 1 : -1))
          {
            continue;
          }
          vtkIdType npts;
          const vtkIdType* pts;
          out->GetCellPoints(c, npts, pts);
          for (int skip = 0; skip < 4; ++skip)
          {
            std::vector<std::array<double, 3>> corners;
            for (int k = 0; k < 4; ++k)
            {
              if (k != skip)
              {
                std::array<double, 3> x;
                out->GetPoint(pts[k], x.data());
                corners.push_back(x);
              }
            }
            std::sort(corners.begin(), corners.end());
            std::array<double, 9> key;
            for (int k = 0; k < 9; ++k)
            {
              key[k] = corners[k / 3][k % 3];
            }
            const double u[3] = { key[3] - key[0], key[4] - key[1], key[5] - key[2] };
            const double v[3] = { key[6] - key[0], key[7] - key[1], key[8] - key[2] };
            double w[3];
            vtkMath::Cross(u, v, w);
            if (pass == 0)
            {
              plusFaces[key] = 0.5 * vtkMath::Norm(w);
            }
            else if (plusFaces.count(key))
            {
              between += plusFaces[key];
            }
          }
        }
      }
    }
    std::cout << "n+ tets: volume " << volume[1] << ", centroids at least " << worst[1]
              << " on the + side; n- tets: volume " << volume[0] << ", at least " << worst[0]
              << " on the - side; n's tets before: " << star << "; crack " << crack
              << " (both sides, " << split->GetCrackSurface()->GetNumberOfCells()
              << " faces), faces shared by n+ and n- tets " << between << "\n";
    // The remesher snaps the plane to nearby vertices (no neighbour is bisected), which may
    // leave a centroid a little across the exact plane: 0.01, 3 % of an edge, is allowed.
    if (!fracture_test::Check(
          worst[0] > -0.01 && worst[1] > -0.01, "red on the + side, blue on the -") ||
      !fracture_test::Near("n+ and n- tets' volume", volume[0] + volume[1], star, 1e-9) ||
      !fracture_test::Check(between > 0, "n+ and n- tets meet along the crack") ||
      !fracture_test::Near("crack area (both sides)", crack, 2 * between, 1e-9))
    {
      return EXIT_FAILURE;
    }
  }

  vtkNew<vtkRenderWindow> window;
  window->SetSize(600, 300);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  vtkNew<vtkRenderer> before, after;
  before->SetViewport(0, 0, 0.5, 1);
  after->SetViewport(0.5, 0, 1, 1);
  for (vtkRenderer* r : { before.Get(), after.Get() })
  {
    r->SetBackground(1, 1, 1);
    window->AddRenderer(r);
  }
  auto sideBefore = [&](vtkIdType c) { return holds(mesh, c, node) ? 1 : 0; };
  Show(before, Piece(mesh, keep, sideBefore, normal, 0.0, 1), 0.95, 0.75, 0.3);
  Show(before, Piece(mesh, keep, sideBefore, normal, 0.0, 0), 0.6, 0.6, 0.6, true);
  Show(after, Piece(out, keep, side, normal, 0.04, 1), 0.85, 0.3, 0.25);
  Show(after, Piece(out, keep, side, normal, 0.04, -1), 0.3, 0.45, 0.85);
  Show(after, Piece(out, keep, side, normal, 0.0, 0), 0.6, 0.6, 0.6, true);
  before->GetActiveCamera()->SetFocalPoint(xn[0], xn[1], xn[2]);
  before->GetActiveCamera()->SetPosition(xn[0] + 0.3, xn[1] - 1.4, xn[2] + 0.9);
  before->GetActiveCamera()->SetViewUp(0, 0, 1);
  before->ResetCamera();
  before->GetActiveCamera()->Zoom(1.5);
  after->SetActiveCamera(before->GetActiveCamera());
  window->Render();
  return fracture_test::CompareWithBaseline(argc, argv, window, interactor);
}
