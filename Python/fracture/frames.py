"""A viewer's check of a simulation's frames, independent of the simulation's own measures.

For every frame of a run (`python3 -m fracture simulate ... --out DIR`):

- pieces: face-connected components of the tets holding at least 1 % of the volume, and the
  largest one's share;
- inverted tets: det F <= 0 in the world;
- interpenetration: every surface vertex tested against every tet of the other pieces (a
  grid of the tets' boxes, then barycentric coordinates), with no exception for the vertex's
  twin across the crack it came from. The depth of such a vertex is its distance to the
  surface of the piece it is in, in median surface edges, the unit of the simulation's own
  measure (`FragmentPenetration`); and the same for the points at every eighth of every surface
  edge ("edge points"), which see an edge passing through another piece with both its ends
  outside;
- the remesher's invariants (DESIGN.md, "Splitting"), in material coordinates: no face in
  more than two tets, every tet's material volume positive, the two sides of every crack
  coincident faces of opposite orientation (a boundary face with no such twin is outer
  surface, whose area no split changes), the material volume and the outer surface's area as
  in the first frame, and cell `FragmentId` equal to the face-connected components.

    python3 -m fracture check DIR/SCENE.pvd [--every K]

prints one line per frame and the worst of each column (NumPy and VTK only).
"""
import os
import xml.etree.ElementTree as ElementTree

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader


def read_frame(path):
    """World points, ReferencePosition, tets and cell FragmentId (None without it)."""
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    return grid_arrays(reader.GetOutput())


def grid_arrays(grid):
    """read_frame's arrays of a tet grid in memory."""
    x = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    reference = vtk_to_numpy(grid.GetPointData().GetArray("ReferencePosition")).astype(float)
    tets = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    ids = grid.GetCellData().GetArray("FragmentId")
    return x, reference, tets, None if ids is None else vtk_to_numpy(ids).astype(np.int64)


def signed_volumes(x, tets):
    a = x[tets[:, 0]]
    return np.einsum("ij,ij->i", np.cross(x[tets[:, 1]] - a, x[tets[:, 2]] - a),
                     x[tets[:, 3]] - a) / 6.0


# The faces of a tet (0, 1, 2, 3) opposite each vertex, outward when its volume is positive.
OUTWARD_FACES = np.array([[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]])


def faces_and_pieces(tets):
    """Boundary faces (outward for positive tets), their tets, the piece of every tet
    (face-connected), and how many faces more than two tets share."""
    oriented = tets[:, OUTWARD_FACES].reshape(-1, 3)
    owner = np.repeat(np.arange(len(tets)), 4)
    _, inverse, counts = np.unique(np.sort(oriented, axis=1), axis=0, return_inverse=True,
                                   return_counts=True)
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
    return oriented[boundary], owner[boundary], piece, int(np.count_nonzero(counts > 2))


def point_pieces(x, tets, piece):
    """The piece of each point (of its last tet: a point two pieces share belongs to either)."""
    point_piece = np.empty(len(x), dtype=int)
    point_piece[tets.ravel()] = np.repeat(piece, 4)
    return point_piece


def interpenetration(x, tets, piece, boundary_faces, face_owner, median_edge):
    """Surface vertices inside tets of other pieces: their count and the deepest, in median
    surface edges (the distance to the surface of the piece it is in)."""
    points = np.unique(boundary_faces)
    point_piece = point_pieces(x, tets, piece)
    inside, deepest = inside_other_pieces(x[points], point_piece[points], x, tets, piece,
                                          boundary_faces, face_owner, median_edge)
    return len(inside), deepest / median_edge


def edges_interpenetration(x, tets, piece, boundary_faces, face_owner, median_edge):
    """The points at every eighth of every surface edge inside tets of other pieces (an edge
    through another piece with both its ends outside; the simulation's contact pushes the
    middles of its sharp ridges, this looks along every edge): the deepest, in median surface
    edges."""
    point_piece = point_pieces(x, tets, piece)
    edges = np.unique(np.sort(np.concatenate([boundary_faces[:, [0, 1]], boundary_faces[:, [1, 2]],
                                              boundary_faces[:, [2, 0]]]), axis=1), axis=0)
    along = np.concatenate([x[edges[:, 0]] + t * (x[edges[:, 1]] - x[edges[:, 0]])
                            for t in np.arange(1, 8) / 8.0])
    _, deepest = inside_other_pieces(along, np.tile(point_piece[edges[:, 0]], 7), x, tets, piece,
                                     boundary_faces, face_owner, median_edge)
    return deepest / median_edge


def inside_other_pieces(q, q_piece, x, tets, piece, boundary_faces, face_owner, cell):
    """Which of the points q (of pieces q_piece) lie inside tets of other pieces, and the
    deepest of them: its distance to the surface of the piece it is in (a grid of cell size
    over the tets' boxes, then barycentric coordinates)."""
    lo = x[tets].min(axis=1)
    hi = x[tets].max(axis=1)
    cell = max(cell, 1e-12)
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
    pc = np.floor(q / cell).astype(np.int64)
    inside_grid = np.nonzero(np.all((pc >= base) & (pc < base + size), axis=1))[0]
    pk = flat(pc[inside_grid])
    start = np.searchsorted(flat_keys, pk, side="left")
    end = np.searchsorted(flat_keys, pk, side="right")
    counts = end - start
    if counts.sum() == 0:
        return np.zeros(0, dtype=int), 0.0
    pair_point = np.repeat(inside_grid, counts)
    pair_tet = owners[np.concatenate([np.arange(s, e) for s, e in zip(start, end)])]
    keep = q_piece[pair_point] != piece[pair_tet]
    pair_point, pair_tet = pair_point[keep], pair_tet[keep]
    a = x[tets[pair_tet, 0]]
    D = np.stack([x[tets[pair_tet, k]] - a for k in (1, 2, 3)], axis=2)
    det = np.linalg.det(D)
    good = np.abs(det) > 1e-30
    pair_point, pair_tet, a, D = pair_point[good], pair_tet[good], a[good], D[good]
    lam = np.linalg.solve(D, (q[pair_point] - a)[:, :, None])[:, :, 0]
    bary = np.column_stack([1.0 - lam.sum(axis=1), lam])
    inside = np.all(bary > 1e-9, axis=1)
    if not inside.any():
        return np.zeros(0, dtype=int), 0.0
    pair_point, pair_tet = pair_point[inside], pair_tet[inside]
    # Depth: the distance to the containing piece's surface (its boundary triangles).
    face_piece = piece[face_owner]
    deepest = 0.0
    for p, t in set(zip(pair_point.tolist(), pair_tet.tolist())):
        mine = boundary_faces[face_piece == piece[t]]
        deepest = max(deepest, point_triangles_distance(q[p], x[mine[:, 0]], x[mine[:, 1]],
                                                        x[mine[:, 2]]))
    return np.unique(pair_point), deepest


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


def mesh_invariants(reference, volume, boundary, piece, fragment_id=None):
    """The remesher's invariants on one frame, in material coordinates (volume: the tets'
    material volumes; boundary: the outward boundary faces): the smallest tet's volume over
    the median's, the material volume, crack faces whose coincident twin is missing or not of
    the opposite orientation (a boundary face without any coincident face is outer surface: its
    area is returned), and whether FragmentId (when given) numbers the pieces `piece`."""
    a, b, c = (reference[boundary[:, k]] for k in range(3))
    normal = 0.5 * np.cross(b - a, c - a)  # outward, area-weighted
    # Coincident faces: the same three material points (duplicated nodes copy theirs, and
    # both sides of a cut edge take the same parameter), on a grid of 1e-9 of the body.
    scale = 1e-9 * max(float(np.ptp(reference, axis=0).max()), 1e-300)
    _, material_point = np.unique(np.round(reference / scale).astype(np.int64), axis=0,
                                  return_inverse=True)
    keys = np.sort(material_point.ravel()[boundary], axis=1)
    _, group, sizes = np.unique(keys, axis=0, return_inverse=True, return_counts=True)
    group = group.ravel()
    twinned = sizes[group] == 2
    # Twins face opposite ways: the sum of their outward normals vanishes.
    total = np.zeros((len(sizes), 3))
    np.add.at(total, group[twinned], normal[twinned])
    area = np.linalg.norm(normal, axis=1)
    largest = np.zeros(len(sizes))
    np.maximum.at(largest, group, area)
    misoriented = int(np.count_nonzero((sizes == 2) & (np.linalg.norm(total, axis=1) >
                                                       1e-6 * largest)))
    fragments_ok = True
    if fragment_id is not None:
        pairs = np.unique(np.column_stack([piece, fragment_id]), axis=0)
        fragments_ok = len(pairs) == len(np.unique(piece)) == len(np.unique(fragment_id))
    return dict(smallest_volume=float(volume.min() / np.median(volume)),
                material_volume=float(volume.sum()),
                outer_area=float(area[sizes[group] == 1].sum()),
                misoriented_twins=misoriented + int(np.count_nonzero(sizes > 2)),
                fragments_ok=bool(fragments_ok))


def _pieces(grid):
    """World points, tets, each tet's piece (face-connected, numbered from 0) and material
    volume."""
    x, reference, tets, _ = grid_arrays(grid)
    _, _, piece, _ = faces_and_pieces(tets)
    _, piece = np.unique(piece, return_inverse=True)
    return x, tets, piece, np.abs(signed_volumes(reference, tets))


def piece_shares(grid, share=0.01):
    """The shares of the material volume of the pieces holding at least `share` of it,
    largest first."""
    _, _, piece, material = _pieces(grid)
    shares = np.bincount(piece, weights=material) / material.sum()
    return sorted((float(s) for s in shares if s >= share), reverse=True)


def knocked_out(grid, beyond, ground, near=0.02, share=0.01):
    """Pieces of at least `share` of the material volume whose centre lies beyond y = `beyond`,
    and how many of them reach within `near` of the ground height: (count, on the ground)."""
    x, tets, piece, material = _pieces(grid)
    world = np.abs(signed_volumes(x, tets))
    centres = x[tets].mean(axis=1)
    count = on_ground = 0
    for k in range(piece.max() + 1):
        mine = piece == k
        if material[mine].sum() < share * material.sum():
            continue
        centre = (centres[mine] * world[mine, None]).sum(axis=0) / world[mine].sum()
        if centre[1] > beyond:
            count += 1
            on_ground += bool(x[tets[mine]][:, :, 2].min() < ground + near)
    return count, on_ground


def check(path):
    x, reference, tets, fragment_id = read_frame(path)
    boundary, face_owner, piece, faces_over_two = faces_and_pieces(tets)
    volume = signed_volumes(reference, tets)
    invariants = mesh_invariants(reference, volume, boundary, piece, fragment_id)
    _, piece = np.unique(piece, return_inverse=True)
    shares = np.bincount(piece, weights=volume) / volume.sum()
    inverted = int(np.count_nonzero(signed_volumes(x, tets) <= 0.0))
    edges = np.concatenate([boundary[:, [0, 1]], boundary[:, [1, 2]], boundary[:, [2, 0]]])
    median_edge = float(np.median(np.linalg.norm(x[edges[:, 0]] - x[edges[:, 1]], axis=1)))
    inside, deepest = interpenetration(x, tets, piece, boundary, face_owner, median_edge)
    edge_deepest = edges_interpenetration(x, tets, piece, boundary, face_owner, median_edge)
    return dict(tets=len(tets), pieces=int(np.count_nonzero(shares >= 0.01)),
                largest=float(shares.max()), inverted=inverted, inside=inside, deepest=deepest,
                edge_deepest=edge_deepest,
                faces_over_two=faces_over_two, **invariants)


def broken_invariants(r, first):
    """What of the remesher's invariants frame r breaks (first: the first frame's check)."""
    broken = []
    if r["faces_over_two"]:
        broken.append(f"{r['faces_over_two']} faces in more than two tets")
    if not r["smallest_volume"] > 0.0:
        broken.append("a tet of no material volume")
    if r["misoriented_twins"]:
        broken.append(f"{r['misoriented_twins']} crack faces not paired opposite")
    if not r["fragments_ok"]:
        broken.append("FragmentId is not the face-connected components")
    for key, what in (("material_volume", "material volume"), ("outer_area", "outer surface")):
        if abs(r[key] - first[key]) > 1e-9 * first[key]:
            broken.append(f"{what} {r[key] / first[key] - 1:+.2e}")
    return broken


def check_run(pvd, every=1):
    """Checks every `every`-th frame (and the last) of a run's PVD, printing a line each;
    returns the worst: inverted tets, vertices inside other pieces, the deepest."""
    folder = os.path.dirname(os.path.abspath(pvd))
    frames = [(float(d.get("timestep")), os.path.join(folder, d.get("file")))
              for d in ElementTree.parse(pvd).getroot().iter("DataSet")
              if d.get("part", "0") == "0"]
    frames = frames[::every] + ([frames[-1]] if (len(frames) - 1) % every else [])
    print(f"{'time (s)':>9} {'tets':>7} {'pieces>=1%':>10} {'largest':>8} {'inverted':>8} "
          f"{'vertices inside others':>22} {'deepest (edges)':>15} {'edge points':>11} "
          f"{'smallest tet':>12}  invariants")
    worst = dict(inverted=0, inside=0, deepest=0.0, edge_deepest=0.0, broken_frames=0,
                 smallest_volume=np.inf)
    first = None
    for time, path in frames:
        r = check(path)
        first = first or r
        broken = broken_invariants(r, first)
        print(f"{time:9.4f} {r['tets']:7d} {r['pieces']:10d} {r['largest']:8.3f} "
              f"{r['inverted']:8d} {r['inside']:22d} {r['deepest']:15.3f} "
              f"{r['edge_deepest']:11.3f} {r['smallest_volume']:12.3g}  "
              f"{'; '.join(broken) or 'held'}")
        for key in ("inverted", "inside", "deepest", "edge_deepest"):
            worst[key] = max(worst[key], r[key])
        worst["smallest_volume"] = min(worst["smallest_volume"], r["smallest_volume"])
        worst["broken_frames"] += bool(broken)
    print(f"worst: {worst['inverted']} inverted tets, {worst['inside']} vertices inside other "
          f"pieces, the deepest {worst['deepest']:.3f} median surface edges (of points along "
          f"the surface edges {worst['edge_deepest']:.3f}); the smallest tet "
          f"{worst['smallest_volume']:.3g} of the median's material volume; the remesher's "
          f"invariants broken in {worst['broken_frames']} of {len(frames)} frames")
    return worst
