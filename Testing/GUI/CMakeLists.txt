# The ParaView client itself, played by XML test scripts (QtTesting: menus, the properties
# panel's Apply, the toolbars), each ending in a baseline image: what pvpython cannot check.
# The plugin is loaded by name from the build tree; the inputs come from make_gui_data.py.
# --test-threshold=5 instead of ParaView's 12: a Fracture Split that split nothing differed
# from the 14-piece baseline by only 11.8 (this machine renders the baselines exactly: 0).
find_program(FRACTURE_PARAVIEW paraview)
if (NOT FRACTURE_BUILD_PLUGIN OR NOT FRACTURE_PARAVIEW OR FRACTURE_ENABLE_SANITIZERS)
  return ()
endif ()
set(_gui_out "${CMAKE_BINARY_DIR}/Testing/Temporary/gui")
add_test(NAME FractureGui-data
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/make_gui_data.py" "${_gui_out}")
set_tests_properties(FractureGui-data PROPERTIES
  ENVIRONMENT "PYTHONPATH=${FRACTURE_PYTHONPATH}" FIXTURES_SETUP FractureGuiData)
set(_baselines "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline")
foreach (_case IN ITEMS "TestGuiTetGen|${FRACTURE_DATA_DIR}/bowl.vtp"
                        "TestGuiStressCriterionSplit|${_gui_out}/gui_bowl.vtu"
                        "TestGuiSimulation|${_gui_out}/gui_bowl.vtu")
  string(REPLACE "|" ";" _case "${_case}")
  list(GET _case 0 _name)
  list(GET _case 1 _data)
  add_test(NAME FractureGui-${_name}
    COMMAND "${FRACTURE_PARAVIEW}" --dr
            "--plugin-search-paths=$<TARGET_FILE_DIR:BrittleFracture>" --plugins=BrittleFracture
            "--data=${_data}" "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/${_name}.xml"
            "--test-baseline=${_baselines}/${_name}.png" "--test-directory=${_gui_out}" --test-threshold=5 --exit)
  set_tests_properties(FractureGui-${_name} PROPERTIES FIXTURES_REQUIRED FractureGuiData
    TIMEOUT 300)
endforeach ()

# Abort during a long run (TestGuiAbort.xml). ParaView 5.11's abort button is dead (never
# enabled, wired to nothing) and no script event plays while a filter runs, so the test-only
# plugin FractureGuiAbort (AbortHelper/: see its pqFractureGuiAbort.h) does what ParaView 6.1
# does and presses the button at 1 % of the run; it prints "FractureGuiAbort: ERROR" when the
# button was not pressed or the filter computes again instead of keeping its frames. It is
# built by FractureGui-abort-helper as a project of its own: neither in this build nor
# installed.
set(_abort_helper "${_gui_out}/abort-helper")
add_test(NAME FractureGui-abort-helper
  COMMAND "${CMAKE_COMMAND}" "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/AbortHelper"
          "-DBINARY=${_abort_helper}" "-DGENERATOR=${CMAKE_GENERATOR}"
          "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}" "-DC_COMPILER=${CMAKE_C_COMPILER}"
          "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}" "-DParaView_DIR=${ParaView_DIR}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/build_abort_helper.cmake")
set_tests_properties(FractureGui-abort-helper PROPERTIES
  FIXTURES_SETUP FractureGuiAbortHelper TIMEOUT 600)
add_test(NAME FractureGui-TestGuiAbort
  COMMAND "${FRACTURE_PARAVIEW}" --dr
          "--plugin-search-paths=$<TARGET_FILE_DIR:BrittleFracture>,${_abort_helper}/lib/plugins/FractureGuiAbort"
          --plugins=BrittleFracture,FractureGuiAbort
          "--data=${_gui_out}/gui_bowl.vtu" "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/TestGuiAbort.xml"
          "--test-baseline=${_baselines}/TestGuiAbort.png" "--test-directory=${_gui_out}" --test-threshold=5 --exit)
# Without the abort the run takes minutes: the timeout catches it.
set_tests_properties(FractureGui-TestGuiAbort PROPERTIES
  FIXTURES_REQUIRED "FractureGuiData;FractureGuiAbortHelper"
  ENVIRONMENT "FRACTURE_GUI_ABORT_FILTER=BrittleFractureSimulation;FRACTURE_GUI_ABORT_AT_PERCENT=1"
  FAIL_REGULAR_EXPRESSION "FractureGuiAbort: ERROR"
  TIMEOUT 120)
