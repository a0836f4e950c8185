#!/bin/sh
# The installed tree on its own: `cmake --install` into PREFIX, moved elsewhere (it is
# relocatable), then
# 1. the Python package imports from PREFIX alone and knows its version;
# 2. a C++ project outside this repository finds the package (find_package(Fracture)),
#    builds against Fracture::Filters and runs;
# 3. pvpython loads the plugin from PREFIX and runs a proxy (when PVPYTHON is given).
# usage: check_install.sh PREFIX CMAKE BUILD_DIR PYTHON PYTHON_DESTINATION CONSUMER_SOURCE VERSION [PVPYTHON PLUGIN_SUBDIR]
set -eu
installed=$1 cmake=$2 build=$3 python=$4 pydest=$5 consumer=$6 version=$7
prefix="$installed-moved"
rm -rf "$installed" "$prefix" "$prefix-consumer"
"$cmake" --install "$build" --prefix "$installed" >/dev/null
mv "$installed" "$prefix"
# Nothing of the build tree on the path.
PYTHONPATH="$prefix/$pydest" "$python" -c "
import fracture
from fracture import vtkTetGenTetrahedralize as T
assert fracture.__version__ == '$version', fracture.__version__
print('python:', T().GetClassName(), fracture.__version__, fracture.__file__)
assert fracture.__file__.startswith('$prefix')"
"$cmake" -S "$consumer" -B "$prefix-consumer" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
"$cmake" --build "$prefix-consumer" >/dev/null
"$prefix-consumer/consumer"
if [ $# -ge 9 ]; then
  plugin="$prefix/$9/BrittleFracture/BrittleFracture.so"
  test -f "$plugin"
  PYTHONPATH= "$8" -c "
from paraview.simple import *
LoadPlugin('$plugin', remote=False, ns=globals())
tets = TetGenTetrahedralize(Input=Sphere())
tets.UpdatePipeline()
n = tets.GetDataInformation().GetNumberOfCells()
print('pvpython: TetGenTetrahedralize from the installed plugin,', n, 'tets')
assert n > 0"
fi
echo "install check passed"
