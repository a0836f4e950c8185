import os
import pathlib

import pytest


@pytest.fixture
def data_dir():
    return pathlib.Path(os.environ.get("FRACTURE_DATA_DIR",
                                       pathlib.Path(__file__).parents[2] / "Data"))


@pytest.fixture
def tmp_out(tmp_path):
    return tmp_path


def pytest_configure(config):
    # Whole simulations: the sanitizer build (10-50x slower) leaves them out, see CMakeLists.txt.
    config.addinivalue_line("markers", "slow: runs a scene-sized simulation")
