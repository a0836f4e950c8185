#!/usr/bin/env python3
"""vtkElasticStress against vtkCellDerivatives (Green-Lagrange strain only) and a NumPy
vectorized F, E, S, Cauchy stress and eigh, on the same mesh of >= 2 million tets, for the
Sequential and the STDThread vtkSMPTools backends; also the cost of the separation tensor,
the filter's peak memory beyond its input and outputs, and the output write floor: the time
to allocate the default output arrays and write them once, without computing anything (fresh
pages fault in on first write), which bounds any filter with these outputs.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/bench_elastic_stress.py [--blocks N]

Each measurement runs in a fresh process (peak memory is per process); best of 3 runs.
"""
import argparse
import json
import os
import resource
import subprocess
import sys
import time

E, NU = 70e9, 0.22


def make_mesh(blocks):
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.vtkFiltersSources import vtkCellTypeSource
    src = vtkCellTypeSource()
    src.SetCellType(10)  # VTK_TETRA, 12 per block
    src.SetBlocksDimensions(blocks, blocks, blocks)
    src.SetOutputPrecision(1)
    src.Update()
    grid = src.GetOutput()
    X = vtk_to_numpy(grid.GetPoints().GetData())
    u = np.empty_like(X)  # a smooth, non-homogeneous field: bending plus twist
    u[:, 0] = 1e-3 * X[:, 1] * X[:, 2] / blocks
    u[:, 1] = 2e-3 * X[:, 0] * (1 + 0.1 * np.sin(X[:, 2]))
    u[:, 2] = -1e-3 * X[:, 0] * X[:, 1] / blocks
    a = numpy_to_vtk(u, deep=1)
    a.SetName("Displacement")
    grid.GetPointData().AddArray(a)
    grid.GetPointData().SetActiveVectors("Displacement")
    return grid


def peak_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def current_mb():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def run_one(method, backend, blocks, separation):
    """Runs in a child process; prints a JSON line."""
    from vtkmodules.vtkCommonCore import vtkSMPTools
    vtkSMPTools.SetBackend(backend)
    grid = make_mesh(blocks)
    tets = grid.GetNumberOfCells()
    input_mb = grid.GetActualMemorySize() / 1024.0
    before = current_mb()
    times = []
    out_mb = 0.0
    for _ in range(3):
        if method == "filter":
            from fracture import vtkElasticStress
            f = vtkElasticStress()
            f.SetYoungsModulus(E)
            f.SetPoissonRatio(NU)
            f.SetComputeSeparationTensor(separation)
            f.SetInputData(grid)
            t = time.perf_counter()
            f.Update()
            times.append(time.perf_counter() - t)
            out = f.GetOutput()
            out_mb = sum(a.GetActualMemorySize() for d in (out.GetCellData(), out.GetPointData())
                         for a in (d.GetArray(i) for i in range(d.GetNumberOfArrays()))
                         if a.GetName() != "Displacement") / 1024.0
            del f, out
        elif method == "reexecute":
            # One filter, the displacement changed between executions (a time series): the
            # filter writes into its previous output arrays. Its first execution is not timed.
            import numpy as np
            from fracture import vtkElasticStress
            from vtkmodules.util.numpy_support import vtk_to_numpy
            if not times:
                f = vtkElasticStress()
                f.SetYoungsModulus(E)
                f.SetPoissonRatio(NU)
                f.SetInputData(grid)
                f.Update()
            u = grid.GetPointData().GetArray("Displacement")
            vtk_to_numpy(u)[:] *= 1.001
            u.Modified()
            t = time.perf_counter()
            f.Update()
            times.append(time.perf_counter() - t)
        elif method == "cellderivatives":
            from vtkmodules.vtkFiltersGeneral import vtkCellDerivatives
            f = vtkCellDerivatives()
            f.SetVectorModeToPassVectors()
            f.SetTensorModeToComputeGreenLagrangeStrain()
            f.SetInputData(grid)
            t = time.perf_counter()
            f.Update()
            times.append(time.perf_counter() - t)
            del f
        elif method == "floor":
            times.append(write_floor(grid))
        elif method == "refloor":
            times.append(write_floor(grid, again=True))
        else:
            times.append(numpy_stress(grid))
    print(json.dumps({"tets": tets, "seconds": min(times), "threads":
                      vtkSMPTools.GetEstimatedNumberOfThreads(),
                      "extra_mb": peak_mb() - before - out_mb, "input_mb": input_mb,
                      "output_mb": out_mb}))


# The default outputs' components: cell F 9, E 6, S 6, sigma 6, principal 3 + 1 + 3, von Mises
# 1, det F 1; point NodalForce, TensileForce, CompressiveForce 3 each, SeparationTensor 6.
CELL_COMPONENTS, POINT_COMPONENTS = (9, 6, 6, 6, 3, 1, 3, 1, 1), (3, 3, 3, 6)


def write_floor(grid, again=False):
    """Seconds to allocate the default outputs and write them once: what any filter with these
    outputs pays before computing anything (memory bandwidth and first-touch page faults).
    Fresh anonymous memory advised for transparent huge pages where the kernel offers them, as
    vtkElasticStress allocates its large outputs. With `again`, the seconds of a second write
    into the same, already mapped memory (what a re-execution pays)."""
    import mmap
    import numpy as np
    t = time.perf_counter()
    blocks = []
    for components, tuples in ([(c, grid.GetNumberOfCells()) for c in CELL_COMPONENTS] +
                               [(c, grid.GetNumberOfPoints()) for c in POINT_COMPONENTS]):
        block = mmap.mmap(-1, 8 * components * tuples, flags=mmap.MAP_PRIVATE | mmap.MAP_ANONYMOUS)
        if hasattr(mmap, "MADV_HUGEPAGE"):
            block.madvise(mmap.MADV_HUGEPAGE)
        np.frombuffer(block, dtype=np.float64)[...] = 0.0  # one write, at memset speed
        blocks.append(block)
    seconds = time.perf_counter() - t
    if again:
        t = time.perf_counter()
        for block in blocks:
            np.frombuffer(block, dtype=np.float64)[...] = 1.0
        seconds = time.perf_counter() - t
    for block in blocks:
        block.close()
    return seconds


def numpy_stress(grid):
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    X = vtk_to_numpy(grid.GetPoints().GetData())
    u = vtk_to_numpy(grid.GetPointData().GetArray("Displacement"))
    conn = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    lam = E * NU / ((1 + NU) * (1 - 2 * NU))
    mu = E / (2 * (1 + NU))
    t = time.perf_counter()
    x = X + u
    Dm = np.stack([X[conn[:, k]] - X[conn[:, 0]] for k in (1, 2, 3)], axis=2)
    Ds = np.stack([x[conn[:, k]] - x[conn[:, 0]] for k in (1, 2, 3)], axis=2)
    F = Ds @ np.linalg.inv(Dm)
    Et = 0.5 * (np.transpose(F, (0, 2, 1)) @ F - np.eye(3))
    tr = np.trace(Et, axis1=1, axis2=2)
    S = lam * tr[:, None, None] * np.eye(3) + 2 * mu * Et
    J = np.linalg.det(F)
    sigma = F @ S @ np.transpose(F, (0, 2, 1)) / J[:, None, None]
    np.linalg.eigh(sigma)
    return time.perf_counter() - t


def child(*args):
    proc = subprocess.run([sys.executable, __file__, "--child", *map(str, args)],
                          capture_output=True, text=True, check=True,
                          env=dict(os.environ, VTK_SMP_BACKEND_IN_USE=args[1]))
    return json.loads(proc.stdout.strip().splitlines()[-1])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--blocks", type=int, default=56)  # 12 * 56^3 = 2.1 M tets
    parser.add_argument("--child", nargs=4)
    args = parser.parse_args()
    if args.child:
        method, backend, blocks, separation = args.child
        run_one(method, backend, int(blocks), separation == "True")
        return

    rows = {}
    for backend in ("Sequential", "STDThread"):
        for name, method, separation in (("vtkElasticStress (default outputs)", "filter", True),
                                         ("vtkElasticStress, no separation tensor", "filter", False),
                                         ("vtkElasticStress re-executed (new displacement)", "reexecute", True),
                                         ("vtkCellDerivatives (strain only)", "cellderivatives", False),
                                         ("NumPy (F, E, S, sigma, eigh)", "numpy", False),
                                         ("output write floor (no computation)", "floor", False),
                                         ("output rewrite floor (memory mapped)", "refloor", False)):
            if method in ("numpy", "floor", "refloor") and backend == "STDThread":
                continue  # neither uses vtkSMPTools
            rows[(backend, name)] = child(method, backend, args.blocks, separation)
    tets = next(iter(rows.values()))["tets"]
    print(f"mesh: {tets} tets (vtkCellTypeSource, {args.blocks}^3 blocks), best of 3")
    print(f"{'backend':11} {'threads':>7} {'method':48} {'M tets/s':>9} {'vs CellDerivatives':>19}")
    for backend in ("Sequential", "STDThread"):
        ref = rows[(backend, "vtkCellDerivatives (strain only)")]["seconds"]
        for (b, name), r in rows.items():
            if b != backend:
                continue
            print(f"{backend:11} {r['threads']:7d} {name:48} {tets / r['seconds'] / 1e6:9.2f} "
                  f"{ref / r['seconds']:18.2f}x")
    seq = rows[("Sequential", "vtkElasticStress (default outputs)")]
    par = rows[("STDThread", "vtkElasticStress (default outputs)")]
    noSep = rows[("Sequential", "vtkElasticStress, no separation tensor")]
    again = {b: rows[(b, "vtkElasticStress re-executed (new displacement)")] for b in ("Sequential", "STDThread")}
    print(f"speed-up STDThread / Sequential: {seq['seconds'] / par['seconds']:.2f}x, re-executed "
          f"{again['Sequential']['seconds'] / again['STDThread']['seconds']:.2f}x "
          f"(target >= 1.7x on 2 threads)")
    print(f"separation tensor cost: {seq['seconds'] - noSep['seconds']:.3f} s vs the rest "
          f"{noSep['seconds']:.3f} s (target: no more than the rest)")
    floor = rows[("Sequential", "output write floor (no computation)")]
    refloor = rows[("Sequential", "output rewrite floor (memory mapped)")]
    print(f"target one thread: >= 20x vtkCellDerivatives (>= 12 M tets/s); measured "
          f"{tets / seq['seconds'] / 1e6:.2f} M tets/s, re-executed "
          f"{tets / again['Sequential']['seconds'] / 1e6:.2f}; writing the default outputs alone "
          f"(no computation) runs at {tets / floor['seconds'] / 1e6:.2f} M tets/s "
          f"({tets / refloor['seconds'] / 1e6:.2f} into mapped memory)")
    for label, r in (("Sequential", seq), ("STDThread", par)):
        print(f"peak memory, {label}: input {r['input_mb']:.0f} MB + outputs {r['output_mb']:.0f} MB"
              f" + {r['extra_mb']:.0f} MB more ({100 * r['extra_mb'] / (r['input_mb'] + r['output_mb']):.1f} %,"
              f" target < 10 %)")


if __name__ == "__main__":
    main()
