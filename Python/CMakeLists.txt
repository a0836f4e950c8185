# The pure-Python part of the `fracture` package sits beside the wrapped module in the build
# tree (so PYTHONPATH=<build>/lib/python3/dist-packages works) and in the install tree.
set(_fracture_python_files
  __init__.py
  __main__.py
  calculix.py
  cli.py
  frames.py
  render.py
  scenes.py
  surfaces.py)
set(_fracture_python_outputs)
foreach (_file IN LISTS _fracture_python_files)
  set(_out "${CMAKE_BINARY_DIR}/${FRACTURE_PYTHON_DESTINATION}/fracture/${_file}")
  add_custom_command(
    OUTPUT "${_out}"
    COMMAND "${CMAKE_COMMAND}" -E copy_if_different
            "${CMAKE_CURRENT_SOURCE_DIR}/fracture/${_file}" "${_out}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fracture/${_file}")
  list(APPEND _fracture_python_outputs "${_out}")
  install(FILES "fracture/${_file}" DESTINATION "${FRACTURE_PYTHON_DESTINATION}/fracture")
endforeach ()
add_custom_target(FracturePythonFiles ALL DEPENDS ${_fracture_python_outputs})

# The version, from project() alone (the plugin and the CMake package take it from there too).
set(_version_file "${CMAKE_BINARY_DIR}/${FRACTURE_PYTHON_DESTINATION}/fracture/_version.py")
file(WRITE "${_version_file}" "__version__ = \"${PROJECT_VERSION}\"\n")
install(FILES "${_version_file}" DESTINATION "${FRACTURE_PYTHON_DESTINATION}/fracture")
