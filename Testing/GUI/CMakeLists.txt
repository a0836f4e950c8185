# The ParaView client itself, played by XML test scripts (QtTesting: menus, the properties
# panel's Apply, the toolbars), each ending in a baseline image: what pvpython cannot check.
# The plugin is loaded by name from the build tree; the inputs come from make_gui_data.py.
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
            "--test-baseline=${_baselines}/${_name}.png" "--test-directory=${_gui_out}" --exit)
  set_tests_properties(FractureGui-${_name} PROPERTIES FIXTURES_REQUIRED FractureGuiData
    TIMEOUT 300)
endforeach ()
