#!/usr/bin/env python3
"""vtkFractureCriterion against NumPy (eigh plus threshold) on 2 million cells with a
6-component cell stress tensor; Sequential and STDThread vtkSMPTools backends.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/bench_fracture_criterion.py
"""
import argparse
import time

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkSMPTools
from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkFiltersSources import vtkCellTypeSource

from fracture import vtkFractureCriterion


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--blocks", type=int, default=56)  # 12 * 56^3 = 2.1 M tets
    args = parser.parse_args()
    src = vtkCellTypeSource()
    src.SetCellType(10)
    src.SetBlocksDimensions(args.blocks, args.blocks, args.blocks)
    src.Update()
    grid = src.GetOutput()
    n = grid.GetNumberOfCells()
    rng = np.random.default_rng(1)
    s6 = rng.normal(0.0, 1e6, size=(n, 6))
    a = numpy_to_vtk(s6, deep=1)
    a.SetName("S")
    grid.GetCellData().AddArray(a)
    threshold = 1.5e6

    def numpy_run():
        t = time.perf_counter()
        A = np.empty((n, 3, 3))
        A[:, 0, 0], A[:, 1, 1], A[:, 2, 2] = s6[:, 0], s6[:, 1], s6[:, 2]
        A[:, 0, 1] = A[:, 1, 0] = s6[:, 3]
        A[:, 1, 2] = A[:, 2, 1] = s6[:, 4]
        A[:, 0, 2] = A[:, 2, 0] = s6[:, 5]
        w, v = np.linalg.eigh(A)
        margin = w[:, 2] - threshold
        fails = margin > 0
        normal = v[:, :, 2]
        return time.perf_counter() - t, int(fails.sum()), normal

    best_np, count_np = min(numpy_run()[:2] for _ in range(3))
    print(f"{n} cells, random symmetric stresses, max principal stress criterion, best of 3")
    print(f"{'method':42} {'threads':>7} {'M cells/s':>10} {'vs NumPy':>9}")
    print(f"{'NumPy eigh + threshold':42} {1:7d} {n / best_np / 1e6:10.2f} {1.0:8.2f}x")
    for backend in ("Sequential", "STDThread"):
        vtkSMPTools.SetBackend(backend)
        times = []
        for _ in range(3):
            f = vtkFractureCriterion()
            f.SetInputData(grid)
            f.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, "S")
            f.SetCriterionToMaxPrincipalStress()
            f.SetThreshold(threshold)
            t = time.perf_counter()
            f.Update()
            times.append(time.perf_counter() - t)
        fails = f.GetOutput().GetCellData().GetArray("CellFails")
        count = int(sum(fails.GetValue(i) for i in range(0, n, 1)))
        assert count == count_np, (count, count_np)
        best = min(times)
        label = f"vtkFractureCriterion ({backend}, with point tags)"
        print(f"{label:42} {vtkSMPTools.GetEstimatedNumberOfThreads():7d} {n / best / 1e6:10.2f} "
              f"{best_np / best:8.2f}x")
    print("target: >= 10x NumPy")


if __name__ == "__main__":
    main()
