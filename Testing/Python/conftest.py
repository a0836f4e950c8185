import os
import pathlib

import pytest


@pytest.fixture
def data_dir():
    return pathlib.Path(os.environ.get("FRACTURE_DATA_DIR",
                                       pathlib.Path(__file__).parents[2] / "Data"))


@pytest.fixture
def display():
    """An X display to render on. Under ctest (FRACTURE_REQUIRE_DISPLAY=1) a missing one fails
    the test, so that image checks never pass by being skipped; elsewhere it skips."""
    if not os.environ.get("DISPLAY"):
        if os.environ.get("FRACTURE_REQUIRE_DISPLAY"):
            pytest.fail("no X display: run the suite under xvfb-run -a (scripts/test.sh does)")
        pytest.skip("needs an X display (xvfb-run)")


@pytest.fixture
def tmp_out(tmp_path):
    return tmp_path


@pytest.fixture
def update_errors():
    """A function that updates an algorithm and returns (the executive's result, the error
    messages the algorithm and its executive raised)."""
    from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand

    def update(algorithm):
        messages = []

        def on_error(caller, event, calldata=None):
            messages.append(calldata)
        on_error.CallDataType = VTK_STRING
        executive = algorithm.GetExecutive()
        tags = [(o, o.AddObserver(vtkCommand.ErrorEvent, on_error)) for o in (algorithm, executive)]
        result = executive.Update()
        for observed, tag in tags:
            observed.RemoveObserver(tag)
        return result, messages
    return update


def pytest_configure(config):
    # Whole simulations: the sanitizer build (10-50x slower) leaves them out, see CMakeLists.txt.
    config.addinivalue_line("markers", "slow: runs a scene-sized simulation")
