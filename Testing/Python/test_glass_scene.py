"""The main job's scene, short: `simulate glass` for 2 ms from the command line. The slab
starts to crack under the ball, material volume is conserved across the splits, the frames
and the level sets are written, and the last frame's picture matches the baseline (VTK's
image comparison)."""
import json
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_glass_scene_short_run(tmp_path, display):
    from vtkmodules.vtkTestingRendering import vtkTesting
    out = tmp_path / "glass"
    result = subprocess.run(
        [sys.executable, "-m", "fracture", "simulate", "glass", "--out", str(out),
         "--end-time", "0.002", "--frame-interval", "0.0005"], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["fracture_events"] > 0
    assert summary["tets_final"] > summary["tets_initial"]
    assert abs(summary["simulated_time"] - 0.002) < 1e-5
    for name in ("glass.pvd", "glass.png", "glass.ogv", "glass.vdb"):
        assert (out / name).stat().st_size > 0

    # The last frame: the material volume of the 60 x 60 x 5 cm slab, exactly.
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(out / "glass" / "glass_4.vtu"))
    reader.Update()
    grid = reader.GetOutput()
    X = vtk_to_numpy(grid.GetPointData().GetArray("ReferencePosition"))
    c = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    volumes = np.linalg.det(np.stack([X[c[:, k]] - X[c[:, 0]] for k in (1, 2, 3)], axis=1)) / 6
    assert volumes.min() > 0
    assert volumes.sum() == pytest.approx(0.6 * 0.6 * 0.05, rel=1e-12)
    # The ball pushed the slab's middle down; the clamped rim did not move.
    x = vtk_to_numpy(grid.GetPoints().GetData())
    u = x - X
    middle = np.hypot(X[:, 0], X[:, 1]) < 0.05
    rim = (np.abs(X[:, 0]) > 0.28) | (np.abs(X[:, 1]) > 0.28)
    assert u[middle, 2].mean() < -1e-3
    assert np.abs(u[rim]).max() == 0.0

    png = vtkPNGReader()
    png.SetFileName(str(out / "glass.png"))
    png.Update()
    testing = vtkTesting()
    for arg in ("-V", str(ROOT / "Testing" / "Data" / "Baseline" / "TestGlassScene.png"),
                "-T", str(tmp_path)):
        testing.AddArgument(arg)
    assert testing.RegressionTest(png, 0.15) == vtkTesting.PASSED, f"see {tmp_path}"
