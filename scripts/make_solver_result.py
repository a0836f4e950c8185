#!/usr/bin/env python3
"""Writes Data/plate_with_hole_S.vtu: a result laid out the way FE solvers export it.

A square plate with a central circular hole (radius A = 0.01 m) under a remote uniaxial
tension SIGMA along x, meshed with hexahedra in polar layout, carrying Kirsch's analytic plane
stress field as a 6-component `S` array (XX YY ZZ XY YZ XZ, single precision, the way
CalculiX or Abaqus exports to VTU write nodal and element stresses), on points and on cells.
The largest principal stress, 3 SIGMA, sits at the hole's edge at (0, +-A), along x.

    /usr/bin/python3 scripts/make_solver_result.py [OUT.vtu]
"""
import math
import os
import sys

from vtkmodules.vtkCommonCore import vtkFloatArray, vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_HEXAHEDRON, vtkUnstructuredGrid
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

A, R, THICKNESS, SIGMA = 0.01, 0.08, 0.002, 1.0e6
NR, NT = 24, 96


def kirsch(x, y):
    """Plane-stress Kirsch solution, Cartesian (sxx, syy, sxy)."""
    r2 = x * x + y * y
    t = math.atan2(y, x)
    a2 = A * A / r2
    a4 = a2 * a2
    c2, s2 = math.cos(2 * t), math.sin(2 * t)
    srr = SIGMA / 2 * (1 - a2) + SIGMA / 2 * (1 - 4 * a2 + 3 * a4) * c2
    stt = SIGMA / 2 * (1 + a2) - SIGMA / 2 * (1 + 3 * a4) * c2
    srt = -SIGMA / 2 * (1 + 2 * a2 - 3 * a4) * s2
    c, s = math.cos(t), math.sin(t)
    sxx = srr * c * c + stt * s * s - 2 * srt * s * c
    syy = srr * s * s + stt * c * c + 2 * srt * s * c
    sxy = (srr - stt) * s * c + srt * (c * c - s * s)
    return sxx, syy, sxy


def plate():
    points = vtkPoints()
    pid = {}
    for k, z in enumerate((0.0, THICKNESS)):
        for i in range(NR + 1):
            r = A * (R / A) ** (i / NR)  # graded towards the hole
            for j in range(NT):
                t = 2 * math.pi * j / NT
                pid[(i, j, k)] = points.InsertNextPoint(r * math.cos(t), r * math.sin(t), z)
    grid = vtkUnstructuredGrid()
    grid.SetPoints(points)
    for i in range(NR):
        for j in range(NT):
            jn = (j + 1) % NT
            grid.InsertNextCell(VTK_HEXAHEDRON, 8, [
                pid[(i, j, 0)], pid[(i + 1, j, 0)], pid[(i + 1, jn, 0)], pid[(i, jn, 0)],
                pid[(i, j, 1)], pid[(i + 1, j, 1)], pid[(i + 1, jn, 1)], pid[(i, jn, 1)]])

    def stress_array(locations):
        s = vtkFloatArray()
        s.SetName("S")
        s.SetNumberOfComponents(6)
        for x, y in locations:
            sxx, syy, sxy = kirsch(x, y)
            s.InsertNextTuple6(sxx, syy, 0.0, sxy, 0.0, 0.0)
        return s

    grid.GetPointData().AddArray(stress_array(
        [grid.GetPoint(p)[:2] for p in range(grid.GetNumberOfPoints())]))
    centres = []
    for c in range(grid.GetNumberOfCells()):
        ids = grid.GetCell(c).GetPointIds()
        xs = [grid.GetPoint(ids.GetId(k)) for k in range(8)]
        centres.append((sum(p[0] for p in xs) / 8, sum(p[1] for p in xs) / 8))
    grid.GetCellData().AddArray(stress_array(centres))
    return grid


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "Data", "plate_with_hole_S.vtu")
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetFileName(out)
    writer.SetInputData(plate())
    writer.SetDataModeToBinary()
    writer.SetCompressorTypeToZLib()
    writer.Write()
    print(out)


if __name__ == "__main__":
    main()
