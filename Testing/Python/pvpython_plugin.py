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

# Brittle Fracture Simulation through its proxy: a short run of the tet sphere in free fall
# (no ground, no fracture; a soft 10 MPa material for a large stable step: half a second,
# where the default 1 GPa takes ten times as many steps). The proxy advertises the frames as
# its time steps, a request for the last one runs up to it, all three ports arrive, and
# FileName writes a PVD of the frames.
import xml.etree.ElementTree as ET  # noqa: E402
from paraview.simple import OutputPort  # noqa: E402

pvd_path = os.path.join(tempfile.mkdtemp(), "run.pvd")
sim = BrittleFractureSimulation(Input=tets)  # noqa: F821
sim.EndTime = 0.004
sim.FrameInterval = 0.002
sim.Toughness = 0
sim.YoungsModulus = 1e7
sim.Ground = 0
sim.MaterialLaw = "Corotated"
sim.FileName = pvd_path
sim.UpdatePipelineInformation()
times = list(sim.TimestepValues)
if len(times) != 3 or max(abs(t - e) for t, e in zip(times, (0.0, 0.002, 0.004))) > 1e-12:
    print(f"ERROR: the simulation proxy advertises {times}, not [0, 0.002, 0.004]",
          file=sys.stderr)
    sys.exit(1)
sim.UpdatePipeline(0.004)
info = sim.GetDataInformation()
body_time = info.DataInformation.GetTime() if info.DataInformation.GetHasTime() else None
fragment_id = sim.GetCellDataInformation().GetArray("FragmentId")
cracks_info = OutputPort(sim, 1).GetDataInformation()
obstacle_info = OutputPort(sim, 2).GetDataInformation()
body = servermanager.Fetch(sim)
cracks = servermanager.Fetch(sim, idx=1)
displacement = body.GetPointData().GetArray("Displacement")
z = [displacement.GetComponent(p, 2) for p in range(body.GetNumberOfPoints())]
lateral = max(abs(displacement.GetComponent(p, c)) for p in range(body.GetNumberOfPoints())
              for c in (0, 1))
# Exact free fall of the integrator: symplectic Euler (v += dt g, then x += dt v) from rest
# with the fixed step dt the proxy chose (no deformation, so the automatic step stays the
# same) puts every node at z_n = -g dt^2 (1 + 2 + ... + n) = -g dt^2 n (n + 1) / 2 after
# n steps; the frame loop stops at the first step within dt / 2 of the frame time.
sim_time = body.GetFieldData().GetArray("SimulationTime").GetTuple1(0)
dt = body.GetFieldData().GetArray("TimeStep").GetTuple1(0)
steps = round(sim_time / dt)
fall = 9.81 * dt * dt * steps * (steps + 1) / 2
pvd_frames = [d for d in ET.parse(pvd_path).getroot().iter("DataSet") if d.get("part") == "0"]
print(f"plugin BrittleFractureSimulation: times {times}, body {info.GetNumberOfCells()} cells "
      f"at t = {body_time}, cracks {cracks_info.GetDataSetTypeAsString()} "
      f"({cracks.GetNumberOfCells()} cells), obstacle {obstacle_info.GetDataSetTypeAsString()}, "
      f"{steps} steps of {dt:.6g} s to t = {sim_time:.9g}, fall {-max(z):.12g} .. "
      f"{-min(z):.12g} m (exact {fall:.12g}), lateral {lateral:.3g} m, {len(pvd_frames)} "
      "frames in the .pvd")
if info.GetNumberOfCells() != grid.GetNumberOfCells() or fragment_id is None or \
        body.GetCellData().GetArray("FragmentId") is None or body_time is None or \
        abs(body_time - 0.004) > 1e-12 or sim.GetNumberOfOutputPorts() != 3 or \
        cracks_info.GetDataSetTypeAsString() != "vtkPolyData" or \
        obstacle_info.GetDataSetTypeAsString() != "vtkPolyData" or \
        abs(sim_time - steps * dt) > 1e-9 * sim_time or abs(sim_time - 0.004) > 0.5 * dt or \
        max(abs(-zp - fall) for zp in z) > 1e-9 * fall or lateral > 1e-9 * fall or \
        len(pvd_frames) != 3:
    print("ERROR: the plugin's simulation did not produce the expected frame", file=sys.stderr)
    sys.exit(1)
print("6 passed, 0 failed")
