# pytest on Debian's /usr/bin/python3 against the build tree's `fracture` package, and
# pvpython loading the plugin.
set(_env
  "PYTHONPATH=${FRACTURE_PYTHONPATH}"
  "FRACTURE_DATA_DIR=${FRACTURE_DATA_DIR}"
  "FRACTURE_BASELINE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline"
  "FRACTURE_TEMP_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary"
)
if (FRACTURE_BUILD_PLUGIN)
  list(APPEND _env "FRACTURE_PLUGIN=$<TARGET_FILE:BrittleFracture>")
endif ()
add_test(NAME FracturePython-pytest
  COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(FracturePython-pytest PROPERTIES ENVIRONMENT "${_env}")

find_program(FRACTURE_PVPYTHON pvpython)
if (NOT FRACTURE_BUILD_PLUGIN OR NOT FRACTURE_PVPYTHON)
  return ()
endif ()
add_test(NAME FracturePython-pvpython-plugin
  COMMAND "${FRACTURE_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/pvpython_plugin.py")
set_tests_properties(FracturePython-pvpython-plugin PROPERTIES ENVIRONMENT "${_env}")
