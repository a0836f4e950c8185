// Fragments as OpenVDB narrow-band level sets: the boundary triangles of each fragment of a
// tet mesh, their signed-distance grid, its interior volume and smooth surface. No VTK here;
// vtkFragmentLevelSet and vtkOpenVDBWriter call these.
#ifndef fracture_FragmentLevelSet_h
#define fracture_FragmentLevelSet_h

#include <openvdb/openvdb.h>

#include <cstdint>
#include <vector>

namespace fracture
{
using LevelSetId = std::int64_t;

// The boundary triangles (outward, 3 point ids each) of every fragment: the faces of its
// tets that no other tet of the same fragment shares. fragmentOfTet: 0 .. count-1.
std::vector<std::vector<LevelSetId>> FragmentBoundaries(const LevelSetId* tets,
  LevelSetId numberOfTets, const LevelSetId* fragmentOfTet, LevelSetId numberOfFragments);

// A fragment of a tet mesh: its boundary triangles (outward, ids into the points) and its
// measures in the configuration of those points.
struct Fragment
{
  LevelSetId Id = 0;                 // the caller's id (e.g. VTK's FragmentId value)
  std::vector<LevelSetId> Triangles; // boundary
  double Volume = 0.0;               // in the given (deformed) configuration
  double Mass = 0.0;                 // density x material volume
  double Centroid[3] = { 0, 0, 0 };  // mass weighted
  double Bounds[6] = { 1e300, -1e300, 1e300, -1e300, 1e300, -1e300 };
  double Area = 0.0;
};

// Every fragment's boundary, volume, area and bounds at `points` (3 per point), its mass from
// the material volume at `material` times the tet's density (tetDensity per tet, or `density`
// for all when null). fragmentOfTet: 0 .. numberOfFragments-1; the Ids stay 0.
std::vector<Fragment> MeasureFragments(const double* points, const double* material,
  const LevelSetId* tets, LevelSetId numberOfTets, const LevelSetId* fragmentOfTet,
  LevelSetId numberOfFragments, const double* tetDensity, double density);

// The voxel size of a fragment: absolute when given, else relative to its bounding diagonal.
double FragmentVoxelSize(const Fragment& f, double absolute, double relative);

// Whether a fragment is too small for a level set at voxel size h (or has no surface).
bool TooSmall(const Fragment& f, double h);

// Narrow-band voxels a surface of this area needs: area / voxel^2 * 2 * half band.
double EstimateNarrowBandVoxels(double area, double voxelSize, double halfBandVoxels);

// Signed distance (negative inside) of the closed triangle surface, voxel size `voxelSize`,
// `halfBandVoxels` voxels on each side of the surface.
openvdb::FloatGrid::Ptr TrianglesToLevelSet(const double* points,
  const std::vector<LevelSetId>& triangles, double voxelSize, double halfBandVoxels);

// Volume as the count of interior voxels times the voxel volume: inactive interior voxels
// and tiles count 1, active ones the fraction 1/2 - phi / h clamped to [0, 1].
double InteriorVolume(const openvdb::FloatGrid& grid);

// The zero isosurface as triangles (quads split), `adaptivity` in [0, 1].
void LevelSetSurface(const openvdb::FloatGrid& grid, double adaptivity, std::vector<double>& points,
  std::vector<LevelSetId>& triangles);

}

#endif
