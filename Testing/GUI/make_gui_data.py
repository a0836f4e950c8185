"""Writes the inputs of the ParaView GUI tests into the folder given: the bundled bowl
tetrahedralized coarsely, with a point Displacement (a 2 % squeeze of its rim) and a point
Velocity (falling at 3 m/s)."""
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

from fracture import scenes, surfaces, vtkTetGenTetrahedralize

folder = sys.argv[1]
os.makedirs(folder, exist_ok=True)
tetgen = vtkTetGenTetrahedralize()
tetgen.SetInputData(scenes._moved(surfaces.bowl(arc_segments=4, segments=12), 0, 0, 0.001))
tetgen.SetMaxVolume(5e-5)
tetgen.Update()
bowl = tetgen.GetOutput()
X = vtk_to_numpy(bowl.GetPoints().GetData())
u = np.zeros_like(X)
u[:, 0] = -0.02 * X[:, 0] * np.clip(X[:, 2] / 0.1, 0, 1)
for name, values in (("Displacement", u), ("Velocity", np.tile([0.0, 0.0, -3.0], (len(X), 1)))):
    array = numpy_to_vtk(np.ascontiguousarray(values), deep=1)
    array.SetName(name)
    bowl.GetPointData().AddArray(array)
writer = vtkXMLUnstructuredGridWriter()
writer.SetInputData(bowl)
writer.SetFileName(os.path.join(folder, "gui_bowl.vtu"))
writer.Write()
print(f"{bowl.GetNumberOfCells()} tets")
