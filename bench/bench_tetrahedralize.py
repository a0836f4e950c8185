#!/usr/bin/env python3
"""vtkTetGenTetrahedralize against the `tetgen` program on the same surface and switches.

A unit sphere of about 20,000 triangles, switches pq1.414a0.0001, 3 repetitions each; prints
the minimum times, the tet counts and the ratio filter / program (target <= 1.10).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/bench_tetrahedralize.py
"""
import os
import subprocess
import tempfile
import time

from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOPLY import vtkPLYWriter

from fracture import vtkTetGenTetrahedralize

SWITCHES = "pq1.414a0.0001"
REPEATS = 3


def assert_same_numbers(ply, points):
    """The program parses the PLY's decimals into doubles: check they are our doubles."""
    with open(ply) as f:
        header = []
        while not header or header[-1] != "end_header":
            header.append(f.readline().strip())
        for i in range(points.GetNumberOfPoints()):
            xyz = tuple(float(v) for v in f.readline().split()[:3])
            if xyz != points.GetPoint(i):
                raise SystemExit(f"point {i}: the PLY holds {xyz}, the filter {points.GetPoint(i)}")


def main():
    sphere = vtkSphereSource()
    sphere.SetRadius(1.0)
    sphere.SetThetaResolution(101)
    sphere.SetPhiResolution(101)
    sphere.SetOutputPointsPrecision(0)  # single
    sphere.Update()
    surface = sphere.GetOutput()
    # The program reads the surface from an ASCII PLY, whose coordinates VTK writes as
    # floats: make the sphere in single precision so both mesh exactly the same numbers.
    points = surface.GetPoints()

    with tempfile.TemporaryDirectory() as tmp:
        ply = os.path.join(tmp, "sphere.ply")
        writer = vtkPLYWriter()
        writer.SetFileName(ply)
        writer.SetFileTypeToASCII()  # the tetgen program reads ASCII PLY
        writer.SetInputData(surface)
        writer.Write()
        assert_same_numbers(ply, points)

        program_times, program_tets = [], 0
        for _ in range(REPEATS):
            start = time.perf_counter()
            subprocess.run(["tetgen", "-" + SWITCHES + "Q", ply], check=True)
            program_times.append(time.perf_counter() - start)
            with open(os.path.join(tmp, "sphere.1.ele")) as ele:
                program_tets = int(ele.readline().split()[0])

    filter_times, filter_tets = [], 0
    for _ in range(REPEATS):
        tetgen = vtkTetGenTetrahedralize()
        tetgen.SetSwitches(SWITCHES)
        tetgen.SetInputData(surface)
        start = time.perf_counter()
        tetgen.Update()
        filter_times.append(time.perf_counter() - start)
        filter_tets = tetgen.GetOutput().GetNumberOfCells()

    f, p = min(filter_times), min(program_times)
    print(f"surface: {surface.GetNumberOfPolys()} triangles, switches {SWITCHES}, "
          f"best of {REPEATS}")
    print(f"{'':24}{'seconds':>10}{'tets':>10}")
    print(f"{'vtkTetGenTetrahedralize':24}{f:10.3f}{filter_tets:10d}")
    print(f"{'tetgen program':24}{p:10.3f}{program_tets:10d}")
    print(f"ratio filter / program: {f / p:.3f} (target <= 1.10)")
    bench_repair()


def bench_repair():
    """A scanned or exported part to repair: a sphere of about 100,000 triangles written as an
    STL writes it (three points of its own per triangle, exact copies) with 20 triangles
    missing (holes); Repair, then TetGen with its default switches. (With every copy moved by
    up to 1e-9 as well, TetGen 1.5 aborts on some resolutions, 180 for one; the filter then
    reports the crash as an error.)"""
    import random
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(224)
    sphere.SetPhiResolution(224)
    sphere.Update()
    source = sphere.GetOutput()
    rng = random.Random(1)
    points, cells = vtkPoints(), vtkCellArray()
    points.SetDataTypeToDouble()
    missing = set(rng.sample(range(source.GetNumberOfCells()), 20))
    for c in range(source.GetNumberOfCells()):
        if c in missing:
            continue
        ids = source.GetCell(c).GetPointIds()
        corners = []
        for k in range(ids.GetNumberOfIds()):
            x = source.GetPoint(ids.GetId(k))
            corners.append(points.InsertNextPoint(*x))
        cells.InsertNextCell(len(corners), corners)
    soup = vtkPolyData()
    soup.SetPoints(points)
    soup.SetPolys(cells)
    tetgen = vtkTetGenTetrahedralize()
    tetgen.SetInputData(soup)
    tetgen.RepairOn()
    start = time.perf_counter()
    tetgen.Update()
    seconds = time.perf_counter() - start
    report = tetgen.GetOutput().GetFieldData().GetArray("RepairReport")
    what = ", ".join(f"{report.GetComponentName(k)} {int(report.GetComponent(0, k))}"
                     for k in range(report.GetNumberOfComponents())) if report else "no report"
    print(f"repair + tetrahedralize: {soup.GetNumberOfPolys()} triangles "
          f"({points.GetNumberOfPoints()} points) -> {tetgen.GetOutput().GetNumberOfCells()} tets "
          f"in {seconds:.2f} s (target < 30 s); {what}")


if __name__ == "__main__":
    main()
