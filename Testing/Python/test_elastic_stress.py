"""vtkElasticStress from Python: a homogeneous deformation of a TetGen mesh gives, in every
cell, the stresses NumPy computes from the same F by the textbook formulas."""
import numpy as np
import pytest
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

from fracture import surfaces, vtkElasticStress, vtkTetGenTetrahedralize
from fracture.cli import write_data

E, NU = 3.0e9, 0.3
LAM, MU = E * NU / ((1 + NU) * (1 - 2 * NU)), E / (2 * (1 + NU))


def sym6(A):
    """VTK order XX, YY, ZZ, XY, YZ, XZ."""
    return np.array([A[0, 0], A[1, 1], A[2, 2], A[0, 1], A[1, 2], A[0, 2]])


@pytest.fixture(scope="module")
def mesh():
    tetgen = vtkTetGenTetrahedralize()
    tetgen.SetInputData(surfaces.notched_bar())
    tetgen.SetRelativeMaxVolume(2e-4)
    tetgen.Update()
    return tetgen.GetOutput()


def _stress_of(mesh, F, law, offset=(0.0, 0.0, 0.0)):
    """vtkElasticStress's output for the homogeneous displacement u = (F - I) X + offset."""
    X = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    return _stress_of_displacement(mesh, X @ F.T - X + np.asarray(offset, float), law)


def _stress_of_displacement(mesh, u, law=0, point_stresses=False):
    """vtkElasticStress's output for the point displacements u."""
    grid = mesh.NewInstance()
    grid.ShallowCopy(mesh)
    arr = numpy_to_vtk(u, deep=1)
    arr.SetName("Displacement")
    grid.GetPointData().AddArray(arr)
    f = vtkElasticStress()
    f.SetYoungsModulus(E)
    f.SetPoissonRatio(NU)
    f.SetMaterialLaw(law)
    f.SetComputePointStresses(point_stresses)
    f.SetInputData(grid)
    assert f.GetExecutive().Update() == 1
    return f.GetOutput()


@pytest.mark.parametrize("law", [0, 1])
def test_homogeneous_deformation_matches_numpy(mesh, law):
    F = np.array([[1.003, 0.002, -0.001], [0.001, 0.998, 0.0015], [0.0, -0.002, 1.001]])
    out = _stress_of(mesh, F, law, offset=[0.1, -0.2, 0.3])
    cd = out.GetCellData()

    I = np.eye(3)
    if law == 0:
        Eg = 0.5 * (F.T @ F - I)
        S = LAM * np.trace(Eg) * I + 2 * MU * Eg
        sigma = F @ S @ F.T / np.linalg.det(F)
    else:
        eps = 0.5 * (F + F.T) - I
        S = sigma = LAM * np.trace(eps) * I + 2 * MU * eps
    w, V = np.linalg.eigh(sigma)
    scale = np.abs(sigma).max()
    got = {name: vtk_to_numpy(cd.GetArray(name)) for name in (
        "DeformationGradient", "GreenStrain", "PK2Stress", "CauchyStress", "PrincipalStresses",
        "MaxPrincipalStress", "MaxPrincipalDirection", "VonMisesStress", "VolumeRatio")}
    np.testing.assert_allclose(got["DeformationGradient"], np.tile(F.reshape(9),
                               (mesh.GetNumberOfCells(), 1)), atol=1e-12)
    # The tensors name their components (vtkFractureCriterion and ParaView read the order).
    def names(array):
        return [array.GetComponentName(k) for k in range(array.GetNumberOfComponents())]
    assert names(cd.GetArray("DeformationGradient")) == ["XX", "XY", "XZ", "YX", "YY", "YZ",
                                                         "ZX", "ZY", "ZZ"]
    for name in ("GreenStrain", "PK2Stress", "CauchyStress"):
        assert names(cd.GetArray(name)) == ["XX", "YY", "ZZ", "XY", "YZ", "XZ"]
    np.testing.assert_allclose(got["GreenStrain"], np.tile(sym6(0.5 * (F.T @ F - I)),
                               (mesh.GetNumberOfCells(), 1)), atol=1e-12)
    np.testing.assert_allclose(got["PK2Stress"] / scale, np.tile(sym6(S) / scale,
                               (mesh.GetNumberOfCells(), 1)), atol=1e-9)
    np.testing.assert_allclose(got["CauchyStress"] / scale, np.tile(sym6(sigma) / scale,
                               (mesh.GetNumberOfCells(), 1)), atol=1e-9)
    np.testing.assert_allclose(got["PrincipalStresses"] / scale, np.tile(w[::-1] / scale,
                               (mesh.GetNumberOfCells(), 1)), atol=1e-9)
    np.testing.assert_allclose(got["MaxPrincipalStress"] / scale, w[-1] / scale, atol=1e-9)
    # Directions are defined up to sign.
    np.testing.assert_allclose(np.abs(got["MaxPrincipalDirection"] @ V[:, -1]), 1.0, atol=1e-8)
    vm = np.sqrt(0.5 * ((w[0] - w[1]) ** 2 + (w[1] - w[2]) ** 2 + (w[2] - w[0]) ** 2))
    np.testing.assert_allclose(got["VonMisesStress"] / scale, vm / scale, atol=1e-9)
    np.testing.assert_allclose(got["VolumeRatio"], np.linalg.det(F), atol=1e-13)

    # Equilibrium: the internal forces of a homogeneous state sum to zero.
    force = vtk_to_numpy(out.GetPointData().GetArray("NodalForce"))
    assert np.abs(force.sum(axis=0)).max() < 1e-9 * np.abs(force).max()


def _rotation(axis, angle):
    """Rodrigues: I + sin(t) K + (1 - cos(t)) K^2, K the cross-product matrix of the unit axis."""
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def _simple_shear(g, law):
    """F = I + g e_x e_y^T in closed form: F, E, S, sigma (VTK order), principal stresses."""
    F = [1, g, 0, 0, 1, 0, 0, 0, 1]
    E6 = [0, g * g / 2, 0, g / 2, 0, 0]
    if law == 0:  # S = lambda tr(E) I + 2 mu E, tr E = g^2 / 2; sigma = F S F^T (det F = 1)
        sxx = syy = szz = LAM * g * g / 2
        syy += MU * g * g
        sxy = MU * g
        S6 = [sxx, syy, szz, sxy, 0, 0]
        C6 = [sxx + 2 * g * sxy + g * g * syy, syy, szz, sxy + g * syy, 0, 0]
    else:  # corotated: F = R U, U = [[2, g], [g, 2 + g^2]] / w, V = [[2 + g^2, g], [g, 2]] / w,
        # w = sqrt(4 + g^2), J = 1: P = 2 mu (F - R), S = F^-1 P = 2 mu (I - U^-1),
        # sigma = P F^T = 2 mu (F F^T - V), F F^T = [[1 + g^2, g], [g, 1]].
        w = np.sqrt(4 + g * g)
        S6 = [2 * MU * (1 - (2 + g * g) / w), 2 * MU * (1 - 2 / w), 0, 2 * MU * g / w, 0, 0]
        C6 = [2 * MU * (1 + g * g - (2 + g * g) / w), 2 * MU * (1 - 2 / w), 0,
              2 * MU * (g - g / w), 0, 0]
    mean, radius = (C6[0] + C6[1]) / 2, np.hypot((C6[0] - C6[1]) / 2, C6[3])
    principal = sorted([mean + radius, C6[2], mean - radius], reverse=True)
    return F, E6, S6, C6, principal


def _rotated_stretch(R, u, law):
    """F = R diag(u) in closed form: E = diag(u^2 - 1) / 2, S diagonal, sigma = R D R^T."""
    J = u[0] * u[1] * u[2]
    e = [(ui * ui - 1) / 2 for ui in u]
    if law == 0:  # S_i = lambda tr E + 2 mu E_i; D_i = u_i^2 S_i / J
        S = [LAM * sum(e) + 2 * MU * ei for ei in e]
        D = [ui * ui * si / J for ui, si in zip(u, S)]
    else:  # corotated: P = R (2 mu (U - I) + lambda (J - 1) J U^-1), S = U^-1 R^T P
        S = [2 * MU * (1 - 1 / ui) + LAM * (J - 1) * J / (ui * ui) for ui in u]
        D = [2 * MU * (ui - 1) * ui / J + LAM * (J - 1) for ui in u]

    def c(i, j):
        return sum(R[i, k] * R[j, k] * D[k] for k in range(3))
    F = [R[i, j] * u[j] for i in range(3) for j in range(3)]
    return (F, [e[0], e[1], e[2], 0, 0, 0], [S[0], S[1], S[2], 0, 0, 0],
            [c(0, 0), c(1, 1), c(2, 2), c(0, 1), c(1, 2), c(0, 2)], D)


def _boundary_area_vectors(cells, x):
    """Per node, the sum of the outward area vectors of the boundary triangles holding it."""
    faces = np.concatenate([cells[:, [1, 2, 3]], cells[:, [0, 2, 3]], cells[:, [0, 1, 3]],
                            cells[:, [0, 1, 2]]])
    opposite = np.concatenate([cells[:, 0], cells[:, 1], cells[:, 2], cells[:, 3]])
    _, index, count = np.unique(np.sort(faces, axis=1), axis=0, return_index=True,
                                return_counts=True)
    faces, opposite = faces[index[count == 1]], opposite[index[count == 1]]
    a = 0.5 * np.cross(x[faces[:, 1]] - x[faces[:, 0]], x[faces[:, 2]] - x[faces[:, 0]])
    a *= np.sign(np.einsum("ij,ij->i", a, x[faces[:, 0]] - x[opposite]))[:, None]
    out = np.zeros_like(x)
    for k in range(3):
        np.add.at(out, faces[:, k], a)
    return out


@pytest.mark.parametrize("case", ["shear-stvk", "shear-corotated", "rotated-stretch-stvk",
                                  "rotated-stretch-corotated", "rotated-stretch2-stvk"])
def test_general_deformations_in_closed_form(mesh, case):
    """Homogeneous states with shear in closed form, every output component in VTK's order
    (XX YY ZZ XY YZ XZ) to 1e-11 of the stress: simple shear, and a rotation composed with
    a stretch (every Cauchy component nonzero and distinct). Nodal forces: in a homogeneous
    stress each node's force is -sigma / 3 times the deformed outward area vectors of the
    boundary triangles around it (zero inside), the tensile force the same with sigma's
    positive part."""
    law = 2 if case.endswith("corotated") else 0
    if case.startswith("shear"):
        F9, E6, S6, C6, principal = _simple_shear(0.02, law)
    else:
        R = _rotation([1, 2, 3], 0.9)
        u = [1.04, 1.02, 0.97] if "stretch2" in case else [1.03, 0.99, 0.96]
        F9, E6, S6, C6, principal = _rotated_stretch(R, u, law)
    F = np.array(F9, float).reshape(3, 3)
    X = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    out = _stress_of(mesh, F, law)
    cd, pd = out.GetCellData(), out.GetPointData()
    n = out.GetNumberOfCells()
    scale = max(abs(p) for p in principal)

    def check(name, expected, tolerance):
        got = vtk_to_numpy(cd.GetArray(name)).reshape(n, -1)
        np.testing.assert_allclose(got, np.tile(np.asarray(expected, float), (n, 1)),
                                   rtol=0, atol=tolerance, err_msg=name)

    # F from the mesh's coordinates carries round-off of ~5e-14 (measured), which the
    # moduli, about 30 times the stresses here, turn into ~5e-12 of the stress.
    tol = 1e-11 * scale
    check("DeformationGradient", F9, 1e-12)
    check("GreenStrain", E6, 1e-12)
    check("VolumeRatio", [np.linalg.det(F)], 1e-12)  # 1 for the shear, u1 u2 u3 otherwise
    check("PK2Stress", S6, tol)
    check("CauchyStress", C6, tol)
    check("PrincipalStresses", principal, tol)
    check("MaxPrincipalStress", principal[:1], tol)
    p1, p2, p3 = principal
    check("VonMisesStress", [np.sqrt(((p1 - p2) ** 2 + (p2 - p3) ** 2 + (p3 - p1) ** 2) / 2)],
          tol)
    # The largest principal direction, up to sign: for the rotated stretch R's first column.
    sigma = np.array([[C6[0], C6[3], C6[5]], [C6[3], C6[1], C6[4]], [C6[5], C6[4], C6[2]]])
    if case.startswith("rotated"):
        v1 = R[:, 0]
        np.testing.assert_allclose(sigma @ v1, p1 * v1, atol=1e-12 * scale)  # the closed form
    else:
        v1 = np.array([C6[3], p1 - C6[0], 0.0])
        v1 /= np.linalg.norm(v1)
    direction = vtk_to_numpy(cd.GetArray("MaxPrincipalDirection"))
    np.testing.assert_allclose(np.abs(direction @ v1), 1.0, atol=1e-10)

    # Nodal forces: -sigma a / 3 and its split (sigma+ the positive principal part).
    cells = vtk_to_numpy(mesh.GetCells().GetConnectivityArray()).reshape(-1, 4)
    area = _boundary_area_vectors(cells, X @ F.T)
    w, V = np.linalg.eigh(sigma)
    positive = V @ np.diag(np.maximum(w, 0)) @ V.T
    assert 0 < np.count_nonzero(w > 1e-6 * scale) < 3  # a mixed state: both parts nonzero
    force_scale = scale * np.abs(area).max()
    for name, s in (("NodalForce", sigma), ("TensileForce", positive),
                    ("CompressiveForce", sigma - positive)):
        got = vtk_to_numpy(pd.GetArray(name))
        np.testing.assert_allclose(got / force_scale, -area @ s.T / 3 / force_scale,
                                   rtol=0, atol=1e-11, err_msg=name)


def test_threads_give_the_same_results(mesh):
    """Every cell of a non-homogeneous field matches NumPy's F, Cauchy and principal stresses
    of that cell; STDThread, whose chunks start anywhere (partial batches at both ends), gives
    the same cell outputs exactly and the nodal sums to round-off."""
    from vtkmodules.vtkCommonCore import vtkSMPTools
    X = vtk_to_numpy(mesh.GetPoints().GetData())
    grid = mesh.NewInstance()
    grid.ShallowCopy(mesh)
    u = numpy_to_vtk(1e-3 * np.sin(3 * X) * X[:, [1, 2, 0]], deep=1)  # non-homogeneous
    u.SetName("Displacement")
    grid.GetPointData().AddArray(u)
    results = []
    previous = vtkSMPTools.GetBackend()
    try:
        for backend in ("Sequential", "STDThread"):
            vtkSMPTools.SetBackend(backend)
            f = vtkElasticStress()
            f.SetInputData(grid)
            assert f.GetExecutive().Update() == 1
            out = f.GetOutput()
            results.append({data.GetArrayName(i): vtk_to_numpy(data.GetArray(i)).copy()
                            for data in (out.GetCellData(), out.GetPointData())
                            for i in range(data.GetNumberOfArrays())})
    finally:
        vtkSMPTools.SetBackend(previous)
    sequential, threaded = results
    # Every cell against NumPy's F, Cauchy stress and principal stresses of that cell.
    cells = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    x = X + vtk_to_numpy(u)
    Dm = np.stack([X[cells[:, k]] - X[cells[:, 0]] for k in (1, 2, 3)], axis=2)
    Ds = np.stack([x[cells[:, k]] - x[cells[:, 0]] for k in (1, 2, 3)], axis=2)
    F = Ds @ np.linalg.inv(Dm)
    I = np.eye(3)
    Eg = 0.5 * (np.transpose(F, (0, 2, 1)) @ F - I)
    lam, mu = 1e9 * 0.3 / (1.3 * 0.4), 1e9 / 2.6  # the filter's defaults
    S = lam * np.trace(Eg, axis1=1, axis2=2)[:, None, None] * I + 2 * mu * Eg
    sigma = F @ S @ np.transpose(F, (0, 2, 1)) / np.linalg.det(F)[:, None, None]
    scale = np.abs(sigma).max()
    np.testing.assert_allclose(sequential["DeformationGradient"], F.reshape(-1, 9), atol=1e-12)
    np.testing.assert_allclose(sequential["CauchyStress"] / scale,
                               np.stack([sigma[:, 0, 0], sigma[:, 1, 1], sigma[:, 2, 2],
                                         sigma[:, 0, 1], sigma[:, 1, 2], sigma[:, 0, 2]], 1) / scale,
                               atol=1e-9)
    np.testing.assert_allclose(sequential["PrincipalStresses"] / scale,
                               np.linalg.eigvalsh(sigma)[:, ::-1] / scale, atol=1e-9)
    for name in ("DeformationGradient", "CauchyStress", "PrincipalStresses", "VonMisesStress"):
        np.testing.assert_array_equal(threaded[name], sequential[name])
    for name in ("NodalForce", "TensileForce", "SeparationTensor"):
        scale = np.abs(sequential[name]).max()
        np.testing.assert_allclose(threaded[name], sequential[name], atol=1e-12 * scale)


def test_re_execution_reuses_only_arrays_nobody_holds(mesh):
    """A second execution (new displacement) writes into the previous output arrays that
    nothing else references, starts the nodal sums from zero again, and leaves an array the
    caller still holds untouched."""
    X = vtk_to_numpy(mesh.GetPoints().GetData())
    grid = mesh.NewInstance()
    grid.ShallowCopy(mesh)
    u = numpy_to_vtk(np.zeros_like(X), deep=1)
    u.SetName("Displacement")
    grid.GetPointData().AddArray(u)
    f = vtkElasticStress()
    f.SetInputData(grid)

    def run(F):
        vtk_to_numpy(u)[:] = X @ F.T - X
        u.Modified()
        assert f.GetExecutive().Update() == 1
        return f.GetOutput()

    def address(a):
        return vtk_to_numpy(a).__array_interface__["data"][0]

    F1, F2 = np.diag([1.01, 1.0, 1.0]), np.diag([1.0, 0.98, 1.0])
    out = run(F1)
    held = out.GetCellData().GetArray("CauchyStress")  # the caller keeps this one
    held_values = vtk_to_numpy(held).copy()
    volume_ratio = address(out.GetCellData().GetArray("VolumeRatio"))
    tensile = vtk_to_numpy(out.GetPointData().GetArray("TensileForce")).copy()

    out = run(F2)
    assert address(out.GetCellData().GetArray("VolumeRatio")) == volume_ratio  # reused
    np.testing.assert_allclose(vtk_to_numpy(out.GetCellData().GetArray("VolumeRatio")), 0.98,
                               rtol=1e-12)
    np.testing.assert_array_equal(vtk_to_numpy(held), held_values)  # not overwritten
    assert out.GetCellData().GetArray("CauchyStress") is not held
    assert vtk_to_numpy(out.GetCellData().GetArray("CauchyStress"))[:, 1].max() < 0  # F2 compresses

    out = run(F1)  # the nodal sums restart from zero: the same forces as the first time
    np.testing.assert_allclose(vtk_to_numpy(out.GetPointData().GetArray("TensileForce")), tensile,
                               rtol=1e-12, atol=1e-12 * np.abs(tensile).max())


def test_paper_convention_reports_strain_only(mesh):
    # The paper's strain is F^T F - I: the switch doubles the reported strain, and nothing else.
    X = vtk_to_numpy(mesh.GetPoints().GetData())
    grid = mesh.NewInstance()
    grid.ShallowCopy(mesh)
    arr = numpy_to_vtk(np.column_stack([0.001 * X[:, 0], 0 * X[:, 0], 0 * X[:, 0]]), deep=1)
    arr.SetName("Displacement")
    grid.GetPointData().AddArray(arr)
    out = {}
    for paper in (False, True):
        f = vtkElasticStress()
        f.SetLameParameters(LAM, MU)
        f.SetPaperStrainConvention(paper)
        f.SetInputData(grid)
        f.Update()
        out[paper] = {n: vtk_to_numpy(f.GetOutput().GetCellData().GetArray(n)).copy()
                      for n in ("GreenStrain", "CauchyStress")}
        out[paper]["NodalForce"] = vtk_to_numpy(f.GetOutput().GetPointData().GetArray("NodalForce")).copy()
    assert f.GetYoungsModulus() == pytest.approx(E)
    assert f.GetPoissonRatio() == pytest.approx(NU)
    np.testing.assert_allclose(out[True]["GreenStrain"], 2 * out[False]["GreenStrain"], rtol=1e-12)
    np.testing.assert_array_equal(out[True]["CauchyStress"], out[False]["CauchyStress"])
    np.testing.assert_array_equal(out[True]["NodalForce"], out[False]["NodalForce"])
    e = (1.001 ** 2 - 1) / 2  # uniaxial stretch: sigma_xx = (1 + eps)(lambda + 2 mu) E_xx
    np.testing.assert_allclose(out[True]["CauchyStress"][:, 0], 1.001 * (LAM + 2 * MU) * e, rtol=1e-9)


def paper_eq27_forces(m, p, lam, mu):
    """O'Brien & Hodgins 1999, eq. 27, as printed: f_i = -(vol/2) sum_j p_j sum_kl beta_jl
    beta_ik sigma_kl, beta the inverse of [m_1..m_4; 1 1 1 1] (barycentric coordinates),
    sigma = lambda tr(eps) I + 2 mu eps with the paper's strain eps = F^T F - I (its eq. 3),
    F = dx/du = P beta[:, :3] (its eqs. 1-2). m, p: material and world corners (4 x 3)."""
    beta = np.linalg.inv(np.vstack([m.T, np.ones(4)]))
    F = p.T @ beta[:, :3]
    eps = F.T @ F - np.eye(3)
    sigma = lam * np.trace(eps) * np.eye(3) + 2 * mu * eps
    vol = abs(np.linalg.det(np.column_stack([m[1] - m[0], m[2] - m[0], m[3] - m[0]]))) / 6
    f = np.zeros((4, 3))
    for i in range(4):
        for j in range(4):
            f[i] -= vol / 2 * p[j] * sum(beta[j, l] * beta[i, k] * sigma[k, l]
                                         for k in range(3) for l in range(3))
    return f


def test_nodal_force_is_paper_eq27_with_table1_constants():
    # Random tets, each deformed by its own F (stretch, shear, rotation): NodalForce with the
    # glass's Table 1 constants entered as printed equals the paper's eq. 27 written out.
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
    rng = np.random.default_rng(27)
    lam, mu = 1.04e8, 1.04e8
    corners = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    tets, worlds = [], []
    for _ in range(20):
        m = 0.01 * (corners + 0.2 * rng.standard_normal((4, 3)))
        if np.linalg.det(np.column_stack([m[1] - m[0], m[2] - m[0], m[3] - m[0]])) <= 0:
            m[[1, 2]] = m[[2, 1]]
        Q, _ = np.linalg.qr(rng.standard_normal((3, 3)))
        Q *= np.sign(np.linalg.det(Q))
        F = Q @ (np.eye(3) + 0.05 * rng.standard_normal((3, 3)))
        tets.append(m)
        worlds.append(m @ F.T + rng.standard_normal(3))
    X = np.vstack(tets)
    grid = vtkUnstructuredGrid()
    points = vtkPoints()
    points.SetData(numpy_to_vtk(X, deep=1))
    grid.SetPoints(points)
    for t in range(len(tets)):
        grid.InsertNextCell(10, 4, list(range(4 * t, 4 * t + 4)))
    u = numpy_to_vtk(np.vstack(worlds) - X, deep=1)
    u.SetName("Displacement")
    grid.GetPointData().AddArray(u)
    f = vtkElasticStress()
    f.SetLameParameters(lam, mu)
    f.PaperStrainConventionOn()  # reports the paper's strain; the forces stay the same
    f.SetInputData(grid)
    f.Update()
    force = vtk_to_numpy(f.GetOutput().GetPointData().GetArray("NodalForce"))
    expected = np.vstack([paper_eq27_forces(m, p, lam, mu) for m, p in zip(tets, worlds)])
    np.testing.assert_allclose(force, expected, rtol=1e-9, atol=1e-9 * np.abs(expected).max())
    strain = vtk_to_numpy(f.GetOutput().GetCellData().GetArray("GreenStrain"))
    for t, (m, p) in enumerate(zip(tets, worlds)):
        beta = np.linalg.inv(np.vstack([m.T, np.ones(4)]))
        F = p.T @ beta[:, :3]
        np.testing.assert_allclose(strain[t], sym6(F.T @ F - np.eye(3)), atol=1e-12)


def test_command_line(tmp_path, mesh):
    import json
    import subprocess
    import sys
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    X = vtk_to_numpy(mesh.GetPoints().GetData())
    grid = mesh.NewInstance()
    grid.ShallowCopy(mesh)
    arr = numpy_to_vtk(np.column_stack([1e-3 * X[:, 0], 0 * X[:, 0], 0 * X[:, 0]]), deep=1)
    arr.SetName("U")
    grid.GetPointData().AddArray(arr)
    write_data(grid, str(tmp_path / "in.vtu"))
    proc = subprocess.run([sys.executable, "-m", "fracture", "stress", str(tmp_path / "in.vtu"),
                           "--out", str(tmp_path / "out.vtu"), "--displacement", "U",
                           "--youngs-modulus", str(E), "--poisson-ratio", str(NU)],
                          capture_output=True, text=True, check=True)
    summary = json.loads(proc.stdout.strip().splitlines()[-1])
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(str(tmp_path / "out.vtu"))
    r.Update()
    cauchy = vtk_to_numpy(r.GetOutput().GetCellData().GetArray("CauchyStress"))
    e = ((1.001) ** 2 - 1) / 2
    np.testing.assert_allclose(cauchy[:, 0], 1.001 * (LAM + 2 * MU) * e, rtol=1e-9)
    assert summary["max_principal_stress"][1] == pytest.approx(1.001 * (LAM + 2 * MU) * e, rel=1e-9)
    bad = subprocess.run([sys.executable, "-m", "fracture", "stress", str(tmp_path / "in.vtu"),
                          "--out", str(tmp_path / "x.vtu")], capture_output=True, text=True)
    assert bad.returncode == 1 and "No point displacement array" in bad.stderr


def test_separation_tensor_at_every_node_from_numpy_element_forces(mesh):
    # A bent and jiggled bar (tension, compression and shear mixed, every tet different):
    # SeparationTensor at every node, the surface's included, equals the paper's formula
    # evaluated on element forces NumPy computes itself: f_k = -J V0 sigma F^-T grad N_k, split
    # by sigma's positive and negative eigenparts.
    X = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    cells = vtk_to_numpy(mesh.GetCells().GetConnectivityArray()).reshape(-1, 4)
    size = X.max(axis=0) - X.min(axis=0)
    rng = np.random.default_rng(19)
    centred = (X - X.mean(axis=0)) / size.max()
    u = np.column_stack([0.004 * centred[:, 0] * centred[:, 2], -0.002 * centred[:, 0] ** 2,
                         0.001 * centred[:, 1]]) * size.max()
    u += 2e-4 * size.min() * rng.standard_normal(X.shape)
    out = _stress_of_displacement(mesh, u)
    got = vtk_to_numpy(out.GetPointData().GetArray("SeparationTensor"))

    n = len(X)
    x = X + u
    Dm = np.transpose(X[cells[:, 1:]] - X[cells[:, :1]], (0, 2, 1))
    Ds = np.transpose(x[cells[:, 1:]] - x[cells[:, :1]], (0, 2, 1))
    g = np.linalg.inv(Dm)                                  # rows: grad N_1..3 (material)
    F = Ds @ g
    J = np.linalg.det(F)
    Eg = 0.5 * (np.transpose(F, (0, 2, 1)) @ F - np.eye(3))
    S = LAM * np.trace(Eg, axis1=1, axis2=2)[:, None, None] * np.eye(3) + 2 * MU * Eg
    sigma = F @ S @ np.transpose(F, (0, 2, 1)) / J[:, None, None]
    w, V = np.linalg.eigh(sigma)
    plus = V @ (np.maximum(w, 0)[:, :, None] * np.transpose(V, (0, 2, 1)))
    grads = np.concatenate([-g.sum(axis=1, keepdims=True), g], axis=1)  # (T, 4, 3)
    # f_k = -J V0 sigma F^-T grad N_k, per part: (T, 4, 3).
    weight = -(J * np.linalg.det(Dm) / 6)[:, None, None]
    spatial = grads @ np.linalg.inv(F)                     # rows: F^-T grad N_k
    fp = weight * spatial @ plus                           # sigma symmetric: (s f)^T = f^T s
    fm = weight * spatial @ (sigma - plus)

    def m(a):
        norm = np.linalg.norm(a, axis=-1)[..., None, None]
        outer = a[..., :, None] * a[..., None, :]
        return np.divide(outer, norm, out=np.zeros_like(outer), where=norm > 0)

    tensile, compressive = np.zeros((n, 3)), np.zeros((n, 3))
    sum_m = np.zeros((n, 3, 3))  # sum m(f+) - sum m(f-)
    np.add.at(tensile, cells, fp)
    np.add.at(compressive, cells, fm)
    np.add.at(sum_m, cells, m(fp) - m(fm))
    sep = 0.5 * (-m(tensile) + m(compressive) + sum_m)
    expected = np.column_stack([sep[:, 0, 0], sep[:, 1, 1], sep[:, 2, 2], sep[:, 0, 1],
                                sep[:, 1, 2], sep[:, 0, 2]])
    scale = np.abs(expected).max()
    # Not vacuous: both parts at work, and nodes of the surface opening as well as closed ones.
    assert np.abs(compressive).max() > 0.1 * np.abs(tensile).max() > 0
    largest = np.linalg.eigvalsh(sep)[:, -1]
    assert (largest > 1e-3 * scale).sum() > 10 and (largest < 1e-3 * scale).sum() > 10
    np.testing.assert_allclose(got, expected, atol=1e-9 * scale)


def _cells_of(cell_type, distort):
    """A 2 x 2 x 2 block of one VTK cell type (vtkCellTypeSource, which makes these 7 3D types
    besides tets), its points moved smoothly (mid-edge nodes included, so quadratic cells are
    curved) when `distort`."""
    from vtkmodules.vtkFiltersSources import vtkCellTypeSource
    source = vtkCellTypeSource()
    source.SetCellType(cell_type)
    source.SetBlocksDimensions(2, 2, 2)
    source.SetOutputPrecision(1)  # double
    source.Update()
    grid = source.GetOutput()
    if distort:
        X = vtk_to_numpy(grid.GetPoints().GetData())
        X += 0.06 * np.sin(np.stack([2.1 * X[:, 1] + 0.3, 1.7 * X[:, 2] + 0.2, 2.3 * X[:, 0] + 0.1], axis=1))
        grid.GetPoints().Modified()
    return grid


CELL_TYPES = {"hexahedron": 12, "wedge": 13, "pyramid": 14, "quadratic tetra": 24,
              "quadratic hexahedron": 25, "quadratic wedge": 26, "quadratic pyramid": 27}


@pytest.mark.parametrize("name", sorted(CELL_TYPES))
def test_patch_test_on_every_cell_type(name):
    # A linear displacement u = A X gives F = I + A exactly in every isoparametric cell, however
    # distorted; the stresses are then the closed-form St. Venant-Kirchhoff ones.
    grid = _cells_of(CELL_TYPES[name], distort=True)
    rng = np.random.default_rng(7)
    A = 0.01 * rng.standard_normal((3, 3))
    X = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    out = _stress_of_displacement(grid, X @ A.T)
    cd = out.GetCellData()
    F = np.eye(3) + A
    Eg = 0.5 * (F.T @ F - np.eye(3))
    S = LAM * np.trace(Eg) * np.eye(3) + 2 * MU * Eg
    sigma = F @ S @ F.T / np.linalg.det(F)
    n = out.GetNumberOfCells()
    np.testing.assert_allclose(vtk_to_numpy(cd.GetArray("DeformationGradient")),
                               np.tile(F.reshape(9), (n, 1)), rtol=0, atol=1e-12)
    scale = np.abs(sigma).max()
    np.testing.assert_allclose(vtk_to_numpy(cd.GetArray("CauchyStress")) / scale,
                               np.tile(sym6(sigma) / scale, (n, 1)), rtol=0, atol=1e-10)
    np.testing.assert_allclose(vtk_to_numpy(cd.GetArray("VolumeRatio")), np.linalg.det(F), atol=1e-12)
    # Nodal forces are integrated at Gauss points, but on pyramids (no rule): skipped there.
    assert (out.GetPointData().GetArray("NodalForce") is None) == ("pyramid" in name)


@pytest.mark.parametrize("name", ["quadratic tetra", "quadratic hexahedron", "quadratic wedge"])
def test_quadratic_cells_take_a_bending_field_exactly_at_their_centres(name):
    # u quadratic in X (pure bending and more): quadratic cells with straight edges represent
    # it exactly, so F at each cell's centre is I + grad u there (VTK maps the cell's
    # parametric centre to that point).
    grid = _cells_of(CELL_TYPES[name], distort=False)
    X = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    x, y, z = X.T
    u = np.stack([0.01 * x * y + 0.004 * z * z, -0.005 * x * x + 0.003 * y * z, 0.002 * x * z], axis=1)
    out = _stress_of_displacement(grid, u)
    from vtkmodules.vtkCommonCore import reference
    F = vtk_to_numpy(out.GetCellData().GetArray("DeformationGradient")).reshape(-1, 3, 3)
    for c in range(out.GetNumberOfCells()):
        cell = grid.GetCell(c)
        pc, xc, w = [0.0] * 3, [0.0] * 3, [0.0] * cell.GetNumberOfPoints()
        cell.GetParametricCenter(pc)
        cell.EvaluateLocation(reference(0), pc, xc, w)
        a, b, cz = xc
        grad = np.array([[0.01 * b, 0.01 * a, 0.008 * cz], [-0.01 * a, 0.003 * cz, 0.003 * b],
                         [0.002 * cz, 0.0, 0.002 * a]])
        np.testing.assert_allclose(F[c], np.eye(3) + grad, rtol=0, atol=1e-12)


def test_point_stresses_are_the_mean_of_the_cells_around_each_point():
    # ComputePointStresses on hexahedra under a non-uniform displacement: every point's
    # CauchyStress and VonMisesStress are the means over its cells, counted by NumPy.
    grid = _cells_of(CELL_TYPES["hexahedron"], distort=True)
    X = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    u = np.stack([0.01 * X[:, 0] * X[:, 1], 0.003 * X[:, 2] ** 2, -0.002 * X[:, 0]], axis=1)
    out = _stress_of_displacement(grid, u, point_stresses=True)
    conn = vtk_to_numpy(out.GetCells().GetConnectivityArray()).reshape(-1, 8)
    for name, width in (("CauchyStress", 6), ("VonMisesStress", 1)):
        cells = vtk_to_numpy(out.GetCellData().GetArray(name)).reshape(-1, width)
        sums = np.zeros((out.GetNumberOfPoints(), width))
        counts = np.zeros(out.GetNumberOfPoints())
        for c, ids in enumerate(conn):
            sums[ids] += cells[c]
            counts[ids] += 1
        points = vtk_to_numpy(out.GetPointData().GetArray(name)).reshape(-1, width)
        np.testing.assert_allclose(points, sums / counts[:, None], rtol=1e-12, atol=1e-9)
    assert counts.max() == 8 and counts.min() == 1  # inner and corner points of the block


@pytest.mark.parametrize("name, distort", [("hexahedron", True), ("wedge", True),
                                           ("quadratic tetra", False), ("quadratic hexahedron", False),
                                           ("quadratic wedge", False)])
def test_nodal_forces_of_other_cells_balance_a_uniform_stress(name, distort):
    # Under a uniform stress (u = A X) a node inside the block feels no net force, and the
    # nodes of the face x = max carry the stress's resultant over it, -sigma . n times its area
    # (exact with the filter's Gauss rules; for the distorted linear cells too). The tensile
    # and compressive parts add up to the force; the separation tensor is there.
    grid = _cells_of(CELL_TYPES[name], distort=False)
    X = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    lo, hi = X.min(axis=0), X.max(axis=0)
    inside = np.all((X > lo + 1e-9) & (X < hi - 1e-9), axis=1)
    face = np.abs(X[:, 0] - hi[0]) < 1e-12
    area = (hi[1] - lo[1]) * (hi[2] - lo[2])
    if distort:  # the block's faces stay flat: only the inner points move
        moved = X + 0.03 * np.sin(np.stack([5 * X[:, 1] + 0.3, 4 * X[:, 2] + 0.2, 6 * X[:, 0] + 0.1], axis=1))
        X = np.where(inside[:, None], moved, X)
        grid.GetPoints().SetData(numpy_to_vtk(np.ascontiguousarray(X), deep=1))
    A = np.array([[0.002, 0.0005, 0.0], [0.0005, -0.0006, 0.0003], [0.0, 0.0003, -0.0006]])
    out = _stress_of_displacement(grid, X @ A.T, law=1)  # small strain: sigma exactly uniform
    pd = out.GetPointData()
    force = vtk_to_numpy(pd.GetArray("NodalForce"))
    eps = 0.5 * (A + A.T)
    sigma = LAM * np.trace(eps) * np.eye(3) + 2 * MU * eps
    scale = np.abs(sigma).max()
    np.testing.assert_allclose(force[inside] / scale, 0.0, atol=1e-9)
    np.testing.assert_allclose(force[face].sum(axis=0) / scale, -area * sigma[:, 0] / scale,
                               rtol=0, atol=1e-9)
    np.testing.assert_allclose(vtk_to_numpy(pd.GetArray("TensileForce")) +
                               vtk_to_numpy(pd.GetArray("CompressiveForce")), force, atol=1e-9 * scale)
    assert pd.GetArray("SeparationTensor") is not None
