#!/usr/bin/env python3
"""Writes the bundled closed surfaces to Data/ (metres). Run with /usr/bin/python3 or pvpython.

    /usr/bin/python3 scripts/make_data.py [OUTDIR]
"""
import os
import sys

import importlib.util

from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

# fracture/surfaces.py needs only vtkmodules: load it without the built package.
_spec = importlib.util.spec_from_file_location("surfaces", os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "Python", "fracture", "surfaces.py"))
surfaces = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(surfaces)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "Data")
    os.makedirs(out, exist_ok=True)
    for name, make in surfaces.SURFACES.items():
        pd = make()
        w = vtkXMLPolyDataWriter()
        w.SetFileName(os.path.join(out, name + ".vtp"))
        w.SetInputData(pd)
        w.SetDataModeToBinary()
        w.SetCompressorTypeToZLib()
        w.Write()
        print(f"{name}.vtp: {pd.GetNumberOfPoints()} points, {pd.GetNumberOfPolys()} triangles")


if __name__ == "__main__":
    main()
