"""A viewer's check of a simulation's frames, independent of the simulation's own measures.

For every frame of a run (`python3 -m fracture simulate ... --out DIR`):

- pieces: face-connected components of the tets holding at least 1 % of the volume, and the
  largest one's share;
- inverted tets: det F <= 0 in the world;
- interpenetration: every surface vertex tested against every tet of the other pieces (a
  grid of the tets' boxes, then barycentric coordinates), with no exception for the vertex's
  twin across the crack it came from. The depth of such a vertex is its distance to the
  surface of the piece it is in, in median surface edges, the unit of the simulation's own
  measure (`FragmentPenetration`).

    python3 -m fracture check DIR/SCENE.pvd [--every K]

prints one line per frame and the worst of each column (NumPy and VTK only).
"""
import os
import xml.etree.ElementTree as ElementTree

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader


def read_frame(path):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    x = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    reference = vtk_to_numpy(grid.GetPointData().GetArray("ReferencePosition")).astype(float)
    tets = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    return x, reference, tets


def signed_volumes(x, tets):
    a = x[tets[:, 0]]
    return np.einsum("ij,ij->i", np.cross(x[tets[:, 1]] - a, x[tets[:, 2]] - a),
                     x[tets[:, 3]] - a) / 6.0


def faces_and_pieces(tets):
    """Boundary faces (tet, local face) and the piece of every tet (face-connected)."""
    local = np.array([[1, 2, 3], [0, 2, 3], [0, 1, 3], [0, 1, 2]])
    faces = np.sort(tets[:, local].reshape(-1, 3), axis=1)
    owner = np.repeat(np.arange(len(tets)), 4)
    _, inverse, counts = np.unique(faces, axis=0, return_inverse=True, return_counts=True)
    inverse = inverse.ravel()
    boundary = counts[inverse] == 1
    # Union-find over interior faces: the two tets sharing one.
    parent = np.arange(len(tets))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    order = np.argsort(inverse, kind="stable")
    shared = inverse[order]
    pairs = np.nonzero(shared[1:] == shared[:-1])[0]
    for k in pairs:
        a, b = root(owner[order[k]]), root(owner[order[k + 1]])
        if a != b:
            parent[max(a, b)] = min(a, b)
    piece = np.array([root(i) for i in range(len(tets))])
    return faces[boundary], owner[boundary], piece


def interpenetration(x, tets, piece, boundary_faces, face_owner, median_edge):
    """Surface vertices inside tets of other pieces: their count and the deepest, in median
    surface edges (the distance to the surface of the piece it is in)."""
    points = np.unique(boundary_faces)
    point_piece = np.empty(len(x), dtype=int)
    point_piece[tets.ravel()] = np.repeat(piece, 4)
    lo = x[tets].min(axis=1)
    hi = x[tets].max(axis=1)
    cell = max(median_edge, 1e-12)
    first = np.floor(lo / cell).astype(np.int64)
    last = np.floor(hi / cell).astype(np.int64)
    # Each tet in every grid cell its box overlaps.
    keys, owners = [], []
    span = last - first + 1
    for di in range(int(span[:, 0].max())):
        for dj in range(int(span[:, 1].max())):
            for dk in range(int(span[:, 2].max())):
                offset = np.array([di, dj, dk])
                keep = np.all(offset < span, axis=1)
                c = first[keep] + offset
                keys.append(c)
                owners.append(np.nonzero(keep)[0])
    keys = np.concatenate(keys)
    owners = np.concatenate(owners)
    base = keys.min(axis=0)
    size = keys.max(axis=0) - base + 1

    def flat(c):
        c = c - base
        return (c[:, 0] * size[1] + c[:, 1]) * size[2] + c[:, 2]

    flat_keys = flat(keys)
    order = np.argsort(flat_keys)
    flat_keys, owners = flat_keys[order], owners[order]
    pc = np.floor(x[points] / cell).astype(np.int64)
    inside_grid = np.all((pc >= base) & (pc < base + size), axis=1)
    pts = points[inside_grid]
    pk = flat(pc[inside_grid])
    start = np.searchsorted(flat_keys, pk, side="left")
    end = np.searchsorted(flat_keys, pk, side="right")
    counts = end - start
    if counts.sum() == 0:
        return 0, 0.0
    pair_point = np.repeat(pts, counts)
    pair_tet = owners[np.concatenate([np.arange(s, e) for s, e in zip(start, end)])]
    keep = point_piece[pair_point] != piece[pair_tet]
    pair_point, pair_tet = pair_point[keep], pair_tet[keep]
    a = x[tets[pair_tet, 0]]
    D = np.stack([x[tets[pair_tet, k]] - a for k in (1, 2, 3)], axis=2)
    det = np.linalg.det(D)
    good = np.abs(det) > 1e-30
    pair_point, pair_tet, a, D = pair_point[good], pair_tet[good], a[good], D[good]
    lam = np.linalg.solve(D, (x[pair_point] - a)[:, :, None])[:, :, 0]
    bary = np.column_stack([1.0 - lam.sum(axis=1), lam])
    inside = np.all(bary > 1e-9, axis=1)
    if not inside.any():
        return 0, 0.0
    pair_point, pair_tet = pair_point[inside], pair_tet[inside]
    # Depth: the distance to the containing piece's surface (its boundary triangles).
    face_piece = piece[face_owner]
    deepest = 0.0
    for p, t in set(zip(pair_point.tolist(), pair_tet.tolist())):
        mine = boundary_faces[face_piece == piece[t]]
        deepest = max(deepest, point_triangles_distance(x[p], x[mine[:, 0]], x[mine[:, 1]],
                                                        x[mine[:, 2]]))
    return len(np.unique(pair_point)), deepest / median_edge


def point_triangles_distance(q, a, b, c):
    """The distance from q to the nearest of the triangles (a, b, c) (arrays of corners)."""
    def segment(p0, p1):
        d = p1 - p0
        t = np.clip(np.einsum("ij,ij->i", q - p0, d) / np.maximum(np.einsum("ij,ij->i", d, d),
                                                                   1e-300), 0.0, 1.0)
        return np.linalg.norm(p0 + t[:, None] * d - q, axis=1)

    n = np.cross(b - a, c - a)
    area2 = np.einsum("ij,ij->i", n, n)
    height = np.einsum("ij,ij->i", q - a, n) / np.sqrt(np.maximum(area2, 1e-300))
    foot = q - height[:, None] * n / np.sqrt(np.maximum(area2, 1e-300))[:, None]
    # Barycentric signs of the foot: inside when it lies on the inner side of every edge.
    inside = np.ones(len(a), dtype=bool)
    for u, v in ((a, b), (b, c), (c, a)):
        inside &= np.einsum("ij,ij->i", np.cross(v - u, foot - u), n) >= 0.0
    edge = np.minimum(np.minimum(segment(a, b), segment(b, c)), segment(c, a))
    return float(np.where(inside, np.abs(height), edge).min())


def check(path):
    x, reference, tets = read_frame(path)
    boundary, face_owner, piece = faces_and_pieces(tets)
    volume = signed_volumes(reference, tets)
    _, piece = np.unique(piece, return_inverse=True)
    shares = np.bincount(piece, weights=volume) / volume.sum()
    inverted = int(np.count_nonzero(signed_volumes(x, tets) <= 0.0))
    edges = np.concatenate([boundary[:, [0, 1]], boundary[:, [1, 2]], boundary[:, [2, 0]]])
    median_edge = float(np.median(np.linalg.norm(x[edges[:, 0]] - x[edges[:, 1]], axis=1)))
    inside, deepest = interpenetration(x, tets, piece, boundary, face_owner, median_edge)
    return dict(tets=len(tets), pieces=int(np.count_nonzero(shares >= 0.01)),
                largest=float(shares.max()), inverted=inverted, inside=inside, deepest=deepest)


def check_run(pvd, every=1):
    """Checks every `every`-th frame (and the last) of a run's PVD, printing a line each;
    returns the worst: inverted tets, vertices inside other pieces, the deepest."""
    folder = os.path.dirname(os.path.abspath(pvd))
    frames = [(float(d.get("timestep")), os.path.join(folder, d.get("file")))
              for d in ElementTree.parse(pvd).getroot().iter("DataSet")
              if d.get("part", "0") == "0"]
    frames = frames[::every] + ([frames[-1]] if (len(frames) - 1) % every else [])
    print(f"{'time (s)':>9} {'tets':>7} {'pieces>=1%':>10} {'largest':>8} {'inverted':>8} "
          f"{'vertices inside others':>22} {'deepest (edges)':>15}")
    worst = dict(inverted=0, inside=0, deepest=0.0)
    for time, path in frames:
        r = check(path)
        print(f"{time:9.4f} {r['tets']:7d} {r['pieces']:10d} {r['largest']:8.3f} "
              f"{r['inverted']:8d} {r['inside']:22d} {r['deepest']:15.3f}")
        for key in worst:
            worst[key] = max(worst[key], r[key])
    print(f"worst: {worst['inverted']} inverted tets, {worst['inside']} vertices inside other "
          f"pieces, the deepest {worst['deepest']:.3f} median surface edges")
    return worst
