"""Fragments as OpenVDB level sets: the two halves of a split block keep their volumes within
2 %, and the written .vdb read back with pyopenvdb (an independent reader) has the grids,
names, class and metadata."""
import numpy as np
import pytest
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkFiltersSources import vtkCellTypeSource

from fracture import vtkFractureSplit, vtkFragmentLevelSet, vtkOpenVDBWriter
from fracture.cli import write_data


@pytest.fixture(scope="module")
def halves():
    src = vtkCellTypeSource()
    src.SetCellType(10)
    src.SetBlocksDimensions(4, 4, 4)
    src.SetOutputPrecision(1)
    src.Update()
    grid = src.GetOutput()
    X = vtk_to_numpy(grid.GetPoints().GetData())
    on_plane = np.abs(X[:, 0] - 2.0) < 1e-12
    for name, values in (("FractureCandidate", on_plane.astype(np.uint8)),
                         ("FractureNormal", np.tile([1.0, 0.0, 0.0], (len(X), 1))),
                         ("FractureMargin", np.ones(len(X)))):
        a = numpy_to_vtk(values, deep=1)
        a.SetName(name)
        grid.GetPointData().AddArray(a)
    split = vtkFractureSplit()
    split.SetInputData(grid)
    split.Update()
    assert split.GetNumberOfFragments() == 2
    return split.GetOutput()


def test_level_set_volumes_and_table(halves):
    ls = vtkFragmentLevelSet()
    ls.SetInputData(halves)
    ls.SetVoxelSize(0.05)
    ls.SetDensity(2500.0)
    assert ls.GetExecutive().Update() == 1
    table = ls.GetFragmentTable()
    assert table.GetNumberOfRows() == 2
    volume = vtk_to_numpy(table.GetColumnByName("Volume"))
    ls_volume = vtk_to_numpy(table.GetColumnByName("LevelSetVolume"))
    np.testing.assert_allclose(volume, 32.0, rtol=1e-12)
    np.testing.assert_allclose(ls_volume, 32.0, rtol=0.02)
    np.testing.assert_allclose(vtk_to_numpy(table.GetColumnByName("Mass")), 2500.0 * 32, rtol=1e-12)
    cx = sorted(vtk_to_numpy(table.GetColumnByName("Centroid"))[:, 0])
    np.testing.assert_allclose(cx, [1.0, 3.0], rtol=1e-12)
    surfaces = ls.GetOutput()
    assert surfaces.GetNumberOfCells() > 0
    ids = vtk_to_numpy(surfaces.GetCellData().GetArray("FragmentId"))
    assert set(ids) == {0, 1}


def test_writer_read_back_with_pyopenvdb(halves, tmp_path):
    vdb = pytest.importorskip("pyopenvdb")
    path = str(tmp_path / "fragments.vdb")
    w = vtkOpenVDBWriter()
    w.SetInputData(halves)
    w.SetFileName(path)
    w.SetVoxelSize(0.1)
    assert w.Write() == 1
    grids, _ = vdb.readAll(path)
    assert sorted(g.name for g in grids) == ["fragment_0", "fragment_1"]
    for g in grids:
        assert g.gridClass == vdb.GridClass.LEVEL_SET
        assert g["volume"] == pytest.approx(32.0, rel=1e-12)
        assert g["level_set_volume"] == pytest.approx(32.0, rel=0.03)
        assert g["mass"] == pytest.approx(1000.0 * 32, rel=1e-12)
        assert g["centroid"][0] in (pytest.approx(1.0), pytest.approx(3.0))


def test_bad_input(halves, update_errors):
    def refused(grid, message, setup=lambda f: None):
        f = vtkFragmentLevelSet()
        f.SetInputData(grid)
        setup(f)
        result, messages = update_errors(f)
        assert result == 0
        assert any(message in m for m in messages), messages

    refused(halves, "voxel size must be positive", lambda f: f.SetVoxelSize(-1.0))
    refused(halves, "more than MaxVoxels", lambda f: f.SetVoxelSize(1e-4))
    nan = halves.NewInstance()
    nan.DeepCopy(halves)
    u = np.zeros((nan.GetNumberOfPoints(), 3))
    u[5, 1] = np.nan
    a = numpy_to_vtk(u, deep=1)
    a.SetName("Displacement")
    nan.GetPointData().AddArray(a)
    refused(nan, "Point 5 has a NaN or infinite position")
    plain = halves.NewInstance()
    plain.DeepCopy(halves)
    plain.GetCellData().RemoveArray("FragmentId")
    refused(plain, "no cell array FragmentId")


def test_command_line(halves, tmp_path):
    import json
    import subprocess
    import sys
    write_data(halves, str(tmp_path / "pieces.vtu"))
    proc = subprocess.run([sys.executable, "-m", "fracture", "levelset", str(tmp_path / "pieces.vtu"),
                           "--out", str(tmp_path / "f.vdb"), "--surfaces", str(tmp_path / "s.vtp"),
                           "--voxel-size", "0.1"], capture_output=True, text=True, check=True)
    summary = json.loads(proc.stdout.strip().splitlines()[-1])
    assert summary["fragments"] == 2
    assert (tmp_path / "f.vdb").stat().st_size > 1000


def test_image_becomes_a_fog_volume(tmp_path):
    vdb = pytest.importorskip("pyopenvdb")
    from vtkmodules.vtkCommonDataModel import vtkImageData
    image = vtkImageData()
    image.SetDimensions(4, 3, 2)
    image.SetSpacing(0.5, 0.5, 0.5)
    values = numpy_to_vtk(np.arange(24, dtype=np.float32), deep=1)
    values.SetName("density")
    image.GetPointData().SetScalars(values)
    w = vtkOpenVDBWriter()
    w.SetInputData(image)
    w.SetFileName(str(tmp_path / "fog.vdb"))
    assert w.Write() == 1
    grids, _ = vdb.readAll(str(tmp_path / "fog.vdb"))
    assert len(grids) == 1 and grids[0].name == "density"
    assert grids[0].gridClass == vdb.GridClass.FOG_VOLUME
    acc = grids[0].getConstAccessor()
    assert acc.getValue((3, 2, 1)) == pytest.approx(23.0)  # i + 4 (j + 3 k)
    assert grids[0].activeVoxelCount() == 23  # every non-zero sample
