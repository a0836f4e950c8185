"""vtkBrittleFractureSimulation as a VTK user meets it: a temporal source whose frames follow
free fall and land on the ground, a PVD index readable by VTK after every frame, a notched bar
pulled apart breaking in two at the notch, conservation across splits, bad input refused, and
the command line's summary."""
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline
from vtkmodules.vtkFiltersSources import vtkCellTypeSource
import xml.etree.ElementTree as ET

from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

from fracture import surfaces, vtkBrittleFractureSimulation, vtkTetGenTetrahedralize
from fracture.cli import write_data


def tet_blocks(nx, ny, nz, edge, lift=0.0):
    """nx x ny x nz blocks of 12 tets (vtkCellTypeSource) with the given block edge, raised by
    lift; returns the grid and its points (a copy)."""
    source = vtkCellTypeSource()
    source.SetCellType(10)  # VTK_TETRA
    source.SetBlocksDimensions(nx, ny, nz)
    source.SetOutputPrecision(1)
    source.Update()
    grid = source.GetOutput()
    X = vtk_to_numpy(grid.GetPoints().GetData()) * edge
    X[:, 2] += lift
    grid.GetPoints().SetData(numpy_to_vtk(X, deep=1))
    return grid, X


def block(n=3, size=0.06, lift=0.0):
    return tet_blocks(n, n, n, size / n, lift)[0]


def frames(pvd):
    """The times of a PVD's bodies (part 0), each file read back with VTK's reader."""
    times = []
    for entry in ET.parse(pvd).getroot().iter("DataSet"):
        if entry.get("part") == "0":
            reader = vtkXMLUnstructuredGridReader()
            reader.SetFileName(str(pvd.parent / entry.get("file")))
            reader.Update()
            assert reader.GetOutput().GetNumberOfCells() > 0
            times.append(round(float(entry.get("timestep")), 9))
    return times


def glass_like(sim):
    sim.SetYoungsModulus(1e8)
    sim.SetPoissonRatio(0.25)
    sim.SetDensity(2500.0)


def test_free_fall_frames_and_time_steps():
    sim = vtkBrittleFractureSimulation()
    sim.SetInputData(block(lift=1.0))
    glass_like(sim)
    sim.GroundOff()
    sim.SetEndTime(0.02)
    sim.SetFrameInterval(0.005)
    sim.UpdateInformation()
    times = sim.GetOutputInformation(0).Get(vtkStreamingDemandDrivenPipeline.TIME_STEPS())
    assert list(times) == [0.0, 0.005, 0.01, 0.015, 0.02]
    z0 = vtk_to_numpy(block(lift=1.0).GetPoints().GetData())[:, 2]
    for t in times:
        sim.UpdateTimeStep(t)
        out = sim.GetOutput()
        simulated = out.GetFieldData().GetArray("SimulationTime").GetValue(0)
        dt = out.GetFieldData().GetArray("TimeStep").GetValue(0)
        z = vtk_to_numpy(out.GetPoints().GetData())[:, 2]
        # symplectic Euler: z = z0 - g t^2 / 2 - g dt t / 2
        expected = -0.5 * 9.81 * simulated * (simulated + dt)
        assert abs(simulated - t) <= dt
        np.testing.assert_allclose(z - z0, expected, atol=1e-9)
        assert out.GetCellData().GetArray("FragmentId").GetRange() == (0.0, 0.0)
        assert out.GetCellData().GetArray("CauchyStress") is not None
    # Asking again for an earlier frame is served from the cache (no more steps).
    steps = sim.GetNumberOfSteps()
    sim.UpdateTimeStep(0.005)
    assert sim.GetNumberOfSteps() == steps


def dropped_block(end_time, frame_interval):
    """A damped glass-like block 2 cm above the ground."""
    sim = vtkBrittleFractureSimulation()
    sim.SetInputData(block(lift=0.02))
    glass_like(sim)
    sim.SetDampingPsi(2e4)
    sim.SetEndTime(end_time)
    sim.SetFrameInterval(frame_interval)
    return sim


def test_landing_and_pvd_written_frame_by_frame(tmp_path):
    sim = dropped_block(0.12, 0.03)
    pvd = tmp_path / "drop.pvd"
    sim.SetFileName(str(pvd))
    sim.UpdateTimeStep(0.03)
    assert frames(pvd) == [0.0, 0.03]  # valid after the frames asked for so far
    sim.UpdateTimeStep(0.12)  # the rest
    assert frames(pvd) == [0.0, 0.03, 0.06, 0.09, 0.12]
    z = vtk_to_numpy(sim.GetOutput().GetPoints().GetData())[:, 2]
    assert z.min() > -1e-4  # the ground held it
    assert z.min() < 1e-3  # and it came down onto it


def test_bad_input_is_refused():
    from vtkmodules.vtkCommonCore import vtkPoints
    sim = vtkBrittleFractureSimulation()
    sim.SetInputData(vtkUnstructuredGrid())
    assert sim.GetExecutive().Update() == 0  # an error, not a crash
    sim = vtkBrittleFractureSimulation()
    sim.SetInputData(block())
    sim.SetPoissonRatio(0.5)
    assert sim.GetExecutive().Update() == 0
    bad = block()
    X = vtk_to_numpy(bad.GetPoints().GetData()).copy()
    X[0, 0] = math.nan
    points = vtkPoints()
    points.SetData(numpy_to_vtk(X, deep=1))
    bad.SetPoints(points)
    sim = vtkBrittleFractureSimulation()
    sim.SetInputData(bad)
    assert sim.GetExecutive().Update() == 0


def test_impossible_removal_stretch_is_refused(update_errors):
    sim = vtkBrittleFractureSimulation()
    sim.SetInputData(block())
    sim.SetMaximumStretch(0.5)  # below 1: every tet would count as broken
    result, errors = update_errors(sim)
    assert result == 0
    assert any("maximum stretch must exceed 1" in e for e in errors), errors


def cell_centres_x(grid):
    X = vtk_to_numpy(grid.GetPoints().GetData())
    c = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    return X[c][:, :, 0].mean(axis=1)


def with_cell_array(grid, name, values):
    a = numpy_to_vtk(np.asarray(values, dtype=float), deep=1)
    a.SetName(name)
    grid.GetCellData().AddArray(a)
    return grid


def pulled_bar(toughness_of_x=None, grid=None, **properties):
    """A bar 20 x 2 x 2 blocks (or grid, a mesh of the same 20 x 2 x 2 cm bar), its ends fixed
    and pulled apart (Fixed + Velocity arrays); with toughness_of_x, a per-cell Toughness array
    from the cells' centres; properties: the filter's, by name (e.g. MinimumSize=0.0)."""
    if grid is None:
        grid, X = tet_blocks(20, 2, 2, 0.01)
    else:
        X = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    ends = (X[:, 0] < 1e-9) | (X[:, 0] > 0.2 - 1e-9)
    fixed = numpy_to_vtk(ends.astype(float), deep=1)
    fixed.SetName("Fixed")
    v = np.zeros_like(X)
    v[:, 0] = np.where(X[:, 0] < 0.1, -0.05, 0.05) * ends
    velocity = numpy_to_vtk(v, deep=1)
    velocity.SetName("Velocity")
    grid.GetPointData().AddArray(fixed)
    grid.GetPointData().AddArray(velocity)
    if toughness_of_x is not None:
        with_cell_array(grid, "Toughness", toughness_of_x(cell_centres_x(grid)))
    sim = vtkBrittleFractureSimulation()
    sim.SetInputData(grid)
    glass_like(sim)
    sim.SetDampingPsi(2000.0)
    sim.SetToughness(20.0)
    sim.GroundOff()
    sim.SetGravity(0, 0, 0)
    sim.SetEndTime(0.012)
    sim.SetFrameInterval(0.004)
    for name, value in properties.items():
        getattr(sim, "Set" + name)(value)
    sim.Update()
    return sim, grid


def test_stretched_bar_breaks_and_conserves_mass():
    sim, grid = pulled_bar()
    out = sim.GetOutput()
    assert sim.GetNumberOfFractureEvents() > 0
    assert sim.GetNumberOfFragments() >= 2
    # Split nodes are duplicated; the tets may all stay (a crack along existing faces).
    assert out.GetNumberOfPoints() > grid.GetNumberOfPoints()
    assert out.GetNumberOfCells() >= grid.GetNumberOfCells()
    R = vtk_to_numpy(out.GetPointData().GetArray("ReferencePosition"))
    c = vtk_to_numpy(out.GetCells().GetConnectivityArray()).reshape(-1, 4)
    e = np.stack([R[c[:, k]] - R[c[:, 0]] for k in (1, 2, 3)], axis=1)
    vols = np.linalg.det(e) / 6.0
    assert vols.min() > 0.0
    assert abs(vols.sum() - 0.2 * 0.02 * 0.02) < 1e-15
    cracks = sim.GetCrackSurface()
    assert cracks.GetNumberOfCells() > 0
    opening = vtk_to_numpy(cracks.GetCellData().GetArray("OpeningTime"))
    assert opening.min() > 0.0 and opening.max() <= sim.GetSimulatedTime()


def test_splits_in_time_keep_every_tet_above_a_quarter_of_the_median():
    """The simulation's remesher bounds (MinimumSize 0.5 and RefuseScore 0.5 by default,
    stricter than vtkFractureSplit's, since in time a small tet sets the step): no tet a split
    makes is under a quarter of the median input tet's size; with the bounds off the same pull
    cuts smaller ones."""
    from test_fracture_split import tet_sizes
    defaults = vtkBrittleFractureSimulation()
    assert (defaults.GetMinimumSize(), defaults.GetRefuseScore()) == (0.5, 0.5)
    # TetGen's bar, whose cracks cut tets (the block lattice's run along its faces).
    tetgen = vtkTetGenTetrahedralize()
    tetgen.SetInputData(surfaces.box((0.0, 0.0, 0.0), (0.2, 0.02, 0.02)))
    tetgen.SetRelativeMaxVolume(2e-3)
    tetgen.Update()
    sim, grid = pulled_bar(grid=tetgen.GetOutput())
    before = tet_sizes(grid)
    floor = min(0.25 * np.median(before), before.min())
    smallest = tet_sizes(sim.GetOutput()).min()
    loose, _ = pulled_bar(grid=tetgen.GetOutput(), MinimumSize=0.0, MinimumQuality=0.0)
    loose_smallest = tet_sizes(loose.GetOutput()).min()
    print(f"smallest tet over the median input tet: {smallest / np.median(before):.3f} with the "
          f"bounds, {loose_smallest / np.median(before):.3f} without")
    assert sim.GetNumberOfFractureEvents() > 0 and smallest >= floor * (1 - 1e-9)
    assert loose.GetNumberOfFractureEvents() > 0 and loose_smallest < floor


def crack_points_x(sim):
    """World x of the points of the crack faces."""
    cracks = sim.GetCrackSurface()
    used = vtk_to_numpy(cracks.GetPolys().GetConnectivityArray())
    return vtk_to_numpy(cracks.GetPoints().GetData())[used, 0]


def test_per_cell_toughness():
    # The right half unbreakable (cell array Toughness = inf there): every crack lies in the
    # left half, or on the nodes of the interface, whose toughness is the smaller of their tets'.
    sim, grid = pulled_bar(lambda x: np.where(x < 0.1, 20.0, np.inf))
    assert sim.GetNumberOfFractureEvents() > 0
    assert crack_points_x(sim).max() < 0.1 + 0.005  # world x: the ends moved 0.6 mm
    uniform, _ = pulled_bar()
    assert crack_points_x(uniform).max() > 0.1 + 0.005  # one toughness: cracks right too


def test_per_cell_materials_refused_when_impossible(update_errors):
    n = block().GetNumberOfCells()
    for name, value, message in (("Density", -1.0, "cell array Density holds -1"),
                                 ("PoissonRatio", 0.5, "cell array PoissonRatio holds 0.5"),
                                 ("Toughness", 0.0, "cell array Toughness holds 0"),
                                 ("YoungsModulus", math.nan, "cell array YoungsModulus holds nan")):
        values = np.full(n, {"Density": 2500.0, "PoissonRatio": 0.25, "Toughness": 10.0,
                             "YoungsModulus": 1e8}[name])
        values[n // 2] = value
        sim = vtkBrittleFractureSimulation()
        glass_like(sim)
        sim.SetInputData(with_cell_array(block(), name, values))
        result, errors = update_errors(sim)
        assert result == 0
        assert any(message in e and f"cell {n // 2}" in e for e in errors), (message, errors)


def test_same_input_same_bits():
    # Forces are gathered per node in a fixed order and the splits run in one thread: two
    # runs agree to the bit, here with the STDThread backend against Sequential.
    from vtkmodules.vtkCommonCore import vtkSMPTools
    first, _ = pulled_bar()
    a = vtk_to_numpy(first.GetOutput().GetPoints().GetData()).copy()
    previous = vtkSMPTools.GetBackend()
    vtkSMPTools.SetBackend("STDThread")
    try:
        second, _ = pulled_bar()
    finally:
        vtkSMPTools.SetBackend(previous)
    b = vtk_to_numpy(second.GetOutput().GetPoints().GetData())
    assert first.GetNumberOfFractureEvents() == second.GetNumberOfFractureEvents()
    assert a.shape == b.shape and np.array_equal(a, b)


def test_command_line_simulates_a_user_mesh(tmp_path):
    mesh = tmp_path / "cube.vtu"
    write_data(block(lift=0.01), str(mesh))
    out = tmp_path / "run"
    # As on a cluster node: no X server. The frames, summary.json and the level sets are
    # written all the same, the pictures skipped with one line.
    headless = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    result = subprocess.run(
        [sys.executable, "-m", "fracture", "simulate", str(mesh), "--out", str(out),
         "--end-time", "0.01", "--frame-interval", "0.005",
         "--lame", "2e7", "2e7", "--density", "2500", "--toughness", "1e9",
         "--snap-distance", "0.1", "--snap-angle", "0.2", "--min-step-fraction", "0.2",
         "--crack-speed", "100"],
        capture_output=True, text=True, env=headless)
    assert result.returncode == 0, result.stderr
    assert result.stderr.count("no pictures: DISPLAY is not set") == 1
    assert (out / "cube.vdb").stat().st_size > 0 and not (out / "cube.png").exists()
    summary = json.loads((out / "summary.json").read_text())
    assert summary["vdb"] == str(out / "cube.vdb")
    # A user's file starts from Table 1's glass; what the command line gives replaces it.
    assert summary["material"] == {"lambda": 2e7, "mu": 2e7, "phi": 0.0, "psi": 6760.0,
                                   "rho": 2500.0, "tau": 1e9}
    for key in ("tets_initial", "tets_final", "nodes_final", "fragments", "fracture_events",
                "steps", "simulated_time", "wall_time"):
        assert key in summary
    assert summary["tets_initial"] == summary["tets_final"] == 12 * 27
    assert summary["fragments"] == 1 and summary["fracture_events"] == 0
    assert abs(summary["simulated_time"] - 0.01) < 1e-4
    assert 0.0 <= summary["softened_volume_fraction"] <= 1.0
    assert (out / "cube.pvd").exists()


def test_wall_summary_counts_the_pieces_knocked_out(tmp_path):
    """The walls' summary.json counts the pieces knocked out behind them (fracture.frames'
    knocked_out, tested on cubes in test_check_frames.py): none in the first 3 ms; and every
    run's the shares of its pieces of at least 1 %."""
    out = tmp_path / "wall"
    result = subprocess.run(
        [sys.executable, "-m", "fracture", "simulate", "wall", "--out", str(out),
         "--end-time", "0.003", "--no-pictures"], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["knocked_out_1pct"] == 0 and summary["knocked_out_on_ground"] == 0
    # The pieces' shares, from the mesh's face connectivity, as the filter counts its own.
    shares = summary["fragment_shares_1pct"]
    assert len(shares) == summary["fragments_1pct"] and sum(shares) <= 1.0 + 1e-9
    assert shares[0] == pytest.approx(summary["largest_fragment_fraction"], abs=1e-4)


def test_command_line_reports_a_failed_run(tmp_path):
    """A run the filter refuses (an inverted tet) exits with 1 and still writes its summary,
    with the time it took (the output's share of it never negative)."""
    grid = block()
    cells = vtk_to_numpy(grid.GetCells().GetConnectivityArray())
    cells[[0, 1]] = cells[[1, 0]]  # the first tet turned inside out
    grid.GetCells().Modified()
    mesh = tmp_path / "inverted.vtu"
    write_data(grid, str(mesh))
    out = tmp_path / "run"
    result = subprocess.run(
        [sys.executable, "-m", "fracture", "simulate", str(mesh), "--out", str(out),
         "--end-time", "0.001", "--no-pictures"], capture_output=True, text=True)
    assert result.returncode == 1 and "inverted" in result.stderr, result.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["failed"] and summary["steps"] == 0
    assert summary["wall_time"] > 0.0 and summary["frames_and_output_seconds"] >= 0.0


def test_command_line_options_replace_a_scenes_own(tmp_path):
    out = tmp_path / "bowl"
    result = subprocess.run(
        [sys.executable, "-m", "fracture", "simulate", "bowl-1", "--out", str(out),
         "--end-time", "2e-5", "--no-pictures", "--max-volume", "1e-5",
         "--lame", "3e6", "4e6", "--damping", "100", "200", "--toughness", "20"],
        capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    summary = json.loads((out / "summary.json").read_text())
    # Given: lambda, mu, phi, psi, tau; kept: bowl-1's density (Table 1).
    assert summary["material"] == {"lambda": 3e6, "mu": 4e6, "phi": 100.0, "psi": 200.0,
                                   "rho": 1013.0, "tau": 20.0}


@pytest.mark.slow
def test_weaker_bowl_breaks_more():
    # The paper's Fig. 11 trend, short: a coarse bowl dropped at 5 m/s with Table 1's bowl
    # material, at the strongest (52.9) and the weakest (13.2) toughness, 3 ms.
    from fracture import scenes, surfaces, vtkTetGenTetrahedralize
    tetgen = vtkTetGenTetrahedralize()
    tetgen.SetInputData(scenes._moved(surfaces.bowl(arc_segments=4, segments=12), 0, 0, 0.001))
    tetgen.SetMaxVolume(5e-5)
    tetgen.SetRadiusEdgeRatio(1.5)
    tetgen.SetMinDihedralAngle(12)
    tetgen.Update()
    bowl = tetgen.GetOutput()
    velocity = numpy_to_vtk(np.tile([0.0, 0.0, -5.0], (bowl.GetNumberOfPoints(), 1)), deep=1)
    velocity.SetName("Velocity")
    bowl.GetPointData().AddArray(velocity)
    results = {}
    for tau in (52.9, 13.2):
        sim = vtkBrittleFractureSimulation()
        sim.SetInputData(bowl)
        m = scenes.BOWL
        sim.SetLameParameters(m["lam"], m["mu"])
        sim.SetDampingPhi(m["phi"])
        sim.SetDampingPsi(m["psi"])
        sim.SetDensity(m["rho"])
        sim.SetToughness(tau)
        sim.SetEndTime(0.003)
        sim.SetFrameInterval(0.003)
        sim.Update()
        results[tau] = (sim.GetNumberOfFractureEvents(), sim.GetNumberOfFragments())
    print("bowl drop (events, fragments):", results)
    assert results[13.2][0] > 3 * results[52.9][0]
    assert results[13.2][1] > results[52.9][1]


def test_column_settles_under_its_weight_with_table1_constants_as_printed():
    # A column on a clamped base, lambda = 0 (no lateral stress: a 1D bar, E = 2 mu), damped
    # near critically for its first mode, with the paper's strain convention switched on:
    # its top settles at rho g L^2 / (2 E), E from mu as entered (the convention changes only
    # how strains are reported). Linear elements are exact at the nodes for this 1D problem.
    length, rho, mu = 0.2, 1000.0, 1e6
    grid, X = tet_blocks(2, 2, 10, length / 10)
    sim = vtkBrittleFractureSimulation()
    sim.SetInputData(grid)
    sim.PaperStrainConventionOn()
    sim.SetLameParameters(0.0, mu)
    k = math.pi / (2 * length)  # first mode of a fixed-free bar
    sim.SetDampingPsi(rho * math.sqrt(2 * mu / rho) / k)  # gamma = psi k^2 / rho = omega_1
    sim.SetDensity(rho)
    sim.GroundOff()
    sim.FixNodesBelowOn()
    sim.SetFixedHeight(1e-9)
    sim.SetEndTime(0.05)
    sim.SetFrameInterval(0.05)
    sim.Update()
    top = X[:, 2] > length - 1e-9
    z = vtk_to_numpy(sim.GetOutput().GetPoints().GetData())[:, 2]
    settled = np.mean(z[top] - X[top, 2])
    expected = -rho * 9.81 * length ** 2 / (2 * 2 * mu)
    print("column: top moved", settled, "expected", expected, "in", sim.GetNumberOfSteps(), "steps")
    assert settled == pytest.approx(expected, rel=0.01)
    # Implicit damping: the step is elastic, not the viscous limit rho h^2 / (16 (2 psi)).
    assert sim.GetNumberOfSteps() < 1000


def test_abort_keeps_the_frames_and_the_next_request_goes_on():
    def run(abort_at=None):
        sim = dropped_block(0.06, 0.01)
        if abort_at is not None:
            fired = []

            def on_progress(caller, event):
                if caller.GetProgress() >= abort_at and not fired:
                    fired.append(caller.GetProgress())
                    caller.SetAbortExecute(1)  # as ParaView's abort button
            sim.AddObserver("ProgressEvent", on_progress)
        sim.UpdateTimeStep(0.06)
        return sim

    straight = run()
    aborted = run(abort_at=0.5)
    steps = aborted.GetNumberOfSteps()
    assert 0 < steps < straight.GetNumberOfSteps()  # it stopped on the way
    assert aborted.GetAbortExecute() == 0
    aborted.UpdateTimeStep(0.02)  # a frame before the abort: kept, no step taken
    assert aborted.GetNumberOfSteps() == steps
    assert aborted.GetOutput().GetFieldData().GetArray("SimulationTime").GetValue(0) == pytest.approx(0.02, abs=1e-4)
    aborted.UpdateTimeStep(0.06)  # goes on from where it stopped, to the same bits
    assert aborted.GetNumberOfSteps() == straight.GetNumberOfSteps()
    a = vtk_to_numpy(aborted.GetOutput().GetPoints().GetData())
    b = vtk_to_numpy(straight.GetOutput().GetPoints().GetData())
    assert np.array_equal(a, b)
