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

# Elastic Stress through its proxy, on a displacement made by ParaView's Calculator:
# u = (a x, 0, 0) is a constrained uniaxial strain with closed-form stresses.
from paraview.simple import Calculator  # noqa: E402

a, E, nu = 1e-3, 2e9, 0.25
lam, mu = E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))
calc = Calculator(Input=tets, ResultArrayName="Displacement", Function=f"{a}*coordsX*iHat")
stress = ElasticStress(Input=calc)  # noqa: F821
stress.Displacement = ["POINTS", "Displacement"]
stress.YoungsModulus = E
stress.PoissonRatio = nu
stress.UpdatePipeline()
out = servermanager.Fetch(stress)
cauchy = out.GetCellData().GetArray("CauchyStress")
e = ((1 + a) ** 2 - 1) / 2
s11, s22 = (1 + a) * (lam + 2 * mu) * e, lam * e / (1 + a)
worst = max(abs(cauchy.GetComponent(c, 0) - s11) + abs(cauchy.GetComponent(c, 1) - s22)
            + abs(cauchy.GetComponent(c, 3)) for c in range(out.GetNumberOfCells()))
print(f"plugin ElasticStress: worst Cauchy error {worst:.3g} of {s11:.6g}")
if worst > 1e-8 * s11:
    print("ERROR: the plugin's Cauchy stress differs from the closed form", file=sys.stderr)
    sys.exit(1)
if out.GetPointData().GetArray("SeparationTensor") is None:
    print("ERROR: no SeparationTensor from the plugin", file=sys.stderr)
    sys.exit(1)

# Fracture Criterion through its proxy on the Cauchy stress: the constrained uniaxial
# strain's largest principal stress is s11 along x, everywhere.
crit = FractureCriterion(Input=stress)  # noqa: F821
crit.Tensor = ["CELLS", "CauchyStress"]
crit.Criterion = "Max Principal Stress"
crit.Threshold = 0.5 * s11
crit.UpdatePipeline()
tagged = servermanager.Fetch(crit)
candidates = tagged.GetPointData().GetArray("FractureCandidate")
normals = tagged.GetPointData().GetArray("FractureNormal")
n = tagged.GetNumberOfPoints()
if sum(candidates.GetValue(p) for p in range(n)) != n or \
        min(abs(normals.GetComponent(p, 0)) for p in range(n)) < 1 - 1e-9:
    print("ERROR: the plugin's criterion did not tag every node with a normal along x",
          file=sys.stderr)
    sys.exit(1)

# Fracture Split through its proxy: every node is a candidate with a normal along x, so the
# sphere breaks into slices; both outputs arrive, volume is conserved.
split = FractureSplit(Input=crit)  # noqa: F821
split.UpdatePipeline()
pieces = servermanager.Fetch(split)
crack = servermanager.Fetch(split, idx=1)
fragments = pieces.GetCellData().GetArray("FragmentId").GetRange()[1] + 1
split_volume = 0.0
for c in range(pieces.GetNumberOfCells()):
    ids = pieces.GetCell(c).GetPointIds()
    a, b, c_, d = (pieces.GetPoint(ids.GetId(k)) for k in range(4))
    u = [b[i] - a[i] for i in range(3)]
    v = [c_[i] - a[i] for i in range(3)]
    w = [d[i] - a[i] for i in range(3)]
    split_volume += (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
                     + u[2] * (v[0] * w[1] - v[1] * w[0])) / 6.0
print(f"plugin FractureSplit: {fragments:.0f} fragments, volume {split_volume:.9g}")
if fragments < 2 or abs(split_volume - total) > 1e-12 * total or crack.GetNumberOfCells() == 0:
    print("ERROR: the plugin's split did not break the sphere or lost volume", file=sys.stderr)
    sys.exit(1)

# Fragment Level Set and the OpenVDB writer through their proxies.
import os  # noqa: E402
import tempfile  # noqa: E402
from paraview.simple import SaveData  # noqa: E402

levels = FragmentLevelSet(Input=split)  # noqa: F821
levels.UpdatePipeline()
table = servermanager.Fetch(levels, idx=1)
smooth = servermanager.Fetch(levels)
vdb_path = os.path.join(tempfile.mkdtemp(), "pieces.vdb")
SaveData(vdb_path, proxy=split)
print(f"plugin FragmentLevelSet: {table.GetNumberOfRows()} rows, {smooth.GetNumberOfCells()} "
      f"surface triangles; {os.path.getsize(vdb_path)} bytes of .vdb")
if table.GetNumberOfRows() != fragments or smooth.GetNumberOfCells() == 0 or \
        os.path.getsize(vdb_path) < 1000:
    print("ERROR: the plugin's level sets or .vdb writer failed", file=sys.stderr)
    sys.exit(1)
print("5 passed, 0 failed")
