"""vtkFractureCriterion on another solver's stresses (Data/plate_with_hole_S.vtu, Kirsch's
plate with a hole, hexahedra, a 6-component `S` array) and on hand-made fields."""
import math

import numpy as np
import pytest
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand
from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

from fracture import vtkFractureCriterion

SIGMA, A = 1.0e6, 0.01
POINTS, CELLS = vtkDataObject.FIELD_ASSOCIATION_POINTS, vtkDataObject.FIELD_ASSOCIATION_CELLS


@pytest.fixture(scope="module")
def plate(data_dir_module):
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(str(data_dir_module / "plate_with_hole_S.vtu"))
    r.Update()
    return r.GetOutput()


@pytest.fixture(scope="module")
def data_dir_module():
    import os
    import pathlib
    return pathlib.Path(os.environ.get("FRACTURE_DATA_DIR",
                                       pathlib.Path(__file__).parents[2] / "Data"))


def run(data, association, name, criterion, threshold, **extra):
    f = vtkFractureCriterion()
    f.SetInputData(data)
    if name:
        f.SetInputArrayToProcess(0, 0, 0, association, name)
    getattr(f, "SetCriterionTo" + criterion)()
    f.SetThreshold(threshold)
    for key, value in extra.items():
        getattr(f, "Set" + key)(value)
    assert f.GetExecutive().Update() == 1
    return f


@pytest.mark.parametrize("association", [POINTS, CELLS])
def test_kirsch_plate_cracks_at_the_hole_edge_across_the_load(plate, association):
    # The peak, 3 SIGMA, is at (0, +-A): threshold 2.6 SIGMA keeps only its neighbourhood.
    f = run(plate, association, "S", "MaxPrincipalStress", 2.6 * SIGMA)
    out = f.GetOutput()
    X = vtk_to_numpy(out.GetPoints().GetData())
    cand = vtk_to_numpy(out.GetPointData().GetArray("FractureCandidate")).astype(bool)
    normal = vtk_to_numpy(out.GetPointData().GetArray("FractureNormal"))
    margin = vtk_to_numpy(out.GetPointData().GetArray("FractureMargin"))
    assert cand.sum() > 0 and f.GetNumberOfCandidates() == cand.sum()
    r = np.hypot(X[cand, 0], X[cand, 1])
    angle = np.degrees(np.abs(np.arctan2(np.abs(X[cand, 1]), X[cand, 0]) - math.pi / 2))
    assert r.max() < 1.6 * A, "candidates hug the hole"
    assert angle.max() < 25, "candidates sit across the load, at (0, +-A)"
    assert np.abs(normal[cand, 0]).min() > 0.95, "the crack plane is normal to the load"
    # Nodal stresses at the edge point (0, A) are Kirsch's 3 SIGMA exactly (single precision).
    if association == POINTS:
        edge = np.argmin(np.hypot(X[:, 0], X[:, 1] - A))
        assert margin[edge] == pytest.approx(0.4 * SIGMA, rel=1e-5)
        assert f.GetWorstMargin() == pytest.approx(0.4 * SIGMA, rel=1e-5)
    else:
        fails = vtk_to_numpy(out.GetCellData().GetArray("CellFails"))
        assert fails.sum() > 0
    fd = out.GetFieldData()
    assert fd.GetArray("NumberOfFractureCandidates").GetValue(0) == cand.sum()


def with_array(data, name, values, association=POINTS):
    out = data.NewInstance()
    out.ShallowCopy(data)
    a = numpy_to_vtk(np.ascontiguousarray(values), deep=1)
    a.SetName(name)
    (out.GetPointData() if association == POINTS else out.GetCellData()).AddArray(a)
    return out


@pytest.mark.parametrize("criterion", ["SeparationTensor", "MaxPrincipalStress", "VonMises",
                                       "Tresca", "MohrCoulomb"])
def test_six_and_nine_components_agree(plate, criterion):
    s6 = vtk_to_numpy(plate.GetPointData().GetArray("S")).astype(float)
    full = np.stack([s6[:, 0], s6[:, 3], s6[:, 5], s6[:, 3], s6[:, 1], s6[:, 4],
                     s6[:, 5], s6[:, 4], s6[:, 2]], axis=1)
    data = with_array(with_array(plate, "T6", s6), "T9", full)
    res = []
    for name in ("T6", "T9"):
        out = run(data, POINTS, name, criterion, 1.5 * SIGMA).GetOutput().GetPointData()
        res.append([vtk_to_numpy(out.GetArray(n)).copy() for n in
                    ("FractureMargin", "FractureCandidate")])
    np.testing.assert_array_equal(res[0][1], res[1][1])
    np.testing.assert_allclose(res[0][0], res[1][0], rtol=0, atol=1e-9 * SIGMA)


def _warnings_of(f):
    warnings = []

    def on_warning(caller, event, calldata=None):
        warnings.append(calldata)
    on_warning.CallDataType = VTK_STRING
    f.AddObserver(vtkCommand.WarningEvent, on_warning)
    return warnings


@pytest.mark.parametrize("criterion", ["SeparationTensor", "MaxPrincipalStress", "MohrCoulomb"])
def test_tensor_layouts_by_name_and_by_property(plate, criterion):
    # The plate's stresses in VTK's order (XX YY ZZ XY YZ XZ, read as the reference), then
    # written as Abaqus (S11 S22 S33 S12 S13 S23) and Voigt (XX YY ZZ YZ XZ XY) do.
    s6 = vtk_to_numpy(plate.GetPointData().GetArray("S")).astype(float)
    s6[:, 4] = 0.3 * s6[:, 3]  # out-of-plane shears, so that every order matters
    s6[:, 5] = -0.2 * s6[:, 0]

    def margins(values, names=None, layout=None):
        data = with_array(plate, "T", values)
        if names:
            array = data.GetPointData().GetArray("T")
            for k, name in enumerate(names):
                array.SetComponentName(k, name)
        f = vtkFractureCriterion()
        f.SetInputData(data)
        f.SetInputArrayToProcess(0, 0, 0, POINTS, "T")
        getattr(f, "SetCriterionTo" + criterion)()
        f.SetThreshold(1.5 * SIGMA)
        if layout:
            getattr(f, "SetTensorLayoutTo" + layout)()
        warnings = _warnings_of(f)
        assert f.GetExecutive().Update() == 1
        out = f.GetOutput().GetPointData()
        return (vtk_to_numpy(out.GetArray("FractureMargin")).copy(),
                np.abs(vtk_to_numpy(out.GetArray("FractureNormal"))).copy(), warnings)

    reference, normals, warnings = margins(s6, ["XX", "YY", "ZZ", "XY", "YZ", "XZ"])
    assert warnings == []
    abaqus = s6[:, [0, 1, 2, 3, 5, 4]]
    voigt = s6[:, [0, 1, 2, 4, 5, 3]]
    for values, names, layout in ((abaqus, ["S11", "S22", "S33", "S12", "S13", "S23"], None),
                                  (abaqus, ["s_xx", "s_yy", "s_zz", "s_xy", "s_xz", "s_yz"], None),
                                  (voigt, ["Sxx", "Syy", "Szz", "Syz", "Sxz", "Sxy"], None),
                                  (abaqus, None, "Abaqus"), (voigt, None, "Voigt")):
        m, n, warnings = margins(values, names, layout)
        np.testing.assert_allclose(m, reference, rtol=0, atol=1e-9 * SIGMA)
        np.testing.assert_allclose(n, normals, rtol=0, atol=1e-9)
        # Names read: no warning; a layout taken on trust: a warning that names it.
        assert len(warnings) == (1 if layout else 0)
        assert not layout or f"read in the {layout} (" in warnings[0]
    # Abaqus's order read as VTK's is misread (XZ and YZ swapped), and the warning says so.
    m, n, warnings = margins(abaqus)
    assert np.abs(m - reference).max() > 0.01 * SIGMA
    assert len(warnings) == 1 and "read in the VTK (XX YY ZZ XY YZ XZ) layout" in warnings[0]


def test_hand_fields_and_compression(plate):
    n = plate.GetNumberOfPoints()
    # Uniaxial compression: never fails under max principal or separation; fails under
    # Mohr-Coulomb once s3 St / Sc exceeds St.
    comp = np.tile([-50e6, 0, 0, 0, 0, 0], (n, 1)).astype(float)
    data = with_array(plate, "C", comp)
    for criterion in ("MaxPrincipalStress", "SeparationTensor"):
        f = run(data, POINTS, "C", criterion, 1e3)
        assert f.GetNumberOfCandidates() == 0
    f = run(data, POINTS, "C", "MohrCoulomb", 1e6, CompressiveStrength=40e6)
    assert f.GetNumberOfCandidates() == n
    m = vtk_to_numpy(f.GetOutput().GetPointData().GetArray("FractureMargin"))
    np.testing.assert_allclose(m, 50e6 * 1e6 / 40e6 - 1e6, rtol=1e-12)
    # Shear tau: von Mises sqrt(3) tau.
    shear = np.tile([0, 0, 0, 2e6, 0, 0], (n, 1)).astype(float)
    f = run(with_array(plate, "T", shear), POINTS, "T", "VonMises", 3e6)
    m = vtk_to_numpy(f.GetOutput().GetPointData().GetArray("FractureMargin"))
    np.testing.assert_allclose(m, math.sqrt(3) * 2e6 - 3e6, rtol=1e-12)


def test_default_array_toughness_nan_and_errors(plate, update_errors):
    n, nc = plate.GetNumberOfPoints(), plate.GetNumberOfCells()
    s6 = vtk_to_numpy(plate.GetCellData().GetArray("S")).astype(float)
    data = with_array(plate, "CauchyStress", s6, CELLS)
    # No selection: takes the cell CauchyStress. Per-cell Toughness overrides the threshold.
    tough = np.full(nc, 10 * SIGMA)
    tough[:nc // 2] = 0.5 * SIGMA
    data = with_array(data, "Toughness", tough, CELLS)
    f = vtkFractureCriterion()
    f.SetCriterionToMaxPrincipalStress()
    f.SetInputData(data)
    assert f.GetExecutive().Update() == 1
    cm = vtk_to_numpy(f.GetOutput().GetCellData().GetArray("FractureMargin"))
    s1 = np.linalg.eigvalsh(np.stack([[s6[:, 0], s6[:, 3], s6[:, 5]], [s6[:, 3], s6[:, 1], s6[:, 4]],
                                      [s6[:, 5], s6[:, 4], s6[:, 2]]]).transpose(2, 0, 1))[:, -1]
    np.testing.assert_allclose(cm, s1 - tough, rtol=0, atol=1e-6 * SIGMA)

    # NaN entities are not tagged, and counted in a warning.
    bad = vtk_to_numpy(plate.GetPointData().GetArray("S")).astype(float)
    bad[:7, 0] = np.nan
    f = vtkFractureCriterion()
    f.SetInputData(with_array(plate, "B", bad))
    f.SetInputArrayToProcess(0, 0, 0, POINTS, "B")
    warnings = []

    def on_warning(caller, event, calldata=None):
        warnings.append(calldata)
    on_warning.CallDataType = VTK_STRING
    f.AddObserver(vtkCommand.WarningEvent, on_warning)
    assert f.GetExecutive().Update() == 1
    assert any("7 points have NaN" in w for w in warnings)
    assert vtk_to_numpy(f.GetOutput().GetPointData().GetArray("FractureCandidate"))[:7].sum() == 0

    for setup, message in (
            (lambda f: f.SetInputData(plate), "No tensor to evaluate"),
            (lambda f: (f.SetInputData(plate), f.SetInputArrayToProcess(0, 0, 0, POINTS, "nope")),
             "`nope` is not in the input"),
            (lambda f: (f.SetInputData(with_array(plate, "V", np.zeros((n, 3)))),
                        f.SetInputArrayToProcess(0, 0, 0, POINTS, "V")), "has 3 components"),
            (lambda f: (f.SetInputData(plate), f.SetInputArrayToProcess(0, 0, 0, POINTS, "S"),
                        f.SetThreshold(-1.0)), "must be positive")):
        f = vtkFractureCriterion()
        setup(f)
        result, errors = update_errors(f)
        assert result == 0
        assert any(message in e for e in errors), (message, errors)


def test_command_line(tmp_path, data_dir_module):
    import json
    import subprocess
    import sys
    proc = subprocess.run([sys.executable, "-m", "fracture", "criterion",
                           str(data_dir_module / "plate_with_hole_S.vtu"), "--out",
                           str(tmp_path / "tagged.vtu"), "--tensor", "S", "--criterion",
                           "max-principal", "--threshold", str(2.6 * SIGMA)],
                          capture_output=True, text=True, check=True)
    summary = json.loads(proc.stdout.strip().splitlines()[-1])
    assert summary["candidates"] > 0
    assert summary["worst_margin"] == pytest.approx(0.4 * SIGMA, rel=1e-5)
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(str(tmp_path / "tagged.vtu"))
    r.Update()
    cand = vtk_to_numpy(r.GetOutput().GetPointData().GetArray("FractureCandidate"))
    assert cand.sum() == summary["candidates"]
