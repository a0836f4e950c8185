"""A real solver in the tests: CalculiX (`ccx`, Debian's calculix-ccx) solves a notched bar
pulled at one end, meshed here with C3D8, C3D4 and C3D10 elements; its .frd result is read by
fracture.calculix. vtkElasticStress on CalculiX's displacements (small-strain law, the same
E and nu) gives, per element, the mean of CalculiX's own integration-point stresses (its .dat
file): for these affine elements the strain is linear (C3D4: constant) or its Gauss rule
symmetric, so that mean is the centre value. vtkFractureCriterion on CalculiX's nodal stress
`S` (components named SXX .. SZX) finds the peak at the notch, with the peak's value."""
import shutil
import subprocess
import sys

import numpy as np
import pytest
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkDataObject

from conftest import load_example
from fracture import vtkElasticStress, vtkFractureCriterion

example = load_example("calculix_notched_bar")
E, NU = example.E, example.NU


def _solve(tmp_path, kind):
    assert shutil.which("ccx"), "CalculiX (calculix-ccx, scripts/setup-debian.sh) is not installed"
    return example.solve(tmp_path, kind)


@pytest.mark.parametrize("kind", ["C3D8", "C3D4", "C3D10"])
def test_elastic_stress_matches_calculix(tmp_path, kind):
    grid, ccx = _solve(tmp_path, kind)
    stress = vtkElasticStress()
    stress.SetInputData(grid)
    stress.SetYoungsModulus(E)
    stress.SetPoissonRatio(NU)
    stress.SetMaterialLawToLinear()
    stress.Update()
    ours = vtk_to_numpy(stress.GetOutput().GetCellData().GetArray("CauchyStress"))
    scale = np.abs(ccx).max()
    error = np.abs(ours - ccx).max() / scale
    print(f"{kind}: {len(ccx)} elements, largest stress {scale:.5g}, our cell stresses within "
          f"{error:.2e} of CalculiX's (its .frd displacements have 6 digits)")
    assert scale > 100.0  # 0.01 over 12 units of steel: about 175 along the bar, more at the notch
    assert error < 2e-4


def test_criterion_finds_calculix_peak_at_the_notch(tmp_path):
    grid, _ = _solve(tmp_path, "C3D10")
    S = vtk_to_numpy(grid.GetPointData().GetArray("S")).astype(float)  # SXX SYY SZZ SXY SYZ SZX
    tensors = np.stack([[S[:, 0], S[:, 3], S[:, 5]], [S[:, 3], S[:, 1], S[:, 4]],
                        [S[:, 5], S[:, 4], S[:, 2]]]).transpose(2, 0, 1)
    s1 = np.linalg.eigvalsh(tensors)[:, -1]
    criterion = vtkFractureCriterion()
    criterion.SetInputData(grid)
    criterion.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "S")
    criterion.SetCriterionToMaxPrincipalStress()
    threshold = 0.8 * s1.max()
    criterion.SetThreshold(threshold)
    criterion.Update()
    assert criterion.GetWorstMargin() == pytest.approx(s1.max() - threshold, rel=1e-9)
    out = criterion.GetOutput()
    candidate = vtk_to_numpy(out.GetPointData().GetArray("FractureCandidate")).astype(bool)
    X = vtk_to_numpy(out.GetPoints().GetData())
    print(f"CalculiX peak max principal stress {s1.max():.5g}; {candidate.sum()} candidates at "
          f"x {X[candidate, 0].min():.2f} .. {X[candidate, 0].max():.2f}, z up to {X[candidate, 2].max():.2f}")
    # The candidates hug the notch root: x in [5, 7], at its bottom z = 2.
    assert candidate.sum() > 0
    assert X[candidate, 0].min() >= 4.0 and X[candidate, 0].max() <= 8.0
    assert np.abs(X[candidate, 2] - 2.0).max() <= 1.0


def test_command_line_reads_frd(tmp_path):
    _solve(tmp_path, "C3D4")
    run = subprocess.run([sys.executable, "-m", "fracture", "criterion", str(tmp_path / "bar.frd"),
                          "--tensor", "S", "--criterion", "max-principal", "--threshold", "150",
                          "--out", str(tmp_path / "tagged.vtu")], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "does not name its components" not in run.stderr  # SXX .. SZX are read by name


def test_example_renders_the_cracks_at_the_notch(tmp_path, display, baseline_dir, image_check):
    # Examples/calculix_notched_bar.py's picture (the README's): the bar coloured by
    # FractureMargin, red at the notch root where the candidates' crack planes stand across
    # the bar (their normals along x, the pull).
    grid, _ = _solve(tmp_path, "C3D10")
    criterion = example.tag(grid)
    candidate = vtk_to_numpy(criterion.GetOutput().GetPointData().GetArray("FractureCandidate"))
    normal = vtk_to_numpy(criterion.GetOutput().GetPointData().GetArray("FractureNormal"))
    assert np.abs(normal[candidate.astype(bool), 0]).min() > 0.9
    example.render(criterion, str(tmp_path / "notched_bar.png"))
    image_check(tmp_path / "notched_bar.png", baseline_dir / "TestCalculiXNotchedBar.png")
