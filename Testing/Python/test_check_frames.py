"""fracture.frames (`python3 -m fracture check`), the viewer's check of a run's frames, on
frames whose answer is known: two unit cubes of 12 tets each (two pieces) overlapping by 0.1
along x have exactly two vertices inside the other cube, each 0.1 from its surface (0.1 median
surface edges, the cube faces' edges being 1 and their diagonals longer); moved 0.1 apart they
have none, and a flipped tet is counted as inverted."""
import numpy as np
import pytest
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
from vtkmodules.vtkFiltersSources import vtkCellTypeSource

from fracture import frames as check_frames
from fracture.cli import write_data


def two_cubes(shift, flip_one=False):
    source = vtkCellTypeSource()
    source.SetCellType(10)  # VTK_TETRA: one block of 12 tets
    source.SetBlocksDimensions(1, 1, 1)
    source.SetOutputPrecision(1)
    source.Update()
    cube = source.GetOutput()
    X = vtk_to_numpy(cube.GetPoints().GetData()).astype(float)
    tets = vtk_to_numpy(cube.GetCells().GetConnectivityArray()).reshape(-1, 4)
    points = np.vstack([X, X + np.asarray(shift)])
    cells = np.vstack([tets, tets + len(X)])
    world = points.copy()
    if flip_one:  # a vertex of one tet mirrored through its opposite face's centroid
        a, b, c, d = cells[0]
        world[a] = 2.0 * (world[b] + world[c] + world[d]) / 3.0 - world[a]
    grid = vtkUnstructuredGrid()
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(world, deep=1))
    grid.SetPoints(pts)
    for cell in cells:
        grid.InsertNextCell(10, 4, [int(i) for i in cell])
    reference = numpy_to_vtk(points, deep=1)
    reference.SetName("ReferencePosition")
    grid.GetPointData().AddArray(reference)
    return grid


def test_overlapping_cubes(tmp_path):
    path = str(tmp_path / "frame.vtu")
    write_data(two_cubes((0.9, 0.3, 0.2)), path)
    r = check_frames.check(path)
    assert r["pieces"] == 2 and r["largest"] == pytest.approx(0.5)
    assert r["inverted"] == 0
    # (0.9, 0.3, 0.2) of the second cube in the first, (1, 1, 1) of the first in the second.
    assert r["inside"] == 2
    assert r["deepest"] == pytest.approx(0.1, abs=1e-9)


def test_apart_and_inverted(tmp_path):
    path = str(tmp_path / "frame.vtu")
    write_data(two_cubes((1.1, 0.0, 0.0)), path)
    r = check_frames.check(path)
    assert r["pieces"] == 2 and r["inside"] == 0 and r["deepest"] == 0.0
    write_data(two_cubes((1.1, 0.0, 0.0), flip_one=True), path)
    assert check_frames.check(path)["inverted"] >= 1


def test_bad_input_gives_a_clear_error(tmp_path):
    import subprocess
    import sys
    for target, text in ((tmp_path / "missing.pvd", None),
                         (tmp_path / "broken.pvd", "<VTKFile><Collection>")):
        if text is not None:
            target.write_text(text)
        run = subprocess.run([sys.executable, "-m", "fracture", "check", str(target)],
                             capture_output=True, text=True)
        assert run.returncode == 1
        assert "fracture check failed" in run.stderr and "Traceback" not in run.stderr
