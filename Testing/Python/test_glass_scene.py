"""The main job's scene, short: `simulate glass` for 2 ms from the command line. The slab
starts to crack under the ball, material volume is conserved across the splits, the frames
and the level sets are written, and the last frame's picture matches the baseline: VTK's
image comparison and the tight colour one (conftest.image_check), paired with the numbers
the picture shows: the fragments (ids, volumes: the slab's colour is fragment 0's, the only
one of 1 % or more), the crack faces (on the mesh's boundary, their area) and the ball (its
radius, where it is, touching the slab)."""
import json
import subprocess
import sys

import numpy as np
import pytest
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader


@pytest.mark.slow
def test_glass_scene_short_run(tmp_path, display, baseline_dir, image_check):
    out = tmp_path / "glass"
    result = subprocess.run(
        [sys.executable, "-m", "fracture", "simulate", "glass", "--out", str(out),
         "--end-time", "0.002", "--frame-interval", "0.0005"], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["fracture_events"] > 0
    assert summary["tets_final"] > summary["tets_initial"]
    # The cracks' contact: its pair lists searched whole at first, then updated after splits.
    assert summary["contact_pair_searches"] >= 1
    assert summary["contact_pair_updates"] > summary["contact_pair_searches"]
    # The cracks under the ball leave pieces joined at single nodes, which come apart.
    assert summary["pinched_nodes"] > 0
    # The run stops at the first step past the end time.
    assert 0.002 <= summary["simulated_time"] < 0.002 + summary["time_step"]
    for name in ("glass.pvd", "glass.png", "glass_below.png", "glass.ogv", "glass.vdb"):
        assert (out / name).stat().st_size > 0
    # The view from below shows the slab (the ground once hid it: one flat grey picture).
    from vtkmodules.vtkIOImage import vtkPNGReader
    png = vtkPNGReader()
    png.SetFileName(str(out / "glass_below.png"))
    png.Update()
    pixels = vtk_to_numpy(png.GetOutput().GetPointData().GetScalars())[:, :3].astype(float)
    slab = np.abs(pixels - [205, 140, 95]).max(axis=1) < 40  # the body's orange, lit
    assert slab.mean() > 0.3

    # The last frame: the material volume of the 60 x 60 x 9 cm slab, exactly.
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(out / "glass" / "glass_4.vtu"))
    reader.Update()
    grid = reader.GetOutput()
    X = vtk_to_numpy(grid.GetPointData().GetArray("ReferencePosition"))
    c = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    volumes = np.linalg.det(np.stack([X[c[:, k]] - X[c[:, 0]] for k in (1, 2, 3)], axis=1)) / 6
    assert volumes.min() > 0
    assert volumes.sum() == pytest.approx(0.6 * 0.6 * 0.09, rel=1e-12)
    # The ball pushed the slab's middle down; the outer centimetre of the clamped 3 cm rim did
    # not move (a crack that reaches the rim adds free nodes on edges from it into the slab).
    x = vtk_to_numpy(grid.GetPoints().GetData())
    u = x - X
    middle = np.hypot(X[:, 0], X[:, 1]) < 0.05
    rim = (np.abs(X[:, 0]) > 0.29) | (np.abs(X[:, 1]) > 0.29)
    assert u[middle, 2].mean() < -1e-3
    assert np.abs(u[rim]).max() == 0.0

    # The fragments, coloured by FragmentId (fragment 0 in the palette's first colour): ids
    # 0 .. n - 1 for the summary's n, their volumes summing to the slab's, fragment 0 the
    # largest and the only one of 1 % or more (the one colour seen), the summary's and the
    # frame's largest fraction the volumes' own.
    fragment = vtk_to_numpy(grid.GetCellData().GetArray("FragmentId")).astype(int)
    n = summary["fragments"]
    assert n >= 1 and fragment.min() == 0 and fragment.max() == n - 1
    fraction = np.bincount(fragment, weights=volumes, minlength=n) / volumes.sum()
    assert (fraction > 0).all() and fraction.sum() == pytest.approx(1.0, rel=1e-12)
    assert fraction.argmax() == 0
    assert (fraction >= 0.01).sum() == summary["fragments_1pct"] == 1
    assert fraction[0] == pytest.approx(summary["largest_fragment_fraction"], rel=1e-9)
    field = grid.GetFieldData()
    assert field.GetArray("LargestFragmentFraction").GetValue(0) == pytest.approx(fraction[0], rel=1e-9)
    # The crack faces (drawn dark): triangles on the frame's points, two-sided (an even
    # number), each a face of exactly one tet (on the boundary of the cracked mesh), opened
    # during the run; their area.
    cracks = vtkXMLPolyDataReader()
    cracks.SetFileName(str(out / "glass" / "glass_cracks_4.vtp"))
    cracks.Update()
    crack = cracks.GetOutput()
    faces = vtk_to_numpy(crack.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    assert len(faces) > 0 and len(faces) % 2 == 0
    assert crack.GetNumberOfPoints() == grid.GetNumberOfPoints()
    tet_faces = {}
    for k in range(4):
        for f in np.sort(np.delete(c, k, axis=1), axis=1):
            tet_faces[tuple(f)] = tet_faces.get(tuple(f), 0) + 1
    crack_set = {tuple(f) for f in np.sort(faces, axis=1)}
    assert len(crack_set) == len(faces)
    # ... and the crack is exactly the cracked mesh's boundary off the slab's six faces (in
    # material coordinates, x, y = +-0.3 and z = 0.3, 0.39): nothing cracked is left out.
    def on_slab_face(f):
        p = X[list(f)]
        return any(np.abs(p[:, i] - v).max() < 1e-9
                   for i, values in ((0, (-0.3, 0.3)), (1, (-0.3, 0.3)), (2, (0.3, 0.39)))
                   for v in values)
    boundary = {f for f, count in tet_faces.items() if count == 1}
    assert crack_set == {f for f in boundary if not on_slab_face(f)}
    opening = vtk_to_numpy(crack.GetCellData().GetArray("OpeningTime"))
    assert opening.min() > 0 and opening.max() <= summary["simulated_time"] + 1e-12
    y = vtk_to_numpy(crack.GetPoints().GetData())
    area = 0.5 * np.linalg.norm(np.cross(y[faces[:, 1]] - y[faces[:, 0]],
                                         y[faces[:, 2]] - y[faces[:, 0]]), axis=1).sum()
    sheets = np.unique(vtk_to_numpy(crack.GetCellData().GetArray("CrackId"))).size
    reference_area = 0.5 * np.linalg.norm(np.cross(X[faces[:, 1]] - X[faces[:, 0]],
                                                   X[faces[:, 2]] - X[faces[:, 0]]), axis=1).sum()
    assert area > 0 and 1 <= sheets <= len(faces) // 2
    # The ball: 13.5 cm radius, above (0.02, 0.01), down from 0.526 m by less than its
    # 40 m/s would take it in 2 ms (the slab brakes it), touching the slab's top (no node
    # more than 2 % of its radius inside the ball or off it).
    balls = vtkXMLPolyDataReader()
    balls.SetFileName(str(out / "glass" / "glass_obstacle_4.vtp"))
    balls.Update()
    ball = vtk_to_numpy(balls.GetOutput().GetPoints().GetData())
    centre = (ball.min(axis=0) + ball.max(axis=0)) / 2
    radius = np.linalg.norm(ball - centre, axis=1)
    assert radius.min() == pytest.approx(0.135, rel=1e-5) and radius.max() == pytest.approx(0.135, rel=1e-5)
    assert centre[:2] == pytest.approx([0.02, 0.01], abs=1e-3)
    drop = 0.526 - centre[2]
    assert 0 < drop < 40.0 * summary["simulated_time"]
    gap = np.linalg.norm(x - centre, axis=1).min() / 0.135
    assert 0.98 < gap < 1.02
    print(f"glass at {summary['simulated_time']:.4g} s: {n} fragments, fractions "
          f"{np.array2string(fraction, precision=5)}; {len(faces)} crack faces in {sheets} sheets, "
          f"area {area:.5g} m^2 (both sides; {reference_area:.5g} in material coordinates); ball down {drop:.4g} m, nearest node "
          f"{gap:.4f} radii from its centre")

    image_check(out / "glass.png", baseline_dir / "TestGlassScene.png")
