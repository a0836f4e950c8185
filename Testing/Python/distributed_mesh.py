"""The mesh both MPI tests (pvbatch_distributed.py, pvbatch_ghost_cells.py) compare against
its serial results: a TetGen sphere with a smooth, non-uniform point Displacement (so that the
stresses, nodal forces and separation tensor differ from tet to tet)."""
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import fracture
from fracture import surfaces


def deformed_sphere():
    """The mesh (a vtkUnstructuredGrid with point `Displacement`) and its points X."""
    tetgen = fracture.vtkTetGenTetrahedralize()
    tetgen.SetInputData(surfaces.sphere(radius=0.1, resolution=16))
    tetgen.SetRelativeMaxVolume(2e-3)
    tetgen.Update()
    mesh = tetgen.GetOutput()
    X = vtk_to_numpy(mesh.GetPoints().GetData())
    u = np.stack([0.02 * X[:, 0] ** 2 / 0.1, 0.01 * X[:, 1] * X[:, 2] / 0.1, 0.005 * X[:, 2]],
                 axis=1)
    displacement = numpy_to_vtk(np.ascontiguousarray(u), deep=1)
    displacement.SetName("Displacement")
    mesh.GetPointData().AddArray(displacement)
    return mesh, X
