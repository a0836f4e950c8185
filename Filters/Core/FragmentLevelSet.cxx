#include "FragmentLevelSet.h"

#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>

namespace fracture
{

std::vector<std::vector<LevelSetId>> FragmentBoundaries(const LevelSetId* tets,
  LevelSetId numberOfTets, const LevelSetId* fragmentOfTet, LevelSetId numberOfFragments)
{
  // Faces of positive tets, each outward: a face shared within a fragment is interior.
  static const int faces[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
  std::vector<std::map<std::array<LevelSetId, 3>, std::array<LevelSetId, 4>>> open(
    numberOfFragments);
  for (LevelSetId t = 0; t < numberOfTets; ++t)
  {
    const LevelSetId* v = tets + 4 * t;
    auto& fragment = open[fragmentOfTet[t]];
    for (const auto& f : faces)
    {
      std::array<LevelSetId, 3> key = { v[f[0]], v[f[1]], v[f[2]] };
      std::sort(key.begin(), key.end());
      auto [it, inserted] =
        fragment.emplace(key, std::array<LevelSetId, 4>{ v[f[0]], v[f[1]], v[f[2]], 1 });
      if (!inserted)
      {
        ++it->second[3];
      }
    }
  }
  std::vector<std::vector<LevelSetId>> result(numberOfFragments);
  for (LevelSetId f = 0; f < numberOfFragments; ++f)
  {
    for (const auto& entry : open[f])
    {
      if (entry.second[3] == 1)
      {
        result[f].insert(result[f].end(), entry.second.begin(), entry.second.begin() + 3);
      }
    }
  }
  return result;
}

std::vector<Fragment> MeasureFragments(const double* points, const double* material,
  const LevelSetId* tets, LevelSetId numberOfTets, const LevelSetId* fragmentOfTet,
  LevelSetId numberOfFragments, const double* tetDensity, double density)
{
  std::vector<Fragment> fragments(numberOfFragments);
  auto sixVolume = [](const double* x, const LevelSetId* v)
  {
    double e[3][3];
    for (int k = 0; k < 3; ++k)
    {
      for (int i = 0; i < 3; ++i)
      {
        e[k][i] = x[3 * v[k + 1] + i] - x[3 * v[0] + i];
      }
    }
    return e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
      e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
      e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
  };
  for (LevelSetId c = 0; c < numberOfTets; ++c)
  {
    Fragment& f = fragments[fragmentOfTet[c]];
    const LevelSetId* v = &tets[4 * c];
    const double volume = sixVolume(points, v) / 6.0;
    const double mass = (tetDensity ? tetDensity[c] : density) * sixVolume(material, v) / 6.0;
    f.Volume += volume;
    f.Mass += mass;
    for (int k = 0; k < 4; ++k)
    {
      const double* x = &points[3 * v[k]];
      for (int i = 0; i < 3; ++i)
      {
        f.Centroid[i] += 0.25 * mass * x[i];
        f.Bounds[2 * i] = std::min(f.Bounds[2 * i], x[i]);
        f.Bounds[2 * i + 1] = std::max(f.Bounds[2 * i + 1], x[i]);
      }
    }
  }
  std::vector<std::vector<LevelSetId>> boundaries =
    FragmentBoundaries(tets, numberOfTets, fragmentOfTet, numberOfFragments);
  for (std::size_t i = 0; i < fragments.size(); ++i)
  {
    Fragment& f = fragments[i];
    for (double& c : f.Centroid)
    {
      c /= f.Mass > 0.0 ? f.Mass : 1.0;
    }
    f.Triangles = std::move(boundaries[i]);
    for (std::size_t t = 0; t < f.Triangles.size(); t += 3)
    {
      const double* a = &points[3 * f.Triangles[t]];
      const double* b = &points[3 * f.Triangles[t + 1]];
      const double* c = &points[3 * f.Triangles[t + 2]];
      const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
      f.Area += 0.5 *
        std::sqrt(std::pow(u[1] * w[2] - u[2] * w[1], 2) + std::pow(u[2] * w[0] - u[0] * w[2], 2) +
          std::pow(u[0] * w[1] - u[1] * w[0], 2));
    }
  }
  return fragments;
}

double FragmentVoxelSize(const Fragment& f, double absolute, double relative)
{
  if (absolute > 0.0)
  {
    return absolute;
  }
  const double dx = f.Bounds[1] - f.Bounds[0], dy = f.Bounds[3] - f.Bounds[2],
               dz = f.Bounds[5] - f.Bounds[4];
  return relative * std::sqrt(dx * dx + dy * dy + dz * dz);
}

bool TooSmall(const Fragment& f, double h)
{
  const double extent =
    std::max({ f.Bounds[1] - f.Bounds[0], f.Bounds[3] - f.Bounds[2], f.Bounds[5] - f.Bounds[4] });
  return f.Triangles.empty() || !(h > 0.0) || extent < h;
}

double EstimateNarrowBandVoxels(double area, double voxelSize, double halfBandVoxels)
{
  return area / (voxelSize * voxelSize) * 2.0 * halfBandVoxels;
}

openvdb::FloatGrid::Ptr TrianglesToLevelSet(const double* points,
  const std::vector<LevelSetId>& triangles, double voxelSize, double halfBandVoxels)
{
  static std::once_flag initialized;
  std::call_once(initialized, [] { openvdb::initialize(); });
  // OpenVDB wants the points in index space of the transform, numbered compactly.
  std::map<LevelSetId, std::uint32_t> local;
  std::vector<openvdb::Vec3s> xyz;
  std::vector<openvdb::Vec3I> tris;
  tris.reserve(triangles.size() / 3);
  for (std::size_t i = 0; i < triangles.size(); i += 3)
  {
    openvdb::Vec3I t;
    for (int k = 0; k < 3; ++k)
    {
      auto [it, inserted] = local.emplace(triangles[i + k], static_cast<std::uint32_t>(xyz.size()));
      if (inserted)
      {
        const double* p = points + 3 * triangles[i + k];
        xyz.emplace_back(p[0] / voxelSize, p[1] / voxelSize, p[2] / voxelSize);
      }
      t[k] = it->second;
    }
    tris.push_back(t);
  }
  openvdb::math::Transform::Ptr transform =
    openvdb::math::Transform::createLinearTransform(voxelSize);
  std::vector<openvdb::Vec4I> quads;
  openvdb::tools::QuadAndTriangleDataAdapter<openvdb::Vec3s, openvdb::Vec3I> mesh(xyz, tris);
  openvdb::FloatGrid::Ptr grid = openvdb::tools::meshToVolume<openvdb::FloatGrid>(
    mesh, *transform, static_cast<float>(halfBandVoxels), static_cast<float>(halfBandVoxels));
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  return grid;
}

double InteriorVolume(const openvdb::FloatGrid& grid)
{
  // Inactive values are the signed background: wholly inside or outside. An active voxel
  // counts for the fraction of it inside, 1/2 - phi / h clamped to [0, 1], so a surface
  // through voxel centres counts half of them (no half-voxel bias).
  const double h = grid.voxelSize()[0];
  double inside = 0.0;
  for (auto it = grid.cbeginValueAll(); it; ++it)
  {
    const double fraction = it.isValueOn()
      ? std::min(1.0, std::max(0.0, 0.5 - static_cast<double>(*it) / h))
      : (*it < 0.0f ? 1.0 : 0.0);
    inside += fraction * static_cast<double>(it.getVoxelCount());
  }
  return inside * h * h * h;
}

void LevelSetSurface(const openvdb::FloatGrid& grid, double adaptivity, std::vector<double>& points,
  std::vector<LevelSetId>& triangles)
{
  std::vector<openvdb::Vec3s> xyz;
  std::vector<openvdb::Vec3I> tris;
  std::vector<openvdb::Vec4I> quads;
  openvdb::tools::volumeToMesh(grid, xyz, tris, quads, 0.0, adaptivity);
  points.clear();
  for (const auto& p : xyz)
  {
    points.insert(points.end(), { double(p[0]), double(p[1]), double(p[2]) });
  }
  // volumeToMesh winds its faces clockwise seen from outside: flip to VTK's outward order.
  triangles.clear();
  for (const auto& t : tris)
  {
    triangles.insert(triangles.end(), { LevelSetId(t[0]), LevelSetId(t[2]), LevelSetId(t[1]) });
  }
  for (const auto& q : quads)
  {
    triangles.insert(triangles.end(),
      { LevelSetId(q[0]), LevelSetId(q[2]), LevelSetId(q[1]), LevelSetId(q[0]), LevelSetId(q[3]),
        LevelSetId(q[2]) });
  }
}

}
