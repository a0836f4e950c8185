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

# Every mutation of mutations.txt still names code that exists (scripts/mutate.sh skips stale ones).
add_test(NAME FractureMutationsApply
  COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/check_mutations.py" "${PROJECT_SOURCE_DIR}")

# The kernels build and pass their tests without ParaView (FRACTURE_KERNELS_ONLY), in a tree
# of their own. Not under the sanitizers (the same kernel tests run there in this build).
if (NOT FRACTURE_ENABLE_SANITIZERS)
  add_test(NAME FractureKernelsAlone
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/Core/kernels_alone.sh" "${CMAKE_COMMAND}"
      "${CMAKE_CTEST_COMMAND}" "${PROJECT_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/Testing/Temporary/kernels-only")
  set_tests_properties(FractureKernelsAlone PROPERTIES TIMEOUT 1200)
endif ()
