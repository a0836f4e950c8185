"""CalculiX results (.frd) as VTK data: the nodes, the elements (C3D4, C3D8, C3D10, C3D20)
and the last step's nodal DISP (point `Displacement`) and STRESS (point `S`, components named
SXX SYY SZZ SXY SYZ SZX as CalculiX writes them, so that vtkFractureCriterion reads them in
the right order).

The .frd is CalculiX's ASCII result file: blocks `2C` (nodes), `3C` (elements) and `-4 NAME`
result blocks, each line a record key (` -1` data, ` -2` continued connectivity, ` -3` end),
then fixed-width fields: 10 characters for ids, 12 for values (which may touch: no space
between them). VTK has no reader for it; this is what the command line and the tests use.
"""
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_QUADRATIC_HEXAHEDRON,
                                           VTK_QUADRATIC_TETRA, VTK_TETRA, vtkUnstructuredGrid)

# frd element type: VTK type, nodes. CalculiX's node orders of these match VTK's.
ELEMENT_TYPES = {1: (VTK_HEXAHEDRON, 8), 3: (VTK_TETRA, 4), 4: (VTK_QUADRATIC_HEXAHEDRON, 20),
                 6: (VTK_QUADRATIC_TETRA, 10)}
ARRAYS = {"DISP": ("Displacement", 3), "STRESS": ("S", 6)}


def _values(line, count):
    """Up to `count` 12-character values after the id (DISP declares 4 components, writes 3)."""
    count = min(count, (len(line.rstrip()) - 13) // 12)
    return [float(line[13 + 12 * k:25 + 12 * k]) for k in range(count)]


def read_frd(path):
    """The mesh and the last step's nodal displacement and stress of a CalculiX .frd file."""
    with open(path) as f:
        lines = f.read().splitlines()
    nodes, elements, results = {}, [], {}
    i = 0
    while i < len(lines):
        line = lines[i]
        key = line[:6].strip()
        if key == "2C":  # nodes: -1, id, x, y, z
            i += 1
            while not lines[i].startswith(" -3"):
                nodes[int(lines[i][3:13])] = _values(lines[i], 3)
                i += 1
        elif key == "3C":  # elements: -1 id type group material, then -2 lines of node ids
            i += 1
            while not lines[i].startswith(" -3"):
                kind = int(lines[i][13:18])
                if kind not in ELEMENT_TYPES:
                    raise SystemExit(f"fracture: {path}: frd element type {kind} is not one of "
                                     f"C3D8, C3D4, C3D20, C3D10 (frd types {sorted(ELEMENT_TYPES)})")
                vtk_type, n = ELEMENT_TYPES[kind]
                ids = []
                i += 1
                while len(ids) < n:
                    text = lines[i][3:]
                    ids += [int(text[10 * k:10 * k + 10]) for k in range(len(text) // 10)]
                    i += 1
                elements.append((vtk_type, ids[:n]))
                continue
        elif line.startswith(" -4"):  # a result block: -4 NAME components, -5 lines, -1 data
            name = line[3:13].strip()
            components = int(line[13:18])
            i += 1
            while lines[i].startswith(" -5"):
                i += 1
            block = {}
            while not lines[i].startswith(" -3"):
                block[int(lines[i][3:13])] = _values(lines[i], components)
                i += 1
            if name in ARRAYS:
                results[name] = block  # later steps replace earlier ones
        i += 1
    if not nodes or not elements:
        raise SystemExit(f"fracture: {path}: no nodes or no elements (is it a CalculiX .frd?)")
    order = sorted(nodes)
    index = {n: k for k, n in enumerate(order)}
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for n in order:
        points.InsertNextPoint(*nodes[n])
    grid = vtkUnstructuredGrid()
    grid.SetPoints(points)
    for vtk_type, ids in elements:
        grid.InsertNextCell(vtk_type, len(ids), [index[n] for n in ids])
    for key, block in results.items():
        name, width = ARRAYS[key]
        array = vtkDoubleArray()
        array.SetName(name)
        array.SetNumberOfComponents(width)
        if key == "STRESS":
            for k, component in enumerate(("SXX", "SYY", "SZZ", "SXY", "SYZ", "SZX")):
                array.SetComponentName(k, component)
        for n in order:
            array.InsertNextTuple(block.get(n, [0.0] * width)[:width])
        grid.GetPointData().AddArray(array)
    return grid
