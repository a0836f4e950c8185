"""Examples/calculix_notched_bar.pvsm in pvpython: the state loads with the plugin, finds the
example's notched_bar.vtu in the folder given (ParaView's data-directory search), and its
Fracture Criterion tags the candidates the filter tags from Python on the same file."""
import os
import sys

from paraview.simple import FindSource, LoadPlugin, LoadState

LoadPlugin(os.environ["FRACTURE_PLUGIN"], remote=False, ns=globals())
state, folder = sys.argv[1], sys.argv[2]
LoadState(state, data_directory=folder)
criterion = FindSource("FractureCriterion")
criterion.UpdatePipeline()
candidates = criterion.GetDataInformation().GetPointDataInformation().GetArrayInformation(
    "FractureCandidate")
from paraview import servermanager  # noqa: E402
tagged = servermanager.Fetch(criterion)
values = tagged.GetPointData().GetArray("FractureCandidate")
count = sum(int(values.GetValue(p)) for p in range(tagged.GetNumberOfPoints()))
# The same criterion through the Python package, on the same file and threshold.
from vtkmodules.vtkCommonDataModel import vtkDataObject  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader  # noqa: E402
import fracture  # noqa: E402
reader = vtkXMLUnstructuredGridReader()
reader.SetFileName(os.path.join(folder, "notched_bar.vtu"))
direct = fracture.vtkFractureCriterion()
direct.SetInputConnection(reader.GetOutputPort())
direct.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "S")
direct.SetCriterionToMaxPrincipalStress()
direct.SetThreshold(criterion.Threshold)
direct.Update()
expected = direct.GetNumberOfCandidates()
print(f"state: {count} candidate nodes (the filter from Python: {expected})")
if candidates is None or count == 0 or count != expected:
    print("ERROR: the state's criterion does not tag what the example does", file=sys.stderr)
    sys.exit(1)
