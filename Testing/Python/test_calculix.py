"""A real solver in the tests: CalculiX (`ccx`, Debian's calculix-ccx) solves a notched bar
pulled at one end, meshed here with C3D8, C3D4 and C3D10 elements; its .frd result is read by
fracture.calculix. vtkElasticStress on CalculiX's displacements (small-strain law, the same
E and nu) gives, per element, the mean of CalculiX's own integration-point stresses (its .dat
file): for these affine elements the strain is linear (C3D4: constant) or its Gauss rule
symmetric, so that mean is the centre value. vtkFractureCriterion on CalculiX's nodal stress
`S` (components named SXX .. SZX) finds the peak at the notch, with the peak's value."""
import itertools
import shutil
import subprocess
import sys

import numpy as np
import pytest
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkDataObject

from fracture import calculix, vtkElasticStress, vtkFractureCriterion

E, NU = 210000.0, 0.3
NX, NY, NZ = 12, 2, 4  # the bar: 12 x 2 x 4 unit hexahedra, x along its length
NOTCH = [(5, z) for z in (2, 3)] + [(6, z) for z in (2, 3)]  # two columns cut from the top


def _bar(kind):
    """Nodes {id: xyz} and elements [node ids] of the notched bar as C3D8, C3D4 or C3D10."""
    node = {}

    def nid(x, y, z):
        return node.setdefault((x, y, z), len(node) + 1)
    hexes = []
    for i, j, k in itertools.product(range(NX), range(NY), range(NZ)):
        if (i, k) in NOTCH:
            continue
        c = [(i, j, k), (i + 1, j, k), (i + 1, j + 1, k), (i, j + 1, k),
             (i, j, k + 1), (i + 1, j, k + 1), (i + 1, j + 1, k + 1), (i, j + 1, k + 1)]
        hexes.append([nid(*p) for p in c])
    if kind == "C3D8":
        elements = hexes
    else:
        # Six tets per hexahedron around its diagonal 0-6 (conforming between neighbours).
        elements = [[h[0], h[a], h[b], h[6]] for h in hexes
                    for a, b in ((1, 2), (2, 3), (3, 7), (7, 4), (4, 5), (5, 1))]
        if kind == "C3D10":
            xyz = {v: k for k, v in node.items()}
            mid = {}

            def middle(a, b):
                key = (min(a, b), max(a, b))
                if key not in mid:
                    p = tuple((u + v) / 2 for u, v in zip(xyz[a], xyz[b]))
                    mid[key] = node.setdefault(p, len(node) + 1)
                return mid[key]
            elements = [t + [middle(t[0], t[1]), middle(t[1], t[2]), middle(t[2], t[0]),
                             middle(t[0], t[3]), middle(t[1], t[3]), middle(t[2], t[3])]
                        for t in elements]
    return {v: k for k, v in node.items()}, elements


def _solve(tmp_path, kind):
    nodes, elements = _bar(kind)
    fixed = [n for n, p in nodes.items() if p[0] == 0]
    pulled = [n for n, p in nodes.items() if p[0] == NX]
    lines = ["*NODE"] + [f"{n}, {x}, {y}, {z}" for n, (x, y, z) in sorted(nodes.items())]
    lines += [f"*ELEMENT, TYPE={kind}, ELSET=EALL"]
    for e, ids in enumerate(elements, 1):
        record = [str(e)] + [str(i) for i in ids]
        lines += [", ".join(record[:16])] + ([", ".join(record[16:])] if len(record) > 16 else [])
    origin = [n for n, p in nodes.items() if p == (0, 0, 0)][0]
    side = [n for n, p in nodes.items() if p == (0, NY, 0)][0]
    lines += ["*MATERIAL, NAME=STEEL", "*ELASTIC", f"{E}, {NU}",
              "*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL", "*BOUNDARY"]
    lines += [f"{n}, 1, 1, 0." for n in fixed] + [f"{origin}, 2, 3, 0.", f"{side}, 3, 3, 0."]
    lines += [f"{n}, 1, 1, 0.01" for n in pulled]
    lines += ["*STEP", "*STATIC", "*EL PRINT, ELSET=EALL", "S", "*NODE FILE", "U",
              "*EL FILE", "S", "*END STEP"]
    (tmp_path / "bar.inp").write_text("\n".join(lines) + "\n")
    run = subprocess.run(["ccx", "bar"], cwd=tmp_path, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout[-2000:]
    # The .dat: element, integration point, sxx syy szz sxy sxz syz (CalculiX's order).
    per_element = {}
    for line in (tmp_path / "bar.dat").read_text().splitlines():
        fields = line.split()
        if len(fields) == 8 and fields[0].isdigit():
            per_element.setdefault(int(fields[0]), []).append([float(v) for v in fields[2:]])
    mean = np.array([np.mean(per_element[e], axis=0) for e in range(1, len(elements) + 1)])
    return calculix.read_frd(str(tmp_path / "bar.frd")), mean[:, [0, 1, 2, 3, 5, 4]]  # VTK order


@pytest.mark.parametrize("kind", ["C3D8", "C3D4", "C3D10"])
def test_elastic_stress_matches_calculix(tmp_path, kind):
    assert shutil.which("ccx"), "CalculiX (calculix-ccx, scripts/setup-debian.sh) is not installed"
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
    assert shutil.which("ccx"), "CalculiX (calculix-ccx, scripts/setup-debian.sh) is not installed"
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
    assert shutil.which("ccx"), "CalculiX (calculix-ccx, scripts/setup-debian.sh) is not installed"
    _solve(tmp_path, "C3D4")
    run = subprocess.run([sys.executable, "-m", "fracture", "criterion", str(tmp_path / "bar.frd"),
                          "--tensor", "S", "--criterion", "max-principal", "--threshold", "150",
                          "--out", str(tmp_path / "tagged.vtu")], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "does not name its components" not in run.stderr  # SXX .. SZX are read by name
