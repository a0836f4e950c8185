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
