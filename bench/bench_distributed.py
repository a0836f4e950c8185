#!/usr/bin/env python3
"""vtkElasticStress + vtkFractureCriterion on MPI pieces against one process, same mesh.

A block of about 2.1 million tets (vtkCellTypeSource, 56^3 blocks of 6 tets), a smooth
displacement; every rank keeps a slab of the cells (vtkExtractCells, split along x), and the
two filters run on its piece (UpdatePiece: the pieces add up the sums at the points they share,
Documentation/Distributed.md). Times are the slowest rank's, best of 3, the filters only (the
split is not timed); the one-process time is measured in the same run (rank 0 alone, the
whole mesh, before the pieces). Target: >= 1.7x on 2 ranks.

    OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \\
    PYTHONPATH=build/lib/python3/dist-packages mpiexec -n 2 pvbatch --symmetric \\
        bench/bench_distributed.py [--blocks N]
"""
import argparse
import time

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList
from vtkmodules.vtkFiltersCore import vtkExtractCells
from vtkmodules.vtkFiltersSources import vtkCellTypeSource
from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController

from fracture import vtkElasticStress, vtkFractureCriterion


def mesh(blocks):
    source = vtkCellTypeSource()
    source.SetCellType(10)  # VTK_TETRA
    source.SetBlocksDimensions(blocks, blocks, blocks)
    source.SetOutputPrecision(1)
    source.Update()
    grid = source.GetOutput()
    X = vtk_to_numpy(grid.GetPoints().GetData()) / blocks
    u = np.stack([1e-3 * X[:, 0] * X[:, 1], 5e-4 * X[:, 2] ** 2, -2e-4 * X[:, 0]], axis=1)
    array = numpy_to_vtk(np.ascontiguousarray(u), deep=1)
    array.SetName("Displacement")
    grid.GetPointData().AddArray(array)
    return grid


def run(grid, piece, pieces, repeats=3):
    best = float("inf")
    for _ in range(repeats):
        stress = vtkElasticStress()
        stress.SetInputData(grid)
        criterion = vtkFractureCriterion()
        criterion.SetInputConnection(stress.GetOutputPort())
        criterion.SetThreshold(1e3)
        controller = vtkMultiProcessController.GetGlobalController()
        if pieces > 1:
            controller.Barrier()
        start = time.perf_counter()
        criterion.UpdatePiece(piece, pieces, 0)
        seconds = time.perf_counter() - start
        if pieces > 1:  # the slowest piece
            mine, slowest = vtkDoubleArray(), vtkDoubleArray()
            mine.InsertNextValue(seconds)
            controller.AllReduce(mine, slowest, vtkCommunicator.MAX_OP)
            seconds = slowest.GetValue(0)
        best = min(best, seconds)
    return best


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--blocks", type=int, default=56)
    args = parser.parse_args()
    controller = vtkMultiProcessController.GetGlobalController()
    rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
    grid = mesh(args.blocks)
    serial = run(grid, 0, 1) if rank == 0 else 0.0
    # This rank's slab of cells along x.
    centres = vtk_to_numpy(grid.GetPoints().GetData())[
        vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)].mean(axis=1)[:, 0]
    mine = np.nonzero((centres * ranks // args.blocks).astype(int).clip(0, ranks - 1) == rank)[0]
    ids = vtkIdList()
    ids.SetNumberOfIds(len(mine))
    for k, c in enumerate(mine):
        ids.SetId(k, int(c))
    extract = vtkExtractCells()
    extract.SetInputData(grid)
    extract.SetCellList(ids)
    extract.Update()
    piece = extract.GetOutput()
    controller.Barrier()
    distributed = run(piece, rank, ranks)
    if rank == 0:
        n = grid.GetNumberOfCells()
        print(f"mesh: {n} tets; rank 0 holds {piece.GetNumberOfCells()} of them on {ranks} ranks")
        print(f"{'':34}{'seconds':>10}{'M tets/s':>10}")
        print(f"{'1 process, whole mesh':34}{serial:10.3f}{n / serial / 1e6:10.2f}")
        print(f"{f'{ranks} ranks, one piece each':34}{distributed:10.3f}{n / distributed / 1e6:10.2f}")
        print(f"speed-up {serial / distributed:.2f}x (target >= 1.7x on 2 ranks)")


if __name__ == "__main__":
    main()
