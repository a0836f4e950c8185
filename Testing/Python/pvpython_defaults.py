"""Every proxy of the BrittleFracture plugin with its default properties, in a pipeline built
in pvpython without updating anything first (so that the array domains are still empty when
each proxy is made): each filter's output must not be empty, and the array selections must be
what the filter itself would pick (Displacement; SeparationTensor, else CauchyStress;
MeshSize). And every numeric property's XML default is what a freshly made filter holds, so
a ParaView user and a Python user start from the same settings."""
import os
import sys

from paraview.simple import Calculator, LoadPlugin, Sphere, servermanager

LoadPlugin(os.environ["FRACTURE_PLUGIN"], remote=False, ns=globals())

failures = []


def check(proxy, name, cells=True):
    proxy.UpdatePipeline()
    info = proxy.GetDataInformation()
    n = info.GetNumberOfCells() if cells else info.GetNumberOfPoints()
    print(f"{name}: {n} {'cells' if cells else 'points'}")
    if n == 0:
        failures.append(f"{name} with its defaults gave an empty output")


sphere = Sphere(Radius=0.1)
tets = TetGenTetrahedralize(Input=sphere)  # noqa: F821 (defined by LoadPlugin)
check(tets, "TetGen Tetrahedralize")
moved = Calculator(Input=tets, ResultArrayName="Displacement", Function="0.01*coordsX*iHat")
stress = ElasticStress(Input=moved)  # noqa: F821
print("Elastic Stress Displacement:", stress.Displacement)
if list(stress.Displacement) != ["POINTS", "Displacement"]:
    failures.append(f"Elastic Stress defaults to {list(stress.Displacement)}, not Displacement")
check(stress, "Elastic Stress")
criterion = FractureCriterion(Input=stress)  # noqa: F821
print("Fracture Criterion Tensor:", criterion.Tensor)
if list(criterion.Tensor) != ["POINTS", "SeparationTensor"]:
    failures.append(f"Fracture Criterion defaults to {list(criterion.Tensor)}")
check(criterion, "Fracture Criterion", cells=False)
split = FractureSplit(Input=criterion)  # noqa: F821
check(split, "Fracture Split")
levels = FragmentLevelSet(Input=split)  # noqa: F821
check(levels, "Fragment Level Set")
# The writer proxy (Plugin/OpenVDBWriter.xml) is what File > Save Data picks for .vdb.
import tempfile  # noqa: E402
from paraview.simple import SaveData  # noqa: E402
vdb = os.path.join(tempfile.mkdtemp(), "fragments.vdb")
SaveData(vdb, proxy=split)
with open(vdb, "rb") as f:
    magic = f.read(8)
print("OpenVDB writer:", os.path.getsize(vdb), "bytes")
if magic[:4] != b" BDV":  # OpenVDB's magic number 0x56444220, little-endian
    failures.append(f"Save Data to .vdb did not write an OpenVDB file (starts {magic!r})")
simulation = BrittleFractureSimulation(Input=tets)  # noqa: F821
simulation.EndTime = 2e-4  # the default end is the paper's; a few steps are enough here
check(simulation, "Brittle Fracture Simulation")

# Without SeparationTensor the default falls back to the cell CauchyStress, as the filter
# does: every node fails the max principal criterion under 1 % stretch at a small strength.
stress.ComputeSeparationTensor = 0
engineering = FractureCriterion(Input=stress)  # noqa: F821
engineering.Criterion = "Max Principal Stress"
engineering.Threshold = 1.0
check(engineering, "Fracture Criterion on CauchyStress", cells=False)
candidates = engineering.GetDataInformation().GetPointDataInformation().GetArrayInformation(
    "FractureCandidate")
if candidates is None or candidates.GetComponentRange(0)[0] != 1.0:
    failures.append("without SeparationTensor the criterion did not read the CauchyStress")

# The mesh size defaults to MeshSize, and an input without it meshes ungraded.
if list(tets.MeshSize) != ["POINTS", "MeshSize"]:
    failures.append(f"TetGen's MeshSize defaults to {list(tets.MeshSize)}")

import fracture  # noqa: E402
from paraview import servermanager as sm  # noqa: E402

compared = 0
for label in ("TetGenTetrahedralize", "ElasticStress", "FractureCriterion", "FractureSplit",
              "FragmentLevelSet", "BrittleFractureSimulation"):
    proxy = globals()[label](Input=None)  # untouched: its elements are the XML defaults
    smproxy = proxy.SMProxy
    fresh = getattr(fracture, smproxy.GetVTKClassName())()
    for name in proxy.ListProperties():
        prop = smproxy.GetProperty(name)
        command = prop.GetCommand() or ""
        getter = getattr(fresh, "Get" + command[3:], None)
        if not command.startswith("Set") or getter is None or not isinstance(
                prop, (sm.vtkSMDoubleVectorProperty, sm.vtkSMIntVectorProperty,
                       sm.vtkSMIdTypeVectorProperty)):
            continue
        xml = [prop.GetElement(i) for i in range(prop.GetNumberOfElements())]
        value = getter()
        cpp = list(value) if isinstance(value, (tuple, list)) else [value]
        compared += 1
        if len(cpp) != len(xml) or any(abs(a - b) > 1e-12 * max(1.0, abs(b)) for a, b in zip(xml, cpp)):
            failures.append(f"{label} {name}: XML default {xml}, the filter's {cpp}")
print(f"{compared} XML defaults compared with the filters' own")

if failures:
    print("ERROR: " + "; ".join(failures), file=sys.stderr)
    sys.exit(1)
