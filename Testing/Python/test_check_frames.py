"""fracture.frames (`python3 -m fracture check`), the viewer's check of a run's frames, on
frames whose answer is known: two unit cubes of 12 tets each (two pieces) overlapping by 0.1
along x have exactly two vertices inside the other cube, each 0.1 from its surface (0.1 median
surface edges, the cube faces' edges being 1 and their diagonals longer); moved 0.1 apart they
have none, and a flipped tet is counted as inverted; two tets whose ridges pass through each
other with every corner outside have no vertex inside, but points along their edges are."""
import numpy as np
import pytest
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
from vtkmodules.vtkFiltersSources import vtkCellTypeSource

from fracture import frames as check_frames
from fracture.cli import write_data


def unit_blocks(nx):
    """vtkCellTypeSource's tets of nx x 1 x 1 unit blocks, 12 a block: points, tets."""
    source = vtkCellTypeSource()
    source.SetCellType(10)  # VTK_TETRA
    source.SetBlocksDimensions(nx, 1, 1)
    source.SetOutputPrecision(1)
    source.Update()
    blocks = source.GetOutput()
    return (vtk_to_numpy(blocks.GetPoints().GetData()).astype(float),
            vtk_to_numpy(blocks.GetCells().GetConnectivityArray()).reshape(-1, 4).copy())


def tet_grid(world, tets, reference, fragment_id=None):
    grid = vtkUnstructuredGrid()
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(world, deep=1))
    grid.SetPoints(pts)
    for cell in tets:
        grid.InsertNextCell(10, 4, [int(i) for i in cell])
    array = numpy_to_vtk(reference, deep=1)
    array.SetName("ReferencePosition")
    grid.GetPointData().AddArray(array)
    if fragment_id is not None:
        ids = numpy_to_vtk(fragment_id, deep=1)
        ids.SetName("FragmentId")
        grid.GetCellData().AddArray(ids)
    return grid


def two_cubes(shift, flip_one=False):
    X, tets = unit_blocks(1)
    points = np.vstack([X, X + np.asarray(shift)])
    cells = np.vstack([tets, tets + len(X)])
    world = points.copy()
    if flip_one:  # a vertex of one tet mirrored through its opposite face's centroid
        a, b, c, d = cells[0]
        world[a] = 2.0 * (world[b] + world[c] + world[d]) / 3.0 - world[a]
    return tet_grid(world, cells, points)


def test_overlapping_cubes(tmp_path):
    path = str(tmp_path / "frame.vtu")
    write_data(two_cubes((0.9, 0.3, 0.2)), path)
    r = check_frames.check(path)
    assert r["pieces"] == 2 and r["largest"] == pytest.approx(0.5)
    assert r["inverted"] == 0
    # (0.9, 0.3, 0.2) of the second cube in the first, (1, 1, 1) of the first in the second.
    assert r["inside"] == 2
    assert r["deepest"] == pytest.approx(0.1, abs=1e-9)


def test_edge_through_edge(tmp_path):
    # Two tets, their ridges crossed at right angles 5 mm into each other with every corner
    # outside the other: no vertex inside, but each ridge's midpoint is inside the other tet,
    # 5 mm / sqrt(5) from its nearest face (the faces at each ridge slope 2:1).
    d = 0.005
    points = np.array([[-1, 0, 0], [1, 0, 0], [0, -0.5, 1], [0, 0.5, 1],
                       [0, -1, d], [0, 1, d], [-0.5, 0, d - 1], [0.5, 0, d - 1]], dtype=float)
    cells = np.array([[0, 2, 1, 3], [4, 6, 5, 7]])
    path = str(tmp_path / "frame.vtu")
    write_data(tet_grid(points, cells, points), path)
    r = check_frames.check(path)
    edges = [(a, b) for cell in cells for k, a in enumerate(cell) for b in cell[k + 1:]]
    median = np.median([np.linalg.norm(points[a] - points[b]) for a, b in edges])
    assert r["pieces"] == 2 and r["inverted"] == 0
    assert r["inside"] == 0 and r["deepest"] == 0.0
    assert r["edge_deepest"] == pytest.approx(d / np.sqrt(5.0) / median, rel=1e-9)


def test_apart_and_inverted(tmp_path):
    path = str(tmp_path / "frame.vtu")
    write_data(two_cubes((1.1, 0.0, 0.0)), path)
    r = check_frames.check(path)
    assert r["pieces"] == 2 and r["inside"] == 0 and r["deepest"] == 0.0
    write_data(two_cubes((1.1, 0.0, 0.0), flip_one=True), path)
    assert check_frames.check(path)["inverted"] >= 1


def test_knocked_out_pieces():
    # The second cube 2 along y (its centre at y = 2.5), its bottom at z = 0.
    grid = two_cubes((0.0, 2.0, 0.0))
    assert check_frames.knocked_out(grid, beyond=1.0, ground=-0.01) == (1, 1)
    assert check_frames.knocked_out(grid, beyond=1.0, ground=-0.1) == (1, 0)
    assert check_frames.knocked_out(grid, beyond=0.0, ground=-0.01) == (2, 2)
    assert check_frames.knocked_out(grid, beyond=3.0, ground=-0.01) == (0, 0)
    assert check_frames.piece_shares(grid) == pytest.approx([0.5, 0.5])
    assert check_frames.piece_shares(grid, share=0.6) == []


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


def cracked_box():
    """A 2 x 1 x 1 box of 24 tets cut along x = 1 into two pieces: the points of the interface
    copied for the second block, so that its faces there are a crack's two sides (coincident,
    opposite orientations). Returns its points, tets and fragment ids."""
    X, tets = unit_blocks(2)
    right = X[tets].mean(axis=1)[:, 0] > 1.0
    interface = np.nonzero(np.isclose(X[:, 0], 1.0))[0]
    copies = {int(p): len(X) + k for k, p in enumerate(interface)}
    points = np.vstack([X, X[interface]])
    for t in np.nonzero(right)[0]:
        tets[t] = [copies.get(int(p), int(p)) for p in tets[t]]
    return points, tets, right.astype(np.int64)


def write_frame(path, points, tets, fragment_id, reference=None):
    write_data(tet_grid(points, tets, points if reference is None else reference, fragment_id),
               path)
    return check_frames.check(path)


def test_remesher_invariants_hold_on_a_clean_crack(tmp_path):
    points, tets, ids = cracked_box()
    r = write_frame(str(tmp_path / "f.vtu"), points, tets, ids)
    assert r["pieces"] == 2 and r["faces_over_two"] == 0 and r["misoriented_twins"] == 0
    assert r["fragments_ok"] and r["smallest_volume"] > 0.0
    # The box's outer surface (10) without the crack's two sides, and its volume.
    assert r["outer_area"] == pytest.approx(10.0) and r["material_volume"] == pytest.approx(2.0)
    assert check_frames.broken_invariants(r, r) == []


def test_remesher_invariants_catch_what_breaks_them(tmp_path):
    points, tets, ids = cracked_box()
    path = str(tmp_path / "f.vtu")
    first = write_frame(path, points, tets, ids)
    # A tet twice: its faces in three tets, the volume grown.
    r = write_frame(path, points, np.vstack([tets, tets[:1]]), np.append(ids, ids[0]))
    broken = check_frames.broken_invariants(r, first)
    assert r["faces_over_two"] >= 1 and any("more than two tets" in b for b in broken)
    assert any("material volume" in b for b in broken)
    # FragmentId one number for two pieces.
    r = write_frame(path, points, tets, np.zeros_like(ids))
    assert not r["fragments_ok"]
    assert any("FragmentId" in b for b in check_frames.broken_invariants(r, first))
    # One copy of the crack's points moved in material space: its faces lose their twins, the
    # outer surface grows.
    reference = points.copy()
    reference[-1] += (0.05, 0.0, 0.0)
    r = write_frame(path, points, tets, ids, reference)
    assert r["outer_area"] > first["outer_area"] + 1e-3
    assert any("outer surface" in b for b in check_frames.broken_invariants(r, first))
    # A crack's side turned inside out (both twins facing the same way): misoriented.
    flipped = tets.copy()
    right = np.nonzero(ids == 1)[0]
    flipped[right] = flipped[right][:, [1, 0, 2, 3]]
    r = write_frame(path, points, flipped, ids)
    assert r["smallest_volume"] < 0.0 and r["misoriented_twins"] > 0
