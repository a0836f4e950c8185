#!/usr/bin/env python3
"""Fragment level sets (OpenVDB, vtkFragmentLevelSet) against VTK's way of voxelising a
surface: vtkImplicitPolyDataDistance sampled with vtkSampleFunction on a vtkImageData at the
same voxel size over each fragment's bounding box. The fragments: the bundled bowl,
tetrahedralized and split at random nodes along random planes (fixed seed), as a stand-in
for the bowl scene's final frame until the simulation lands.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/bench_fragment_level_set.py
"""
import time

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkFiltersCore import vtkImplicitPolyDataDistance
from vtkmodules.vtkFiltersCore import vtkThreshold
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkImagingHybrid import vtkSampleFunction

from fracture import surfaces, vtkFractureSplit, vtkFragmentLevelSet, vtkTetGenTetrahedralize


def fragments_of_bowl():
    tetgen = vtkTetGenTetrahedralize()
    tetgen.SetInputData(surfaces.bowl())
    tetgen.SetRelativeMaxVolume(5e-4)
    tetgen.Update()
    grid = tetgen.GetOutput()
    rng = np.random.default_rng(3)
    n = grid.GetNumberOfPoints()
    cand = (rng.random(n) < 0.3).astype(np.uint8)
    normal = rng.normal(size=(n, 3))
    normal /= np.linalg.norm(normal, axis=1)[:, None]
    for name, values in (("FractureCandidate", cand), ("FractureNormal", normal),
                         ("FractureMargin", rng.random(n))):
        a = numpy_to_vtk(np.ascontiguousarray(values), deep=1)
        a.SetName(name)
        grid.GetPointData().AddArray(a)
    split = vtkFractureSplit()
    split.SetInputData(grid)
    split.Update()
    return split.GetOutput(), split.GetNumberOfFragments()


def vtk_way(grid, fragments, h):
    """Seconds and voxels: dense distance samples over every fragment's bounding box."""
    seconds, voxels = 0.0, 0
    for f in range(fragments):
        th = vtkThreshold()
        th.SetInputData(grid)
        th.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, "FragmentId")
        th.SetLowerThreshold(f - 0.5)
        th.SetUpperThreshold(f + 0.5)
        surf = vtkDataSetSurfaceFilter()
        surf.SetInputConnection(th.GetOutputPort())
        surf.Update()
        pd = surf.GetOutput()
        b = pd.GetBounds()
        dims = [max(2, int(np.ceil((b[2 * i + 1] - b[2 * i]) / h)) + 1) for i in range(3)]
        start = time.perf_counter()
        distance = vtkImplicitPolyDataDistance()
        distance.SetInput(pd)
        sample = vtkSampleFunction()
        sample.SetImplicitFunction(distance)
        sample.SetModelBounds(b)
        sample.SetSampleDimensions(dims)
        sample.ComputeNormalsOff()
        sample.Update()
        seconds += time.perf_counter() - start
        voxels += dims[0] * dims[1] * dims[2]
    return seconds, voxels


def main():
    grid, fragments = fragments_of_bowl()
    print(f"bowl: {grid.GetNumberOfCells()} tets, {fragments} fragments")
    print(f"{'voxel (m)':>10} {'method':44} {'seconds':>9} {'voxels':>11} {'M voxels/s':>11}")
    for h in (0.004, 0.002):
        ls = vtkFragmentLevelSet()
        ls.SetInputData(grid)
        ls.SetVoxelSize(h)
        start = time.perf_counter()
        ls.Update()
        vdb_seconds = time.perf_counter() - start
        t_vtk, n_vtk = vtk_way(grid, fragments, h)
        print(f"{h:10.4f} {'vtkFragmentLevelSet (level sets + surfaces)':44} {vdb_seconds:9.3f} "
              f"{'':>11} {'':>11}")
        print(f"{h:10.4f} {'vtkImplicitPolyDataDistance on vtkImageData':44} {t_vtk:9.3f} "
              f"{n_vtk:11d} {n_vtk / t_vtk / 1e6:11.2f}")
        print(f"{'':10} ratio VTK / OpenVDB: {t_vtk / vdb_seconds:.1f}x (target >= 20x)")


if __name__ == "__main__":
    main()
