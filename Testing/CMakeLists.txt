# Reached through vtk_module_build (TEST_DIRECTORY_NAME), so the VTK testing macros work.
set(FRACTURE_DATA_DIR "${PROJECT_SOURCE_DIR}/Data")
set(FRACTURE_PYTHONPATH "${CMAKE_BINARY_DIR}/${FRACTURE_PYTHON_DESTINATION}")
add_subdirectory(Core)
add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(GUI)

# The C++ sources in VTK's style (.clang-format); scripts/format.sh applies it.
find_program(FRACTURE_CLANG_FORMAT NAMES clang-format clang-format-14)
find_program(FRACTURE_GIT NAMES git)
if (FRACTURE_CLANG_FORMAT AND FRACTURE_GIT AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  add_test(NAME FractureFormat
    COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/format.sh" --check "${FRACTURE_CLANG_FORMAT}")
endif ()
