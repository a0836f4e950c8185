#!/usr/bin/env python3
"""Where would another solver's stress field crack first, and along which plane?

Reads a VTU as FE solvers export it (here Data/plate_with_hole_S.vtu: Kirsch's plate with a
hole under uniaxial tension, hexahedra, a 6-component nodal stress `S`), tags the nodes
whose largest principal stress exceeds the tensile strength, and renders them.

    PYTHONPATH=build/lib/python3/dist-packages xvfb-run -a /usr/bin/python3 \\
        Examples/solver_stress_cracks.py [RESULT.vtu] [PICTURE.png]
"""
import os
import sys

from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

from fracture import vtkFractureCriterion


def tag(path, strength=2.6e6):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    criterion = vtkFractureCriterion()
    criterion.SetInputConnection(reader.GetOutputPort())
    criterion.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "S")
    criterion.SetCriterionToMaxPrincipalStress()
    criterion.SetThreshold(strength)  # tensile strength, Pa
    criterion.Update()
    return criterion


def render(criterion, png, size=(600, 500)):
    """Plate coloured by FractureMargin, candidate nodes as lines along the plane normal."""
    from vtkmodules.vtkCommonCore import vtkPoints, vtkDoubleArray
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.vtkFiltersCore import vtkGlyph3D
    from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
    from vtkmodules.vtkFiltersSources import vtkLineSource
    from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                             vtkRenderWindow)
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
    out = criterion.GetOutput()
    surface = vtkDataSetSurfaceFilter()
    surface.SetInputData(out)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(surface.GetOutputPort())
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray("FractureMargin")
    mapper.SetScalarRange(-criterion.GetThreshold(), criterion.GetWorstMargin())
    mapper.GetLookupTable().SetHueRange(0.667, 0.0)
    plate = vtkActor()
    plate.SetMapper(mapper)
    seeds, directions = vtkPoints(), vtkDoubleArray()
    directions.SetNumberOfComponents(3)
    pd = out.GetPointData()
    for p in range(out.GetNumberOfPoints()):
        x = out.GetPoint(p)
        if pd.GetArray("FractureCandidate").GetValue(p) and x[2] > 0:
            seeds.InsertNextPoint(x[0], x[1], x[2] + 1e-4)
            directions.InsertNextTuple(pd.GetArray("FractureNormal").GetTuple3(p))
    seed_data = vtkPolyData()
    seed_data.SetPoints(seeds)
    seed_data.GetPointData().SetVectors(directions)
    line = vtkLineSource()
    line.SetPoint1(-0.5, 0, 0)
    line.SetPoint2(0.5, 0, 0)
    glyphs = vtkGlyph3D()
    glyphs.SetInputData(seed_data)
    glyphs.SetSourceConnection(line.GetOutputPort())
    glyphs.SetVectorModeToUseVector()
    glyphs.SetScaleModeToDataScalingOff()
    glyphs.SetScaleFactor(0.003)
    glyph_mapper = vtkPolyDataMapper()
    glyph_mapper.SetInputConnection(glyphs.GetOutputPort())
    glyph_mapper.ScalarVisibilityOff()
    lines = vtkActor()
    lines.SetMapper(glyph_mapper)
    lines.GetProperty().SetColor(0, 0, 0)
    lines.GetProperty().SetLineWidth(2)
    renderer = vtkRenderer()
    renderer.AddActor(plate)
    renderer.AddActor(lines)
    renderer.SetBackground(1, 1, 1)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(*size)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(0, 0, 0)
    camera.SetPosition(0, 0, 0.075)
    camera.SetViewUp(0, 1, 0)
    window.Render()
    if png:
        from fracture.render import write_png
        write_png(window, png)
    return window


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "Data",
                                                              "plate_with_hole_S.vtu")
    criterion = tag(path)
    print(f"{criterion.GetNumberOfCandidates()} candidate nodes, worst margin "
          f"{criterion.GetWorstMargin():.4g} Pa")
    if len(sys.argv) > 2:
        render(criterion, sys.argv[2])


if __name__ == "__main__":
    main()
