"""The filters on pieces that arrive with ghost cells (`mpiexec -n N pvbatch --symmetric`).

Every rank builds the same sphere mesh, keeps the tets whose centres fall in its slab of x
and, as ghost cells (vtkGhostType DUPLICATECELL), every other tet that shares a point with
them; points are owned by the lowest rank whose own tets use them (the others flag them
DUPLICATEPOINT). Elastic Stress and Fracture Criterion (on the cell CauchyStress) then run on
the pieces, which make no exchange of their own (the owned points see all their cells), and
each owned point's NodalForce, SeparationTensor and FractureMargin must equal the serial
result to 1e-12 of its largest value, each point owned exactly once."""
import os
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkDataSetAttributes
from vtkmodules.vtkFiltersCore import vtkExtractCells
from vtkmodules.vtkParallelCore import vtkMultiProcessController

import fracture
from distributed_mesh import deformed_sphere  # beside this script

controller = vtkMultiProcessController.GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()

mesh, X = deformed_sphere()
point_ids = numpy_to_vtk(np.arange(len(X), dtype=np.int64), deep=1)
point_ids.SetName("MeshPointId")  # to find a piece's points in the whole mesh
mesh.GetPointData().AddArray(point_ids)


def run(grid, piece, pieces):
    stress = fracture.vtkElasticStress()
    stress.SetInputData(grid)
    criterion = fracture.vtkFractureCriterion()
    criterion.SetInputConnection(stress.GetOutputPort())
    criterion.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, "CauchyStress")
    criterion.SetCriterionToMaxPrincipalStress()
    criterion.SetThreshold(5e5)
    criterion.UpdatePiece(piece, pieces, 0)
    return stress.GetOutput(), criterion.GetOutput()


# Each tet's rank by its centre's slab; a rank's piece: its tets, then the ghosts around them.
conn = vtk_to_numpy(mesh.GetCells().GetConnectivityArray()).reshape(-1, 4)
centre = X[conn].mean(axis=1)[:, 0]
edges = np.quantile(centre, np.linspace(0, 1, ranks + 1))
owner = np.clip(np.searchsorted(edges, centre, side="right") - 1, 0, ranks - 1)
point_owner = np.full(len(X), ranks)
for r in range(ranks - 1, -1, -1):
    point_owner[np.unique(conn[owner == r])] = r
mine = owner == rank
touched = np.zeros(len(X), bool)
touched[conn[mine].ravel()] = True
keep = np.nonzero(mine | touched[conn].any(axis=1))[0]
ids = vtkIdList()
for c in keep:
    ids.InsertNextId(int(c))
extract = vtkExtractCells()
extract.SetInputData(mesh)
extract.SetCellList(ids)
extract.Update()
piece = extract.GetOutput()
original = vtk_to_numpy(piece.GetPointData().GetArray("MeshPointId"))
cell_ghost = np.where(mine[keep], 0, vtkDataSetAttributes.DUPLICATECELL).astype(np.uint8)
point_ghost = np.where(point_owner[original] == rank, 0, vtkDataSetAttributes.DUPLICATEPOINT)
for data, values in ((piece.GetCellData(), cell_ghost), (piece.GetPointData(), point_ghost)):
    array = numpy_to_vtk(values.astype(np.uint8), deep=1)
    array.SetName(vtkDataSetAttributes.GhostArrayName())
    data.AddArray(array)

stress, tagged = run(piece, rank, ranks)
owned = vtk_to_numpy(tagged.GetPointData().GetArray("vtkGhostType")) == 0
names = ("NodalForce", "SeparationTensor", "FractureMargin")
values = {name: vtk_to_numpy((stress if name != "FractureMargin" else tagged)
                             .GetPointData().GetArray(name)).reshape(len(original), -1)[owned]
          for name in names}
folder = sys.argv[1] if len(sys.argv) > 1 else tempfile.gettempdir()
np.savez(os.path.join(folder, f"ghost_piece_{rank}.npz"), ids=original[owned], **values)
controller.Barrier()

if rank == 0:
    serial_stress, serial_tagged = run(mesh, 0, 1)
    ids = np.concatenate([np.load(os.path.join(folder, f"ghost_piece_{r}.npz"))["ids"]
                          for r in range(ranks)])
    failures = []
    if len(ids) != len(X) or len(np.unique(ids)) != len(X):
        failures.append(f"{len(ids)} owned points ({len(np.unique(ids))} distinct), {len(X)} in the mesh")
    for name in names:
        got = np.concatenate([np.load(os.path.join(folder, f"ghost_piece_{r}.npz"))[name]
                              for r in range(ranks)])
        want = vtk_to_numpy((serial_stress if name != "FractureMargin" else serial_tagged)
                            .GetPointData().GetArray(name)).reshape(len(X), -1)[ids]
        error = np.abs(got - want).max() / np.abs(want).max()
        print(f"{name}: largest difference {error:.2e} of its largest value, {ranks} pieces with ghost cells")
        if not error <= 1e-12:
            failures.append(f"{name} differs by {error:.3g}")
    if failures:
        print("ERROR: " + "; ".join(failures), file=sys.stderr)
        sys.exit(1)
    print(f"pieces with ghost cells on {ranks} ranks: the serial result")
