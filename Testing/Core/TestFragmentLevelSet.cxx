// Fragment level sets: the boundary of a cube of 6 tets is its 12 surface triangles; its
// level set holds the cube's volume within 2 % at a fine voxel, the smooth surface's area
// approaches 6 as the voxel shrinks, and two fragments get two boundaries; the fragments'
// volumes, masses, areas and centroids are the cubes'.
#include "FragmentLevelSet.h"
#include "KernelTest.h"

#include <cmath>

using fracture::LevelSetId;

namespace
{
double Area(const std::vector<double>& p, const std::vector<LevelSetId>& t)
{
  double area = 0.0;
  for (std::size_t i = 0; i < t.size(); i += 3)
  {
    const double* a = &p[3 * t[i]];
    const double* b = &p[3 * t[i + 1]];
    const double* c = &p[3 * t[i + 2]];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    area += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }
  return area;
}
}

int main()
{
  // Unit cube, corners x + 2y + 4z, six Kuhn tets (positive), plus a second cube at x + 2.
  std::vector<double> points;
  for (double dx : { 0.0, 2.0 })
  {
    for (int c = 0; c < 8; ++c)
    {
      points.insert(points.end(), { dx + (c & 1), double((c >> 1) & 1), double((c >> 2) & 1) });
    }
  }
  const LevelSetId kuhn[6][4] = { { 0, 1, 3, 7 }, { 0, 1, 5, 7 }, { 0, 2, 3, 7 }, { 0, 2, 6, 7 },
    { 0, 4, 5, 7 }, { 0, 4, 6, 7 } };
  std::vector<LevelSetId> tets, fragment;
  for (int cube = 0; cube < 2; ++cube)
  {
    for (const auto& t : kuhn)
    {
      LevelSetId v[4] = { t[0] + 8 * cube, t[1] + 8 * cube, t[2] + 8 * cube, t[3] + 8 * cube };
      // Orient positively.
      const double* p0 = &points[3 * v[0]];
      double e[3][3];
      for (int k = 0; k < 3; ++k)
      {
        for (int i = 0; i < 3; ++i)
        {
          e[k][i] = points[3 * v[k + 1] + i] - p0[i];
        }
      }
      const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
        e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
        e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
      if (det < 0)
      {
        std::swap(v[2], v[3]);
      }
      tets.insert(tets.end(), v, v + 4);
      fragment.push_back(cube);
    }
  }
  const auto boundaries = fracture::FragmentBoundaries(tets.data(), 12, fragment.data(), 2);
  // The measures of the two cubes, the second stretched to twice its length in x (its
  // material cube unchanged): volumes 1 and 2, masses density x 1, areas 6 and 10, centroids
  // at the cubes' centres, bounds the cubes'.
  {
    std::vector<double> stretched = points;
    for (std::size_t i = 24; i < stretched.size(); i += 3)
    {
      stretched[i] = 2.0 + 2.0 * (stretched[i] - 2.0);
    }
    std::vector<double> density(12, 3.0);
    std::fill(density.begin() + 6, density.end(), 5.0);
    const auto measured = fracture::MeasureFragments(
      stretched.data(), points.data(), tets.data(), 12, fragment.data(), 2, density.data(), 0.0);
    FRACTURE_CHECK(measured.size() == 2);
    FRACTURE_CHECK_NEAR(measured[0].Volume, 1.0, 1e-12);
    FRACTURE_CHECK_NEAR(measured[1].Volume, 2.0, 1e-12);
    FRACTURE_CHECK_NEAR(measured[0].Mass, 3.0, 1e-12);
    FRACTURE_CHECK_NEAR(measured[1].Mass, 5.0, 1e-12);
    FRACTURE_CHECK_NEAR(measured[0].Area, 6.0, 1e-12);
    FRACTURE_CHECK_NEAR(measured[1].Area, 10.0, 1e-12);
    FRACTURE_CHECK_NEAR(measured[1].Centroid[0], 3.0, 1e-12);
    FRACTURE_CHECK_NEAR(measured[1].Centroid[1], 0.5, 1e-12);
    FRACTURE_CHECK_NEAR(measured[1].Bounds[1], 4.0, 1e-12);
    FRACTURE_CHECK(measured[1].Triangles.size() == 3 * 12);
    const auto uniform = fracture::MeasureFragments(
      points.data(), points.data(), tets.data(), 12, fragment.data(), 2, nullptr, 7.0);
    FRACTURE_CHECK_NEAR(uniform[1].Mass, 7.0, 1e-12);
    FRACTURE_CHECK_NEAR(
      fracture::FragmentVoxelSize(uniform[0], 0.0, 0.1), 0.1 * std::sqrt(3.0), 1e-12);
    FRACTURE_CHECK(!fracture::TooSmall(uniform[0], 0.5) && fracture::TooSmall(uniform[0], 1.5));
  }
  // Turn the cubes 20 degrees about (1, 1, 1) so that no face lines up with the voxels.
  {
    const double a = 20.0 * M_PI / 180.0, c = std::cos(a), s = std::sin(a), k = 1 / std::sqrt(3.0);
    for (std::size_t i = 0; i < points.size(); i += 3)
    {
      const double x = points[i], y = points[i + 1], z = points[i + 2];
      const double dot = k * (x + y + z);
      const double cross[3] = { k * (z - y), k * (x - z), k * (y - x) };
      const double v[3] = { x, y, z };
      for (int j = 0; j < 3; ++j)
      {
        points[i + j] = v[j] * c + cross[j] * s + k * dot * (1 - c);
      }
    }
  }
  FRACTURE_CHECK(boundaries.size() == 2);
  FRACTURE_CHECK(boundaries[0].size() == 3 * 12 && boundaries[1].size() == 3 * 12);
  FRACTURE_CHECK_NEAR(Area(points, boundaries[0]), 6.0, 1e-12);

  double previousError = 1e300;
  for (double h : { 0.1, 0.05, 0.025, 0.0125 })
  {
    auto grid = fracture::TrianglesToLevelSet(points.data(), boundaries[0], h, 3.0);
    const double volume = fracture::InteriorVolume(*grid);
    std::vector<double> sp;
    std::vector<LevelSetId> st;
    fracture::LevelSetSurface(*grid, 0.0, sp, st);
    const double area = Area(sp, st);
    std::cout << "voxel " << h << ": volume " << volume << ", surface area " << area << ", "
              << grid->activeVoxelCount() << " active voxels\n";
    if (h < 0.05)
    {
      FRACTURE_CHECK_NEAR(volume, 1.0, 0.02);
    }
    FRACTURE_CHECK(std::abs(area - 6.0) <= previousError + 1e-3);
    previousError = std::abs(area - 6.0);
    FRACTURE_CHECK(grid->getGridClass() == openvdb::GRID_LEVEL_SET);
  }
  FRACTURE_CHECK(previousError < 0.02 * 6.0);
  FRACTURE_CHECK_NEAR(fracture::EstimateNarrowBandVoxels(6.0, 0.1, 3.0), 3600.0, 1e-9);
  return FRACTURE_TEST_RESULT();
}
