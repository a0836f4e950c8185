"""The README's example (Examples/solver_stress_cracks.py) runs, tags the hole's edge, and
renders what the baseline image shows (VTK's image comparison, vtkTesting)."""
import importlib.util
import pathlib

import pytest

ROOT = pathlib.Path(__file__).parents[2]


def load_example():
    spec = importlib.util.spec_from_file_location(
        "solver_stress_cracks", ROOT / "Examples" / "solver_stress_cracks.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_example_tags_and_renders(tmp_path, display):
    from vtkmodules.vtkTestingRendering import vtkTesting
    example = load_example()
    criterion = example.tag(str(ROOT / "Data" / "plate_with_hole_S.vtu"))
    assert criterion.GetNumberOfCandidates() > 0
    assert criterion.GetWorstMargin() == pytest.approx(0.4e6, rel=1e-5)  # 3 SIGMA - 2.6 SIGMA
    window = example.render(criterion, None)
    testing = vtkTesting()
    for arg in ("-V", str(ROOT / "Testing" / "Data" / "Baseline" / "TestSolverStressCracks.png"),
                "-T", str(tmp_path)):
        testing.AddArgument(arg)
    testing.SetRenderWindow(window)
    assert testing.RegressionTest(0.15) == vtkTesting.PASSED, f"see {tmp_path}"
