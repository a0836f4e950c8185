"""Brittle fracture after O'Brien & Hodgins (SIGGRAPH 1999) as VTK filters.

    from fracture import vtkTetGenTetrahedralize

The classes come from the wrapped C++ module; ``python3 -m fracture`` is the command line.
"""
from ._version import __version__  # noqa: F401 (written by CMake from project())
from .FractureFilters import *  # noqa: F401,F403
