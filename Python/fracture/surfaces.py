"""Closed triangle surfaces of the bundled scenes, built from their dimensions.

Everything is in metres. Each function returns a vtkPolyData of outward-oriented triangles
with merged points (a closed, manifold surface that vtkTetGenTetrahedralize accepts).
``scripts/make_data.py`` writes them to ``Data/``; the scenes and tests call them directly.
"""
import math

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkDelaunay2D, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource


def _polydata(points, polygons):
    """vtkPolyData from a point list and polygons (vertex index lists), triangulated."""
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    for p in points:
        pts.InsertNextPoint(*p)
    cells = vtkCellArray()
    for poly in polygons:
        cells.InsertNextCell(len(poly), list(poly))
    pd = vtkPolyData()
    pd.SetPoints(pts)
    pd.SetPolys(cells)
    clean = vtkCleanPolyData()  # merges exactly coincident points of adjacent faces
    clean.SetInputData(pd)
    clean.SetTolerance(0.0)
    tri = vtkTriangleFilter()
    tri.SetInputConnection(clean.GetOutputPort())
    tri.Update()
    out = vtkPolyData()
    out.ShallowCopy(tri.GetOutput())
    return out


def _box_faces(x0, x1):
    """8 corners and 6 outward quads of the axis-aligned box [x0, x1]."""
    pts = [(x, y, z) for z in (x0[2], x1[2]) for y in (x0[1], x1[1]) for x in (x0[0], x1[0])]
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    return pts, quads


def box(x0, x1):
    """Axis-aligned box from corner x0 to corner x1."""
    return _polydata(*_box_faces(x0, x1))


def glass_slab(size=(0.5, 0.5), thickness=0.02, fine=None):
    """A square glass pane lying in the xy plane, its bottom face at z = 0.

    With ``fine = (x, y, edge, radius)`` its faces are triangulated finer around (x, y): the
    edge length is ``edge`` within ``radius`` and grows by half the distance beyond, up to the
    pane's thickness. The point array ``MeshSize`` carries that edge length, so that
    vtkTetGenTetrahedralize grades the inside the same way (a crack can then run through
    several tets of the thickness where the pane is struck).
    """
    if fine is None:
        return box((0.0, 0.0, 0.0), (size[0], size[1], thickness))
    cx, cy, edge, radius = fine

    def spacing(x, y):
        return min(thickness, edge + 0.5 * max(0.0, math.hypot(x - cx, y - cy) - radius))

    # The border, walked counter-clockwise with the local spacing (the corners kept).
    corners = [(0.0, 0.0), (size[0], 0.0), (size[0], size[1]), (0.0, size[1])]
    border = []
    for (x0, y0), (x1, y1) in zip(corners, corners[1:] + corners[:1]):
        length, t = math.hypot(x1 - x0, y1 - y0), 0.0
        while True:
            border.append((x0 + (x1 - x0) * t / length, y0 + (y1 - y0) * t / length))
            h = spacing(*border[-1])
            if t + 1.5 * h > length:  # the last gap, up to the next corner: 0.5 h to 1.5 h
                break
            t += h
    # Inside: rings around (x, y), one spacing apart, each with points one spacing apart.
    inside, r = [(cx, cy)], spacing(cx, cy)
    while r < math.hypot(*size):
        h = spacing(cx + r, cy)
        n = max(6, round(2.0 * math.pi * r / h))
        for k in range(n):
            a = 2.0 * math.pi * (k + 0.5 * (len(inside) % 2)) / n
            x, y = cx + r * math.cos(a), cy + r * math.sin(a)
            margin = 0.5 * spacing(x, y)
            if margin < x < size[0] - margin and margin < y < size[1] - margin:
                inside.append((x, y))
        r += h
    xy = border + inside
    flat = vtkPolyData()
    flat.SetPoints(vtkPoints())
    for x, y in xy:
        flat.GetPoints().InsertNextPoint(x, y, 0.0)
    delaunay = vtkDelaunay2D()
    delaunay.SetInputData(flat)
    delaunay.Update()
    n = len(xy)
    polygons = []
    ids = vtkIdList()
    triangles = delaunay.GetOutput().GetPolys()
    triangles.InitTraversal()
    while triangles.GetNextCell(ids):
        a, b, c = (ids.GetId(k) for k in range(3))
        (xa, ya), (xb, yb), (xc, yc) = xy[a], xy[b], xy[c]
        if (xb - xa) * (yc - ya) - (yb - ya) * (xc - xa) < 0.0:
            b, c = c, b
        polygons += [(a, c, b), (a + n, b + n, c + n)]  # bottom faces down, top faces up
    m = len(border)
    polygons += [(k, (k + 1) % m, (k + 1) % m + n, k + n) for k in range(m)]
    slab = _polydata([(x, y, 0.0) for x, y in xy] + [(x, y, thickness) for x, y in xy], polygons)
    sizes = vtkDoubleArray()
    sizes.SetName("MeshSize")
    for i in range(slab.GetNumberOfPoints()):
        x, y, _ = slab.GetPoint(i)
        sizes.InsertNextValue(spacing(x, y))
    slab.GetPointData().AddArray(sizes)
    return slab


def wall_on_ground(length=2.0, thickness=0.2, height=1.2, margin=0.2, slab_thickness=0.1):
    """An adobe wall standing on a ground slab, as one closed surface.

    The wall occupies [0, length] x [-thickness/2, thickness/2] x [0, height]; the slab lies
    under it, `margin` wider on every side, from z = -slab_thickness to z = 0. The slab's top
    face is a frame of four trapezoids around the wall's footprint, so the union is closed.
    """
    t = thickness / 2
    # Slab corners 0-7 (bottom 0-3, top 4-7), footprint 8-11, wall top 12-15.
    sx0, sx1, sy0, sy1 = -margin, length + margin, -t - margin, t + margin
    pts = [(sx0, sy0, -slab_thickness), (sx1, sy0, -slab_thickness),
           (sx1, sy1, -slab_thickness), (sx0, sy1, -slab_thickness),
           (sx0, sy0, 0.0), (sx1, sy0, 0.0), (sx1, sy1, 0.0), (sx0, sy1, 0.0),
           (0.0, -t, 0.0), (length, -t, 0.0), (length, t, 0.0), (0.0, t, 0.0),
           (0.0, -t, height), (length, -t, height), (length, t, height), (0.0, t, height)]
    polys = [(0, 3, 2, 1),                                        # slab bottom
             (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7),  # slab sides
             (4, 5, 9, 8), (5, 6, 10, 9), (6, 7, 11, 10), (7, 4, 8, 11),  # slab top frame
             (8, 9, 13, 12), (9, 10, 14, 13), (10, 11, 15, 14), (11, 8, 12, 15),  # wall sides
             (12, 13, 14, 15)]                                    # wall top
    return _polydata(pts, polys)


def revolve(profile, segments):
    """Surface of revolution about the z axis of a profile [(r, z), ...].

    The profile runs from the axis (r = 0) back to the axis, counter-clockwise in the (r, z)
    half-plane so that the surface faces outward; its end points become the two poles.
    """
    assert profile[0][0] == 0.0 and profile[-1][0] == 0.0
    ring = profile[1:-1]
    pts = [(0.0, 0.0, profile[0][1])]
    for k in range(segments):
        a = 2 * math.pi * k / segments
        c, s = math.cos(a), math.sin(a)
        pts.extend((r * c, r * s, z) for r, z in ring)
    pts.append((0.0, 0.0, profile[-1][1]))
    n, last = len(ring), len(pts) - 1

    def idx(k, i):
        return 1 + (k % segments) * n + i

    polys = []
    for k in range(segments):
        polys.append((0, idx(k + 1, 0), idx(k, 0)))
        for i in range(n - 1):
            polys.append((idx(k, i), idx(k + 1, i), idx(k + 1, i + 1), idx(k, i + 1)))
        polys.append((idx(k, n - 1), idx(k + 1, n - 1), last))
    # Orientation: the profile's winding decides; fix it from the signed volume.
    pd = _polydata(pts, polys)
    return pd if _signed_volume(pd) > 0 else _polydata(pts, [p[::-1] for p in polys])


def _signed_volume(pd):
    vol = 0.0
    pts = pd.GetPoints()
    polys = pd.GetPolys()
    polys.InitTraversal()
    from vtkmodules.vtkCommonCore import vtkIdList
    ids = vtkIdList()
    while polys.GetNextCell(ids):
        a, b, c = (pts.GetPoint(ids.GetId(i)) for i in range(3))
        vol += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0
    return vol


def bowl(radius=0.1, thickness=0.012, foot_radius=0.045, foot_height=0.01, rim_angle=0.0,
         arc_segments=12, segments=40):
    """A thick hemispherical bowl on a flat annular foot, opening upward.

    Outer sphere radius `radius`, inner radius `radius - thickness`, centre at
    z = radius + foot_height; the foot is a cylinder of `foot_radius` under the shell,
    cut flat at z = 0. `rim_angle` (radians below the equator) trims the rim.
    """
    zc = radius + foot_height
    ri = radius - thickness
    # Where the outer sphere meets the foot cylinder.
    a_foot = math.asin(foot_radius / radius)
    a_rim = math.pi / 2 - rim_angle
    prof = [(0.0, 0.0), (foot_radius, 0.0), (foot_radius, zc - radius * math.cos(a_foot))]
    for i in range(1, arc_segments + 1):
        a = a_foot + (a_rim - a_foot) * i / arc_segments
        prof.append((radius * math.sin(a), zc - radius * math.cos(a)))
    for i in range(arc_segments + 1):
        a = a_rim * (1 - i / arc_segments)
        prof.append((ri * math.sin(a), zc - ri * math.cos(a)))
    prof[-1] = (0.0, prof[-1][1])
    return revolve(prof, segments)


def sphere(radius=0.1, resolution=24, center=(0.0, 0.0, 0.0)):
    """A UV sphere of 2 * resolution * (resolution - 2) triangles."""
    src = vtkSphereSource()
    src.SetRadius(radius)
    src.SetCenter(*center)
    src.SetThetaResolution(resolution)
    src.SetPhiResolution(resolution)
    src.SetOutputPointsPrecision(1)  # double
    src.Update()
    out = vtkPolyData()
    out.ShallowCopy(src.GetOutput())
    return out


def notched_bar(length=0.2, width=0.02, height=0.02, notch_depth=0.005, notch_width=0.004):
    """A square bar along x with a V notch across its top face at mid-length."""
    m = length / 2
    prof = [(0.0, 0.0), (length, 0.0), (length, height), (m + notch_width / 2, height),
            (m, height - notch_depth), (m - notch_width / 2, height), (0.0, height)]
    n = len(prof)
    pts = [(x, 0.0, z) for x, z in prof] + [(x, width, z) for x, z in prof]
    # The two caps are non-convex heptagons; vtkTriangleFilter ear-cuts them.
    polys = [tuple(range(n)), tuple(range(2 * n - 1, n - 1, -1))]
    polys += [(i, n + i, n + (i + 1) % n, (i + 1) % n) for i in range(n)]
    pd = _polydata(pts, polys)
    return pd if _signed_volume(pd) > 0 else _polydata(pts, [p[::-1] for p in polys])


SURFACES = {
    "glass_slab": glass_slab,
    "wall": wall_on_ground,
    "bowl": bowl,
    "sphere": sphere,
    "notched_bar": notched_bar,
}
