// The crack remesher on a box of Kuhn-subdivided cubes: a crack along a lattice plane makes
// two fragments of the right volumes, a single node makes a crack face inside one fragment,
// a tilted plane at the surface gives surface edges two points, snapping avoids slivers,
// separate cracks are separate crack sheets (both sides of one crack sharing its sheet),
// random splits keep every invariant, the side-of-plane one of each split included, and pieces
// that touch only at a node or along an edge come apart there.
#include "FractureSplit.h"
#include "KernelTest.h"
#include "KuhnBox.h"
#include "SplitInvariants.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>
#include <random>
#include <set>
#include <string>

using fracture::FractureSplit;
using Id = FractureSplit::Id;

namespace
{
// n^3 unit cubes in Kuhn tets.
FractureSplit Box(int n)
{
  const fracture_test::KuhnBox box(n, n, n);
  return FractureSplit(box.Points, box.Points, box.Tets);
}

Id Node(int n, int i, int j, int k)
{
  return Id(i + (n + 1) * (j + (n + 1) * k));
}

// A random node of the mesh and a random unit normal (uniform on the sphere).
Id RandomSplit(const FractureSplit& mesh, std::mt19937& random, double normal[3])
{
  const Id node = std::uniform_int_distribution<Id>(0, mesh.GetNumberOfPoints() - 1)(random);
  std::normal_distribution<double> g(0.0, 1.0);
  double length = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    normal[i] = g(random);
    length += normal[i] * normal[i];
  }
  for (int i = 0; i < 3; ++i)
  {
    normal[i] /= std::sqrt(length);
  }
  return node;
}

bool Valid(const FractureSplit& mesh, double volume, double area, double floor)
{
  fracture_test::MeshMeasures m;
  const std::string problem = fracture_test::Measure(mesh, m);
  if (!problem.empty())
  {
    std::cerr << "invariant broken: " << problem << "\n";
    return false;
  }
  bool ok = true;
  if (!(m.MinVolume > floor))
  {
    std::cerr << "a tet has volume " << m.MinVolume << " (floor " << floor << ")\n";
    ok = false;
  }
  if (std::abs(m.Volume - volume) > 1e-12 * volume || std::abs(m.SurfaceArea - area) > 1e-12 * area)
  {
    std::cerr << "volume " << m.Volume << " (expected " << volume << "), surface " << m.SurfaceArea
              << " (expected " << area << ")\n";
    ok = false;
  }
  return ok;
}
}

int main()
{
  const int n = 4;
  const double volume = n * n * n, area = 6.0 * n * n;
  const double tetVolume = 1.0 / 6.0;

  // Every node of the lattice plane x = 2, normal x: two fragments of volume 32.
  {
    FractureSplit mesh = Box(n);
    for (int k = 0; k <= n; ++k)
    {
      for (int j = 0; j <= n; ++j)
      {
        const double normal[3] = { 1, 0, 0 };
        FRACTURE_CHECK(mesh.Split(Node(n, 2, j, k), normal));
      }
    }
    FRACTURE_CHECK(mesh.GetNumberOfTets() == 6 * n * n * n); // the plane cuts no tet
    std::vector<Id> fragment;
    FRACTURE_CHECK(mesh.ComputeFragments(fragment) == 2);
    double v[2] = { 0, 0 };
    const std::vector<double>& X = mesh.GetMaterialPoints();
    for (Id t = 0; t < mesh.GetNumberOfTets(); ++t)
    {
      const Id* p = &mesh.GetTets()[4 * t];
      const double cx = (X[3 * p[0]] + X[3 * p[1]] + X[3 * p[2]] + X[3 * p[3]]) / 4;
      FRACTURE_CHECK((cx < 2) == (fragment[t] == fragment[0]));
      v[fragment[t]] += tetVolume;
    }
    FRACTURE_CHECK_NEAR(v[0], 32.0, 1e-12);
    FRACTURE_CHECK_NEAR(v[1], 32.0, 1e-12);
    fracture_test::MeshMeasures m;
    FRACTURE_CHECK(fracture_test::Measure(mesh, m).empty());
    FRACTURE_CHECK_NEAR(m.CrackArea, 2.0 * n * n, 1e-12); // both sides of the 4 x 4 plane
    FRACTURE_CHECK(Valid(mesh, volume, area, 0.99 * tetVolume));
  }

  // A single interior node: a crack inside one fragment, with faces on both sides.
  {
    FractureSplit mesh = Box(n);
    const double normal[3] = { 1, 0, 0 };
    FRACTURE_CHECK(mesh.Split(Node(n, 2, 2, 2), normal));
    std::vector<Id> fragment;
    FRACTURE_CHECK(mesh.ComputeFragments(fragment) == 1);
    fracture_test::MeshMeasures m;
    FRACTURE_CHECK(fracture_test::Measure(mesh, m).empty());
    FRACTURE_CHECK(m.CrackFaces > 0 && m.CrackFaces % 2 == 0);
    FRACTURE_CHECK(mesh.GetNumberOfPoints() == (n + 1) * (n + 1) * (n + 1) + 1);
    FRACTURE_CHECK(Valid(mesh, volume, area, 0.99 * tetVolume));
    // A plane that leaves everything on one side splits nothing.
    FractureSplit corner = Box(n);
    const double diagonal[3] = { 1 / std::sqrt(3.0), 1 / std::sqrt(3.0), 1 / std::sqrt(3.0) };
    FRACTURE_CHECK(!corner.Split(Node(n, 0, 0, 0), diagonal));
  }

  // Crack sheets: two interior nodes on the planes x = 1 and x = 4 of a 6^3 box make two
  // separate cracks, two sheets; the two sides of each share their sheet. Then a neighbour
  // of the first node on its plane extends that crack: still two sheets.
  {
    const int m = 6;
    FractureSplit mesh = Box(m);
    const double normal[3] = { 1, 0, 0 };
    FRACTURE_CHECK(mesh.Split(Node(m, 1, 3, 3), normal));
    FRACTURE_CHECK(mesh.Split(Node(m, 4, 3, 3), normal));
    auto checkSheets = [&mesh](std::size_t expectedFaces)
    {
      std::vector<Id> faces;
      std::vector<char> isCrack;
      mesh.ComputeBoundary(faces, isCrack);
      std::vector<Id> crackFaces;
      for (std::size_t f = 0; f < isCrack.size(); ++f)
      {
        if (isCrack[f])
        {
          crackFaces.push_back(static_cast<Id>(f));
        }
      }
      FRACTURE_CHECK(crackFaces.size() == expectedFaces);
      const std::vector<Id> sheet = mesh.CrackSheets(faces, crackFaces);
      FRACTURE_CHECK(sheet.size() == crackFaces.size());
      // Per plane (x = 1, x = 4) and side (face normal -x, +x): the sheets seen there.
      std::set<Id> seen[2][2];
      const std::vector<double>& X = mesh.GetMaterialPoints();
      for (std::size_t c = 0; c < crackFaces.size(); ++c)
      {
        const Id* p = &faces[3 * crackFaces[c]];
        const double ab[2] = { X[3 * p[1] + 1] - X[3 * p[0] + 1],
          X[3 * p[1] + 2] - X[3 * p[0] + 2] };
        const double ac[2] = { X[3 * p[2] + 1] - X[3 * p[0] + 1],
          X[3 * p[2] + 2] - X[3 * p[0] + 2] };
        const double normalX = ab[0] * ac[1] - ab[1] * ac[0];
        seen[X[3 * p[0]] > 2.5 ? 1 : 0][normalX > 0 ? 1 : 0].insert(sheet[c]);
      }
      // Numbered in order of first appearance, the first face's sheet is 0.
      FRACTURE_CHECK(!sheet.empty() && sheet[0] == 0);
      for (int plane = 0; plane < 2; ++plane)
      {
        FRACTURE_CHECK(seen[plane][0].size() == 1 && seen[plane][0] == seen[plane][1]);
      }
      FRACTURE_CHECK(*seen[0][0].begin() != *seen[1][0].begin());
      FRACTURE_CHECK(*std::max_element(sheet.begin(), sheet.end()) == 1);
    };
    // Each node's crack: the 6 triangles of the lattice plane that hold it, on both sides; the
    // neighbour shares 2 of its 6 with the first node.
    checkSheets(2 * 2 * 6);
    FRACTURE_CHECK(mesh.Split(Node(m, 1, 4, 3), normal));
    checkSheets(2 * (6 + 4 + 6));
  }

  // the surface there, the edge gets two points, and the tet falls into two pieces.
  {
    FractureSplit one({ 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 },
      { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 }, { 0, 1, 2, 3 });
    const double normal[3] = { std::sqrt(0.5), -std::sqrt(0.5), 0.0 };
    FRACTURE_CHECK(one.Split(0, normal));
    FRACTURE_CHECK(one.GetNumberOfTets() == 2);
    FRACTURE_CHECK(one.GetNumberOfPoints() == 4 + 1 + 1 + 1); // edge point, its twin, node copy
    std::vector<Id> fragment;
    FRACTURE_CHECK(one.ComputeFragments(fragment) == 2);
    FRACTURE_CHECK(Valid(one, 1.0 / 6.0, 1.5 + std::sqrt(3.0) / 2, 0.1 / 6.0));
  }

  // A tilted plane through a node on the surface cuts tets and their neighbours get the
  // edge points (here every cut surface edge also has tets without the node: no twins).
  {
    FractureSplit mesh = Box(n);
    const double s = 1.0 / std::sqrt(1.0 + 0.3 * 0.3 + 0.2 * 0.2);
    const double normal[3] = { s, 0.3 * s, 0.2 * s };
    FRACTURE_CHECK(mesh.Split(Node(n, 2, 2, 0), normal));
    Id surfaceTwins = 0, edgePoints = 0;
    for (Id p = mesh.GetNumberOfOriginalPoints(); p < mesh.GetNumberOfPoints(); ++p)
    {
      const auto& o = mesh.GetOrigins()[p];
      edgePoints += o.B >= 0 ? 1 : 0;
      surfaceTwins += (o.B < 0 && mesh.GetOrigins()[o.A].B >= 0) ? 1 : 0;
    }
    FRACTURE_CHECK(edgePoints > 0);
    FRACTURE_CHECK(surfaceTwins == 0);
    FRACTURE_CHECK(mesh.GetNumberOfTets() > 6 * n * n * n);
    FRACTURE_CHECK(Valid(mesh, volume, area, 0.0));
  }

  // Snapping: a plane 1 % of an edge away from a lattice vertex snaps onto it, no sliver.
  {
    FractureSplit mesh = Box(n);
    // Through (2,2,2), nearly containing (3,2,2)... tilted by 0.01 rad about z.
    const double normal[3] = { std::sin(0.01), std::cos(0.01), 0.0 };
    FRACTURE_CHECK(mesh.Split(Node(n, 2, 2, 2), normal));
    FRACTURE_CHECK(Valid(mesh, volume, area, 0.99 * tetVolume));
    FRACTURE_CHECK(mesh.GetNumberOfTets() == 6 * n * n * n); // everything snapped: no cut
  }

  // The size bound: every Kuhn tet of a unit cube has size sqrt(6 / sum |grad N|^2) = 1
  // (Dm^-1 = [[1,-1,0],[0,1,-1],[0,0,1]]: 5 from its rows, 1 from its column sums). The same
  // random splits with and without MinimumSize: with it, far fewer tets end up smaller than
  // MinimumSize times that (nested cuts no longer shrink tets, and the step, without end).
  {
    FRACTURE_CHECK_NEAR(Box(n).GetReferenceSize(), 1.0, 1e-14);
    FRACTURE_CHECK_NEAR(Box(n).GetTetSize(5), 1.0, 1e-14);
    Id small[2] = { 0, 0 };
    for (int bounded = 0; bounded < 2; ++bounded)
    {
      FractureSplit mesh = Box(n);
      fracture::SplitOptions options;
      options.MinimumQuality = 0.0;
      options.MinimumSize = bounded ? 0.3 : 0.0;
      std::mt19937 random(7);
      for (int trial = 0; trial < 150; ++trial)
      {
        double normal[3];
        const Id node = RandomSplit(mesh, random, normal);
        const fracture_test::SplitPlane plane =
          fracture_test::BeforeSplit(mesh, node, normal, options, options.SnapAngle);
        const bool split = mesh.Split(node, normal, options);
        const std::string side = fracture_test::CheckSplitSides(mesh, plane, split);
        if (!side.empty())
        {
          std::cerr << side << " (random split " << trial << ", size bound " << bounded << ")\n";
          ++fracture_test::Failures();
          break;
        }
      }
      FRACTURE_CHECK(Valid(mesh, volume, area, 1e-9 * tetVolume));
      for (Id t = 0; t < mesh.GetNumberOfTets(); ++t)
      {
        small[bounded] += mesh.GetTetSize(t) < 0.3;
      }
    }
    std::cout << "tets smaller than 0.3 after 150 random splits: " << small[0]
              << " without the size bound, " << small[1] << " with it\n";
    FRACTURE_CHECK(small[0] > 20 && 4 * small[1] < small[0]);

    // With every default (quality and size bounds, the plane turned within the snap angle
    // when no snap distance suffices, cuts refused below a quarter of either bound) the same
    // splits make no tet thinner than 0.25 * 0.2 nor smaller than 0.25 * 0.3.
    FractureSplit mesh = Box(n);
    std::mt19937 random(7);
    double worstQuality = 1.0, worstSize = 1.0;
    int splits = 0;
    for (int trial = 0; trial < 150; ++trial)
    {
      double normal[3];
      const Id node = RandomSplit(mesh, random, normal);
      splits += mesh.Split(node, normal);
      for (Id t : mesh.GetReshapedTets())
      {
        worstQuality = std::min(worstQuality, mesh.GetTetQuality(t));
        worstSize = std::min(worstSize, mesh.GetTetSize(t));
      }
    }
    std::cout << splits << " splits with the defaults: worst new tet quality " << worstQuality
              << ", size " << worstSize << "\n";
    FRACTURE_CHECK(splits > 100);
    FRACTURE_CHECK(worstQuality >= 0.05 && worstSize >= 0.075);
  }

  // Pinched nodes: two tets touching at one point, or along one edge, come apart there (one
  // copy per point they share, the lower tet keeping the original); tets sharing a face do not.
  {
    auto oriented = [](std::vector<double> X, std::vector<Id> tets)
    {
      for (std::size_t t = 0; t < tets.size() / 4; ++t)
      {
        double e[3][3];
        for (int c = 0; c < 3; ++c)
        {
          for (int i = 0; i < 3; ++i)
          {
            e[c][i] = X[3 * tets[4 * t + c + 1] + i] - X[3 * tets[4 * t] + i];
          }
        }
        const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
          e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
          e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
        if (det < 0.0)
        {
          std::swap(tets[4 * t + 1], tets[4 * t + 2]);
        }
      }
      return FractureSplit(X, X, tets);
    };
    auto shared = [](const FractureSplit& mesh)
    {
      std::set<Id> a(mesh.GetTets().begin(), mesh.GetTets().begin() + 4);
      return std::count_if(mesh.GetTets().begin() + 4, mesh.GetTets().begin() + 8,
        [&](Id p) { return a.count(p) > 0; });
    };
    const std::vector<double> X = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0,
      -1 };
    FractureSplit point = oriented(X, { 0, 1, 2, 3, 0, 4, 5, 6 }); // at point 0
    FRACTURE_CHECK(point.SeparatePinchedNodes({ 0, 1, 2, 3, 4, 5, 6 }).size() == 1);
    FRACTURE_CHECK(shared(point) == 0 && point.GetNumberOfPoints() == 8);
    FRACTURE_CHECK(point.GetCanonical(7) == 0 && point.GetTets()[0] == 0);
    FractureSplit edge = oriented(X, { 0, 3, 1, 2, 0, 3, 4, 5 }); // along the edge 0-3
    FRACTURE_CHECK(edge.SeparatePinchedNodes({ 0, 3 }).size() == 2 && shared(edge) == 0);
    FractureSplit face = oriented(X, { 0, 1, 2, 3, 0, 1, 2, 6 }); // the face 0-1-2
    FRACTURE_CHECK(face.SeparatePinchedNodes({ 0, 1, 2, 3, 6 }).empty() && shared(face) == 3);
    std::vector<Id> fragment;
    FRACTURE_CHECK(point.ComputeFragments(fragment) == 2 && face.ComputeFragments(fragment) == 1);
    // Random splits, each followed by the separation of the pinched nodes among its tets'
    // points: every invariant holds, and no node joins pieces only at itself afterwards.
    FractureSplit mesh = Box(n);
    std::mt19937 random(99);
    std::size_t pinched = 0;
    int splits = 0;
    for (int trial = 0; trial < 300; ++trial)
    {
      double normal[3];
      const Id node = RandomSplit(mesh, random, normal);
      std::vector<Id> around; // the points of the node's tets before, of the tets reshaped
      for (Id t : mesh.GetPointTets(node))
      {
        around.insert(around.end(), &mesh.GetTets()[4 * t], &mesh.GetTets()[4 * t] + 4);
      }
      if (!mesh.Split(node, normal))
      {
        continue;
      }
      ++splits;
      for (Id t : mesh.GetReshapedTets())
      {
        around.insert(around.end(), &mesh.GetTets()[4 * t], &mesh.GetTets()[4 * t] + 4);
      }
      std::vector<Id> copies; // and every copy of those points (across older cracks)
      for (Id p : around)
      {
        const std::vector<Id>& c = mesh.GetCopies(mesh.GetCanonical(p));
        copies.insert(copies.end(), c.begin(), c.end());
      }
      around.insert(around.end(), copies.begin(), copies.end());
      std::sort(around.begin(), around.end());
      around.erase(std::unique(around.begin(), around.end()), around.end());
      pinched += mesh.SeparatePinchedNodes(around).size();
      if (!Valid(mesh, volume, area, 1e-9 * tetVolume))
      {
        std::cerr << "after split " << trial << " and its pinched nodes\n";
        ++fracture_test::Failures();
        break;
      }
    }
    std::vector<Id> all(mesh.GetNumberOfPoints());
    std::iota(all.begin(), all.end(), Id{ 0 });
    const std::size_t left = mesh.SeparatePinchedNodes(all).size();
    std::cout << splits << " random splits: " << pinched << " pinched nodes separated, " << left
              << " left" << std::endl;
    FRACTURE_CHECK(left == 0);
  }

  // Random splits, invariants after every one.
  {
    FractureSplit mesh = Box(n);
    std::mt19937 random(2024);
    int splits = 0;
    fracture_test::SideStatistics sides;
    for (int trial = 0; trial < 400; ++trial)
    {
      double normal[3];
      const Id node = RandomSplit(mesh, random, normal);
      const fracture::SplitOptions defaults;
      const fracture_test::SplitPlane plane =
        fracture_test::BeforeSplit(mesh, node, normal, defaults, defaults.SnapAngle);
      const bool split = mesh.Split(node, normal);
      splits += split ? 1 : 0;
      const std::string side = fracture_test::CheckSplitSides(mesh, plane, split, &sides);
      if (!side.empty() || !Valid(mesh, volume, area, 1e-9 * tetVolume))
      {
        std::cerr << side << " after split " << trial << "\n";
        ++fracture_test::Failures();
        break;
      }
    }
    std::vector<Id> fragment;
    std::cout << splits << " random splits: " << mesh.GetNumberOfTets() << " tets, "
              << mesh.GetNumberOfPoints() << " points, " << mesh.ComputeFragments(fragment)
              << " fragments; sides of the plane after each: " << sides.CopyTets
              << " tets took the copy, " << sides.NodeTets << " kept the node, "
              << sides.WrongSideVertices
              << " of their vertices on the other side, each one a snap could put on the plane "
                 "(the farthest "
              << sides.WorstWrongSide << " mean edges off), " << sides.CrackFaces
              << " new crack faces, " << sides.EdgePoints << " edge points on the plane to "
              << sides.WorstOnPlane << " mean edges (plane found in " << sides.PlaneFound
              << " splits, turned at most " << sides.LargestTurn << " rad), "
              << sides.CentroidsOnPlusSide << " copy tets with the centroid at d > 0\n";
    FRACTURE_CHECK(splits > 100);
    FRACTURE_CHECK(sides.Splits == splits && sides.CrackFaces > 0);
  }
  return FRACTURE_TEST_RESULT();
}
