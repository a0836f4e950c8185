"""vtkFractureSplit from Python and the command line: tetrahedralize -> stress -> criterion
-> split, chained through files as a user would."""
import json
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader

from fracture import vtkElasticStress, vtkFractureCriterion, vtkFractureSplit, vtkTetGenTetrahedralize
from fracture.cli import write_data


def volume(grid):
    X = vtk_to_numpy(grid.GetPoints().GetData())
    c = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    e = np.stack([X[c[:, k]] - X[c[:, 0]] for k in (1, 2, 3)], axis=1)
    return np.linalg.det(e).sum() / 6.0


def test_pipeline_splits_a_stretched_slab(tmp_path):
    tetgen = vtkTetGenTetrahedralize()
    from fracture import surfaces
    tetgen.SetInputData(surfaces.glass_slab())
    tetgen.SetRelativeMaxVolume(5e-4)
    tetgen.Update()
    slab = tetgen.GetOutput()
    X = vtk_to_numpy(slab.GetPoints().GetData())
    u = numpy_to_vtk(np.column_stack([1e-3 * X[:, 0], -2e-4 * X[:, 1], 0 * X[:, 2]]), deep=1)
    u.SetName("Displacement")
    slab.GetPointData().AddArray(u)
    stress = vtkElasticStress()
    stress.SetInputData(slab)
    stress.SetYoungsModulus(70e9)
    stress.SetPoissonRatio(0.2)
    criterion = vtkFractureCriterion()
    criterion.SetInputConnection(stress.GetOutputPort())
    criterion.SetCriterionToMaxPrincipalStress()
    criterion.SetInputArrayToProcess(0, 0, 0, 1, "CauchyStress")
    criterion.SetThreshold(1e6)
    split = vtkFractureSplit()
    split.SetInputConnection(criterion.GetOutputPort())
    split.SetMaxSplits(40)
    split.Update()
    out = split.GetOutput()
    assert split.GetNumberOfSplits() > 0
    assert abs(volume(out) - 0.5 * 0.5 * 0.02) < 1e-12 * 0.005
    for name in ("FragmentId",):
        assert out.GetCellData().GetArray(name) is not None
    for name in ("ReferencePosition", "Displacement", "FractureCandidate"):
        assert out.GetPointData().GetArray(name) is not None
    assert split.GetCrackSurface().GetNumberOfCells() > 0
    # Tets copy their parents' cell data: the Cauchy stress is uniform, so it stays uniform.
    cauchy = vtk_to_numpy(out.GetCellData().GetArray("CauchyStress"))
    assert np.ptp(cauchy[:, 0]) < 1e-6 * np.abs(cauchy[:, 0]).max()

    # The same through the command line, from the criterion's file.
    write_data(criterion.GetOutput(), str(tmp_path / "tagged.vtu"))
    proc = subprocess.run([sys.executable, "-m", "fracture", "split", str(tmp_path / "tagged.vtu"),
                           "--out", str(tmp_path / "pieces.vtu"), "--cracks",
                           str(tmp_path / "cracks.vtp"), "--max-splits", "40"],
                          capture_output=True, text=True, check=True)
    summary = json.loads(proc.stdout.strip().splitlines()[-1])
    assert summary["splits"] == split.GetNumberOfSplits()
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(str(tmp_path / "pieces.vtu"))
    r.Update()
    assert r.GetOutput().GetNumberOfCells() == out.GetNumberOfCells()
    c = vtkXMLPolyDataReader()
    c.SetFileName(str(tmp_path / "cracks.vtp"))
    c.Update()
    assert c.GetOutput().GetCellData().GetArray("CrackId") is not None


def tet_sizes(grid):
    """sqrt(6 / sum |grad N|^2) per tet (the remesher's size: the edge of a regular tet)."""
    X = vtk_to_numpy(grid.GetPointData().GetArray("ReferencePosition")) \
        if grid.GetPointData().GetArray("ReferencePosition") else vtk_to_numpy(grid.GetPoints().GetData())
    c = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    inverse = np.linalg.inv(np.stack([X[c[:, k]] - X[c[:, 0]] for k in (1, 2, 3)], axis=2))
    gradients = (inverse ** 2).sum(axis=(1, 2)) + (inverse.sum(axis=1) ** 2).sum(axis=1)
    return np.sqrt(6.0 / gradients)


def test_quality_bounds_reach_the_remesher(tmp_path):
    """The quality-aware snapping's bounds are the filter's: with the size bound the splits
    leave no tet under RefuseScore x MinimumSize of the median input tet; with both bounds off
    the plain 5 % snap cuts smaller ones; RefuseScore 1 refuses more nodes than 0."""
    tetgen = vtkTetGenTetrahedralize()
    from fracture import surfaces
    tetgen.SetInputData(surfaces.glass_slab())
    tetgen.SetRelativeMaxVolume(5e-4)
    tetgen.Update()
    slab = tetgen.GetOutput()
    median = np.median(tet_sizes(slab))
    rng = np.random.default_rng(3)
    n = slab.GetNumberOfPoints()
    for name, values in (("FractureCandidate", np.ones(n)),
                         ("FractureNormal", rng.normal(size=(n, 3))),
                         ("FractureMargin", rng.uniform(size=n))):
        array = numpy_to_vtk(values, deep=1)
        array.SetName(name)
        slab.GetPointData().AddArray(array)

    def split(**bounds):
        f = vtkFractureSplit()
        f.SetInputData(slab)
        f.SetMaxSplits(60)
        for key, value in bounds.items():
            getattr(f, "Set" + key)(value)
        f.Update()
        return f.GetNumberOfSplits(), tet_sizes(f.GetOutput()).min() / median

    splits, smallest = split()
    print(f"defaults: {splits} splits, smallest tet {smallest:.3f} of the median")
    assert splits > 20 and smallest >= 0.25 * 0.3 * (1 - 1e-9)
    loose_splits, loose_smallest = split(MinimumQuality=0.0, MinimumSize=0.0)
    print(f"no bounds: {loose_splits} splits, smallest tet {loose_smallest:.3f} of the median")
    assert loose_splits >= splits and loose_smallest < 0.5 * smallest
    strict, _ = split(RefuseScore=1.0)
    always, _ = split(RefuseScore=0.0)
    print(f"RefuseScore 1: {strict} splits, 0: {always}")
    assert strict < always

    # The command line passes the same bounds.
    write_data(slab, str(tmp_path / "tagged.vtu"))
    proc = subprocess.run([sys.executable, "-m", "fracture", "split", str(tmp_path / "tagged.vtu"),
                           "--out", str(tmp_path / "pieces.vtu"), "--max-splits", "60",
                           "--min-quality", "0", "--min-size", "0"],
                          capture_output=True, text=True, check=True)
    assert json.loads(proc.stdout.strip().splitlines()[-1])["splits"] == loose_splits
