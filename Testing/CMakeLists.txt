# Reached through vtk_module_build (TEST_DIRECTORY_NAME), so the VTK testing macros work.
set(FRACTURE_DATA_DIR "${PROJECT_SOURCE_DIR}/Data")
set(FRACTURE_PYTHONPATH "${CMAKE_BINARY_DIR}/${FRACTURE_PYTHON_DESTINATION}")
add_subdirectory(Core)
add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(GUI)
