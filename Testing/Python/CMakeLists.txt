# pytest on Debian's /usr/bin/python3 against the build tree's `fracture` package, and
# pvpython loading the plugin.
set(_env
  "PYTHONPATH=${FRACTURE_PYTHONPATH}"
  "FRACTURE_DATA_DIR=${FRACTURE_DATA_DIR}"
  "FRACTURE_BASELINE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline"
  "FRACTURE_TEMP_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary"
  "FRACTURE_REQUIRE_DISPLAY=1"
)
if (FRACTURE_ENABLE_SANITIZERS)
  # The interpreters are not instrumented: preload the runtimes for the wrapped module, and
  # leave leak checking to the C++ tests (the interpreters' allocations are not ours).
  execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libasan.so
    OUTPUT_VARIABLE _asan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libubsan.so
    OUTPUT_VARIABLE _ubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND _env "LD_PRELOAD=${_asan} ${_ubsan}" "ASAN_OPTIONS=detect_leaks=0")
endif ()
if (FRACTURE_BUILD_PLUGIN)
  list(APPEND _env "FRACTURE_PLUGIN=$<TARGET_FILE:BrittleFracture>")
endif ()
# Under the sanitizers the scene-sized simulations (marked slow) would take most of an hour;
# the same code paths run there in the smaller simulation tests.
set(_select)
if (FRACTURE_ENABLE_SANITIZERS)
  set(_select -m "not slow")
endif ()
# One ctest entry per pytest file, so that a failure names its file and ctest -j spreads them.
file(GLOB _pytest_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach (_file IN LISTS _pytest_files)
  get_filename_component(_name "${_file}" NAME_WE)
  string(REGEX REPLACE "^test_" "" _name "${_name}")
  add_test(NAME FracturePython-${_name}
    COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider ${_select} "${_file}")
  # pytest's 5: every test of the file deselected (the slow ones under the sanitizers).
  set_tests_properties(FracturePython-${_name} PROPERTIES ENVIRONMENT "${_env}" SKIP_RETURN_CODE 5)
  if (FRACTURE_ENABLE_SANITIZERS)
    # The whole pytest suite took 21 min under the sanitizers: leave each file room.
    set_tests_properties(FracturePython-${_name} PROPERTIES TIMEOUT 3600)
  endif ()
endforeach ()

find_program(FRACTURE_PVPYTHON pvpython)

# After `cmake --install`: the Python package, a C++ consumer (find_package(Fracture)) and
# the plugin in pvpython, each from the install tree alone.
set(_plugin_check)
if (FRACTURE_BUILD_PLUGIN AND FRACTURE_PVPYTHON)
  set(_plugin_check "${FRACTURE_PVPYTHON}"
    "${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")
endif ()
add_test(NAME FractureInstall
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/../Install/check_install.sh"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/install" "${CMAKE_COMMAND}" "${CMAKE_BINARY_DIR}"
    "${Python3_EXECUTABLE}" "${FRACTURE_PYTHON_DESTINATION}"
    "${CMAKE_CURRENT_SOURCE_DIR}/../Install/consumer" "${PROJECT_VERSION}" ${_plugin_check})
set_tests_properties(FractureInstall PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 600)

if (NOT FRACTURE_BUILD_PLUGIN OR NOT FRACTURE_PVPYTHON)
  return ()
endif ()
add_test(NAME FracturePython-pvpython-plugin
  COMMAND "${FRACTURE_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/pvpython_plugin.py")
set_tests_properties(FracturePython-pvpython-plugin PROPERTIES ENVIRONMENT "${_env}")
add_test(NAME FracturePython-pvpython-defaults
  COMMAND "${FRACTURE_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/pvpython_defaults.py")
set_tests_properties(FracturePython-pvpython-defaults PROPERTIES ENVIRONMENT "${_env}")

# The filters on 2 and 3 MPI ranks give the serial result (pvbatch_distributed.py). Not under
# the sanitizers: the MPI runtime and pvbatch are not instrumented.
find_program(FRACTURE_MPIEXEC NAMES mpiexec)
find_program(FRACTURE_PVBATCH pvbatch)
if (FRACTURE_MPIEXEC AND FRACTURE_PVBATCH AND NOT FRACTURE_ENABLE_SANITIZERS)
  foreach (_ranks 2 3)
    add_test(NAME FracturePython-pvbatch-${_ranks}-ranks
      COMMAND "${FRACTURE_MPIEXEC}" --oversubscribe -n ${_ranks} "${FRACTURE_PVBATCH}"
              "${CMAKE_CURRENT_SOURCE_DIR}/pvbatch_distributed.py")
    set_tests_properties(FracturePython-pvbatch-${_ranks}-ranks PROPERTIES
      ENVIRONMENT "${_env};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
      PROCESSORS ${_ranks} TIMEOUT 300)
    # Pieces that arrive with ghost cells (every rank runs the script: --symmetric).
    set(_ghost_out "${CMAKE_BINARY_DIR}/Testing/Temporary/ghost_cells_${_ranks}")
    file(MAKE_DIRECTORY "${_ghost_out}")
    add_test(NAME FracturePython-pvbatch-ghost-cells-${_ranks}-ranks
      COMMAND "${FRACTURE_MPIEXEC}" --oversubscribe -n ${_ranks} "${FRACTURE_PVBATCH}" --symmetric
              "${CMAKE_CURRENT_SOURCE_DIR}/pvbatch_ghost_cells.py" "${_ghost_out}")
    set_tests_properties(FracturePython-pvbatch-ghost-cells-${_ranks}-ranks PROPERTIES
      ENVIRONMENT "${_env};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
      PROCESSORS ${_ranks} TIMEOUT 300)
  endforeach ()
endif ()

# Examples/calculix_notched_bar.py (CalculiX) and its ParaView state file, which must open the
# example's result and tag what the filter tags.
find_program(FRACTURE_CCX ccx)
if (FRACTURE_CCX)
  set(_example_out "${CMAKE_BINARY_DIR}/Testing/Temporary/calculix_notched_bar")
  add_test(NAME FracturePython-calculix-example-state
    COMMAND sh -c "\"$1\" \"$2\" \"$3\" >/dev/null && \"$4\" \"$5\" \"$6\" \"$3\""
            sh "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/../../Examples/calculix_notched_bar.py"
            "${_example_out}" "${FRACTURE_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/pvpython_calculix_state.py"
            "${CMAKE_CURRENT_SOURCE_DIR}/../../Examples/calculix_notched_bar.pvsm")
  set_tests_properties(FracturePython-calculix-example-state PROPERTIES ENVIRONMENT "${_env}")
endif ()
