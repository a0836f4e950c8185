"""The BrittleFracture plugin in pvpython: load it, run TetGen Tetrahedralize on a sphere
through the proxy, and check the result against the enclosed volume."""
import os
import sys

from paraview.simple import LoadPlugin, Sphere, servermanager

LoadPlugin(os.environ["FRACTURE_PLUGIN"], remote=False, ns=globals())

sphere = Sphere(Radius=0.5, ThetaResolution=24, PhiResolution=24)
tets = TetGenTetrahedralize(Input=sphere)  # noqa: F821 (defined by LoadPlugin)
tets.RelativeMaxVolume = 1e-3
tets.UpdatePipeline()
grid = servermanager.Fetch(tets)

from vtkmodules.vtkFiltersCore import vtkMassProperties  # noqa: E402

surface = servermanager.Fetch(sphere)
mass = vtkMassProperties()
mass.SetInputData(surface)
mass.Update()
expected = mass.GetVolume()

total = 0.0
for c in range(grid.GetNumberOfCells()):
    assert grid.GetCellType(c) == 10, "only tets"
    ids = grid.GetCell(c).GetPointIds()
    a, b, c_, d = (grid.GetPoint(ids.GetId(k)) for k in range(4))
    u = [b[i] - a[i] for i in range(3)]
    v = [c_[i] - a[i] for i in range(3)]
    w = [d[i] - a[i] for i in range(3)]
    six = (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
           + u[2] * (v[0] * w[1] - v[1] * w[0]))
    assert six > 0, "positive tets"
    total += six / 6.0

print(f"plugin: {grid.GetNumberOfCells()} tets, volume {total:.9g} (surface {expected:.9g})")
if grid.GetNumberOfCells() < 1000 or abs(total - expected) > 1e-6 * expected:
    # The sphere source is single precision: allow its round-off, nothing more.
    print("ERROR: the plugin's tet mesh does not fill the sphere", file=sys.stderr)
    sys.exit(1)
print("1 passed, 0 failed")
