#!/usr/bin/env python3
"""Where would a part solved by CalculiX crack first, and along which plane?

A steel bar of 12 x 2 x 4 (mm), notched on top in its middle, is pulled by 0.01 at one end;
CalculiX (`ccx`) solves it with C3D10 elements. The .frd result is read by
`fracture.calculix.read_frd` (nodal `Displacement` and `S`, its components named SXX .. SZX),
vtkFractureCriterion tags the nodes whose largest principal stress is over 80 % of the peak,
and the picture shows the bar coloured by FractureMargin with the crack planes at the notch
root. It also writes the result as `notched_bar.vtu` for ParaView
(`Examples/calculix_notched_bar.pvsm` opens it with the same pipeline).

    PYTHONPATH=build/lib/python3/dist-packages xvfb-run -a /usr/bin/python3 \\
        Examples/calculix_notched_bar.py [OUTDIR]
"""
import itertools
import os
import pathlib
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkDataObject

from fracture import calculix, vtkFractureCriterion

E, NU = 210000.0, 0.3
NX, NY, NZ = 12, 2, 4  # the bar: 12 x 2 x 4 unit hexahedra, x along its length
NOTCH = [(5, z) for z in (2, 3)] + [(6, z) for z in (2, 3)]  # two columns cut from the top


def bar(kind):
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


def solve(workdir, kind):
    """Writes workdir/bar.inp, runs ccx there; the .frd read as VTK data, and per element the
    mean of CalculiX's integration-point stresses (its .dat) in VTK's component order."""
    workdir = pathlib.Path(workdir)
    nodes, elements = bar(kind)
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
    (workdir / "bar.inp").write_text("\n".join(lines) + "\n")
    run = subprocess.run(["ccx", "bar"], cwd=workdir, capture_output=True, text=True)
    if run.returncode != 0:
        raise RuntimeError("ccx failed: " + run.stdout[-2000:])
    # The .dat: element, integration point, sxx syy szz sxy sxz syz (CalculiX's order).
    per_element = {}
    for line in (workdir / "bar.dat").read_text().splitlines():
        fields = line.split()
        if len(fields) == 8 and fields[0].isdigit():
            per_element.setdefault(int(fields[0]), []).append([float(v) for v in fields[2:]])
    mean = np.array([np.mean(per_element[e], axis=0) for e in range(1, len(elements) + 1)])
    return calculix.read_frd(str(workdir / "bar.frd")), mean[:, [0, 1, 2, 3, 5, 4]]  # VTK order



def tag(grid, fraction=0.8):
    """Nodes whose largest principal stress (CalculiX's nodal S) exceeds `fraction` of the peak."""
    S = vtk_to_numpy(grid.GetPointData().GetArray("S")).astype(float)
    tensors = np.stack([[S[:, 0], S[:, 3], S[:, 5]], [S[:, 3], S[:, 1], S[:, 4]],
                        [S[:, 5], S[:, 4], S[:, 2]]]).transpose(2, 0, 1)
    criterion = vtkFractureCriterion()
    criterion.SetInputData(grid)
    criterion.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "S")
    criterion.SetCriterionToMaxPrincipalStress()
    criterion.SetThreshold(fraction * np.linalg.eigvalsh(tensors)[:, -1].max())
    criterion.Update()
    return criterion


def render(criterion, png, size=(800, 400)):
    """The bar's surface coloured by FractureMargin; at each candidate a short bar across its
    crack plane (along FractureNormal), seen from the side and above."""
    from vtkmodules.vtkFiltersCore import vtkGlyph3D
    from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
    from vtkmodules.vtkFiltersSources import vtkLineSource
    from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                             vtkRenderWindow)
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
    from fracture.render import write_png
    out = criterion.GetOutput()
    surface = vtkDataSetSurfaceFilter()
    surface.SetInputData(out)
    bar_mapper = vtkPolyDataMapper()
    bar_mapper.SetInputConnection(surface.GetOutputPort())
    bar_mapper.SetScalarModeToUsePointFieldData()
    bar_mapper.SelectColorArray("FractureMargin")
    bar_mapper.SetScalarRange(-criterion.GetThreshold(), criterion.GetWorstMargin())
    bar_mapper.GetLookupTable().SetHueRange(0.667, 0.0)
    bar = vtkActor()
    bar.SetMapper(bar_mapper)
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.util.numpy_support import numpy_to_vtk
    mask = vtk_to_numpy(out.GetPointData().GetArray("FractureCandidate")).astype(bool)
    seeds = vtkPoints()
    seeds.SetData(numpy_to_vtk(vtk_to_numpy(out.GetPoints().GetData())[mask].copy(), deep=1))
    normals = numpy_to_vtk(vtk_to_numpy(out.GetPointData().GetArray("FractureNormal"))[mask].copy(), deep=1)
    picked = vtkPolyData()  # the candidate nodes with their crack-plane normals
    picked.SetPoints(seeds)
    picked.GetPointData().SetVectors(normals)
    line = vtkLineSource()
    line.SetPoint1(-0.5, 0, 0)
    line.SetPoint2(0.5, 0, 0)
    glyphs = vtkGlyph3D()
    glyphs.SetInputData(picked)
    glyphs.SetSourceConnection(line.GetOutputPort())
    glyphs.SetVectorModeToUseVector()
    glyphs.SetScaleModeToDataScalingOff()
    glyphs.SetScaleFactor(0.8)
    lines_mapper = vtkPolyDataMapper()
    lines_mapper.SetInputConnection(glyphs.GetOutputPort())
    lines_mapper.ScalarVisibilityOff()
    lines = vtkActor()
    lines.SetMapper(lines_mapper)
    lines.GetProperty().SetColor(0, 0, 0)
    lines.GetProperty().SetLineWidth(3)
    renderer = vtkRenderer()
    renderer.AddActor(bar)
    renderer.AddActor(lines)
    renderer.SetBackground(1, 1, 1)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(*size)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(NX / 2, NY / 2, NZ / 2)
    camera.SetPosition(NX / 2 + 4, -14, NZ / 2 + 9)
    camera.SetViewUp(0, 0, 1)
    renderer.ResetCameraClippingRange()
    window.Render()
    write_png(window, png)
    return window


def main():
    out = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "calculix_notched_bar")
    os.makedirs(out, exist_ok=True)
    grid, _ = solve(out, "C3D10")
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetInputData(grid)
    writer.SetFileName(os.path.join(out, "notched_bar.vtu"))
    writer.Write()
    criterion = tag(grid)
    print(f"{criterion.GetNumberOfCandidates()} candidate nodes over "
          f"{criterion.GetThreshold():.4g} MPa, worst margin {criterion.GetWorstMargin():.4g} MPa")
    render(criterion, os.path.join(out, "notched_bar.png"))


if __name__ == "__main__":
    main()
