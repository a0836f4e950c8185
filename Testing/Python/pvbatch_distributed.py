"""The filters on distributed data (`mpiexec -n N pvbatch`) give the serial result.

A sphere meshed by TetGen, displaced non-uniformly, is read on rank 0 and spread over the
ranks by ParaView's RedistributeDataSet; Elastic Stress, then Fracture Criterion on the point
SeparationTensor and on the cell CauchyStress run on the pieces; the pieces are gathered and
every point and cell that a piece owns (no vtkGhostType duplicate flag) must carry the values
the same filters give on the whole mesh in one process, to 1e-12 of each array's largest
value. Each owned point and cell appears exactly once. Fragment Level Set makes one level set
and one table row per fragment, as in serial, when the fragments span the pieces. Fracture
Split and the simulation refuse pieces."""
import os
import sys
import tempfile

import numpy as np
from paraview import servermanager
from paraview.simple import LoadPlugin, RedistributeDataSet, XMLUnstructuredGridReader
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

import fracture
from fracture import surfaces
from distributed_mesh import deformed_sphere  # beside this script

LoadPlugin(os.environ["FRACTURE_PLUGIN"], remote=False, ns=globals())
ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()

# The whole mesh and its serial results, in this process.
mesh, X = deformed_sphere()
path = os.path.join(tempfile.mkdtemp(), "sphere.vtu")
writer = vtkXMLUnstructuredGridWriter()
writer.SetInputData(mesh)
writer.SetFileName(path)
writer.Write()

stress = fracture.vtkElasticStress()
stress.SetInputData(mesh)
separation = fracture.vtkFractureCriterion()
separation.SetInputConnection(stress.GetOutputPort())
separation.SetThreshold(1e3)
cauchy = fracture.vtkFractureCriterion()
cauchy.SetInputConnection(stress.GetOutputPort())
cauchy.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, "CauchyStress")
cauchy.SetCriterionToMaxPrincipalStress()
cauchy.SetThreshold(5e5)
separation.Update()
cauchy.Update()

# The same on pieces.
reader = XMLUnstructuredGridReader(FileName=[path])
pieces = RedistributeDataSet(Input=reader)
pstress = ElasticStress(Input=pieces)  # noqa: F821 (defined by LoadPlugin)
pstress.Displacement = ["POINTS", "Displacement"]
pseparation = FractureCriterion(Input=pstress)  # noqa: F821
pseparation.Threshold = 1e3
pcauchy = FractureCriterion(Input=pstress)  # noqa: F821
pcauchy.Tensor = ["CELLS", "CauchyStress"]
pcauchy.Criterion = "Max Principal Stress"
pcauchy.Threshold = 5e5

failures = []


def gathered(proxy):
    """Every rank's piece appended on this process (vtkAppendFilter after the gather; ghost
    cells and points come along with their vtkGhostType flags)."""
    reducer = servermanager.filters.ReductionFilter(Input=proxy)
    reducer.PostGatherHelperName = "vtkAppendFilter"
    reducer.UpdatePipeline()
    move = servermanager.filters.ClientServerMoveData(Input=reducer)
    move.OutputDataType = reducer.GetDataInformation(0).GetDataSetType()
    move.UpdatePipeline()
    data = move.GetClientSideObject().GetOutputDataObject(0)
    copy = data.NewInstance()
    copy.ShallowCopy(data)
    return copy


def owned(data, association):
    attributes = data.GetPointData() if association == "points" else data.GetCellData()
    ghost = attributes.GetArray("vtkGhostType")
    n = data.GetNumberOfPoints() if association == "points" else data.GetNumberOfCells()
    if ghost is None:
        return np.ones(n, dtype=bool)
    flag = 1 if association == "points" else 1  # DUPLICATEPOINT, DUPLICATECELL
    return (vtk_to_numpy(ghost) & flag) == 0


def keys(data, association):
    if association == "points":
        xyz = vtk_to_numpy(data.GetPoints().GetData())
    else:
        points = vtk_to_numpy(data.GetPoints().GetData())
        conn = vtk_to_numpy(data.GetCells().GetConnectivityArray()).reshape(-1, 4)
        xyz = points[conn].mean(axis=1)
    return [tuple(k) for k in np.round(xyz, 12)]


def compare(name, serial, distributed, association, arrays):
    print(f"{name}: {distributed.GetNumberOfCells()} cells and {distributed.GetNumberOfPoints()} "
          f"points gathered from {ranks} ranks")
    mine = owned(distributed, association)
    where, twice = {}, []
    for i, k in enumerate(keys(distributed, association)):
        if mine[i]:
            if k in where:
                twice.append(k)
            where[k] = i
    if twice:
        failures.append(f"{name}: {len(twice)} {association} owned twice, e.g. at {twice[0]}")
    reference = keys(serial, association)
    if len(where) != len(reference) or any(k not in where for k in reference):
        failures.append(f"{name}: {len(where)} owned {association}, {len(reference)} in the mesh")
        return
    order = np.array([where[k] for k in reference])
    get = (lambda d, a: d.GetPointData().GetArray(a)) if association == "points" else \
        (lambda d, a: d.GetCellData().GetArray(a))
    for array in arrays:
        a = vtk_to_numpy(get(serial, array)).astype(float)
        b = vtk_to_numpy(get(distributed, array)).astype(float)[order]
        if array == "FractureNormal":  # a plane's normal has no sign
            a, b = np.abs(a), np.abs(b)
        scale = max(np.nanmax(np.abs(a)), 1e-300)
        error = np.nanmax(np.abs(a - b)) / scale if a.size else 0.0
        same_nan = np.array_equal(np.isnan(a), np.isnan(b))
        print(f"  {association} {array}: largest difference {error:.2e} of its largest value")
        if not (error <= 1e-12) or not same_nan:
            failures.append(f"{name}: {array} differs by {error:.3g} of its largest value")


compare("Elastic Stress", stress.GetOutput(), gathered(pstress), "points",
        ["NodalForce", "TensileForce", "CompressiveForce", "SeparationTensor"])
compare("Elastic Stress", stress.GetOutput(), gathered(pstress), "cells",
        ["CauchyStress", "DeformationGradient", "VonMisesStress"])
compare("Fracture Criterion (SeparationTensor)", separation.GetOutput(),
        gathered(pseparation), "points",
        ["FractureMargin", "FractureNormal", "FractureCandidate"])
compare("Fracture Criterion (cell CauchyStress)", cauchy.GetOutput(), gathered(pcauchy),
        "points", ["FractureMargin", "FractureNormal", "FractureCandidate"])
compare("Fracture Criterion (cell CauchyStress)", cauchy.GetOutput(), gathered(pcauchy),
        "cells", ["FractureMargin", "CellFails"])

# Fragment level sets: four fragments (by quadrant), each spread over the pieces, give one
# level set and one table row each, as in serial.
quadrant = numpy_to_vtk(((X[:, 0] > 0.02).astype(int) + 2 * (X[:, 1] > 0.0)).astype(np.int32), deep=1)
quadrant.SetName("FragmentId")
fragmented = mesh.NewInstance()
fragmented.DeepCopy(mesh)
cell_fragment = vtk_to_numpy(quadrant)[vtk_to_numpy(mesh.GetCells().GetConnectivityArray())
                                       .reshape(-1, 4)].max(axis=1).astype(np.int32)
cell_array = numpy_to_vtk(cell_fragment, deep=1)
cell_array.SetName("FragmentId")
fragmented.GetCellData().AddArray(cell_array)
fragments_path = os.path.join(os.path.dirname(path), "fragments.vtu")
writer.SetInputData(fragmented)
writer.SetFileName(fragments_path)
writer.Write()
levels = fracture.vtkFragmentLevelSet()
levels.SetInputData(fragmented)
levels.SetVoxelSize(0.01)
levels.Update()
serial_table = levels.GetOutputDataObject(1)
plevels = FragmentLevelSet(Input=RedistributeDataSet(  # noqa: F821
    Input=XMLUnstructuredGridReader(FileName=[fragments_path])))
plevels.VoxelSize = 0.01
plevels.UpdatePipeline()
table = servermanager.Fetch(plevels, idx=1)
print(f"Fragment Level Set: {table.GetNumberOfRows()} rows from {ranks} ranks "
      f"({serial_table.GetNumberOfRows()} in serial)")
if table.GetNumberOfRows() != serial_table.GetNumberOfRows():
    failures.append(f"Fragment Level Set: {table.GetNumberOfRows()} rows, serial "
                    f"{serial_table.GetNumberOfRows()}")
else:
    # Rows in FragmentId order (the gathered cells come in another order).
    ids_serial = vtk_to_numpy(serial_table.GetColumnByName("FragmentId")).astype(int)
    ids = vtk_to_numpy(table.GetColumnByName("FragmentId")).astype(int)
    order_serial, order = np.argsort(ids_serial), np.argsort(ids)
    for column in ("FragmentId", "Volume", "Mass", "LevelSetVolume"):
        a = vtk_to_numpy(serial_table.GetColumnByName(column)).astype(float)[order_serial]
        b = vtk_to_numpy(table.GetColumnByName(column)).astype(float)[order]
        error = np.abs(a - b).max() / max(np.abs(a).max(), 1e-300)
        print(f"  {column}: largest difference {error:.2e} of its largest value")
        if not error <= 1e-9:
            failures.append(f"Fragment Level Set: {column} differs by {error:.3g}")

# TetGen on a surface file that one process reads (the others get empty pieces): meshed on one
# process, the same mesh as in serial.
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter  # noqa: E402
from paraview.simple import XMLPolyDataReader  # noqa: E402
surface_path = os.path.join(os.path.dirname(path), "sphere.vtp")
surface_writer = vtkXMLPolyDataWriter()
surface_writer.SetInputData(surfaces.sphere(radius=0.1, resolution=16))
surface_writer.SetFileName(surface_path)
surface_writer.Write()
ptets = TetGenTetrahedralize(Input=XMLPolyDataReader(FileName=[surface_path]))  # noqa: F821
ptets.RelativeMaxVolume = 2e-3
ptets.UpdatePipeline()
serial_tets = fracture.vtkTetGenTetrahedralize()
serial_tets.SetInputData(surfaces.sphere(radius=0.1, resolution=16))
serial_tets.SetRelativeMaxVolume(2e-3)
serial_tets.Update()


def tet_volume(grid):
    points = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    c = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    return np.linalg.det(np.stack([points[c[:, k]] - points[c[:, 0]] for k in (1, 2, 3)], axis=1)).sum() / 6


meshed = gathered(ptets)
print(f"TetGen Tetrahedralize on {ranks} ranks: {meshed.GetNumberOfCells()} tets, volume "
      f"{tet_volume(meshed):.9g} (serial {serial_tets.GetOutput().GetNumberOfCells()} tets, "
      f"{tet_volume(serial_tets.GetOutput()):.9g})")
if meshed.GetNumberOfCells() != serial_tets.GetOutput().GetNumberOfCells() or \
        not abs(tet_volume(meshed) - tet_volume(serial_tets.GetOutput())) <= 1e-12 * tet_volume(serial_tets.GetOutput()):
    failures.append("TetGen on a surface read by one process is not the serial mesh")

# Splitting and the simulation need the whole mesh in one piece: they refuse pieces (with an
# error naming the number of pieces) and make nothing.
for make, name in ((lambda: FractureSplit(Input=pseparation), "Fracture Split"),  # noqa: F821
                   (lambda: BrittleFractureSimulation(Input=pstress), "Brittle Fracture Simulation")):  # noqa: F821
    proxy = make()
    proxy.UpdatePipeline()
    cells = proxy.GetDataInformation().GetNumberOfCells()
    print(f"{name} on {ranks} pieces: {cells} cells (refused)")
    if cells != 0:
        failures.append(f"{name} made {cells} cells from distributed pieces")

if ranks < 2:
    failures.append(f"ran on {ranks} rank(s): start it with mpiexec -n 2 or more")
if failures:
    print("ERROR: " + "; ".join(failures), file=sys.stderr)
    sys.exit(1)
print(f"distributed on {ranks} ranks: the serial result")
