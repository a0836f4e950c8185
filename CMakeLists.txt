cmake_minimum_required(VERSION 3.16)
project(BrittleFracture VERSION 0.1.0 LANGUAGES C CXX)

# O'Brien & Hodgins brittle fracture as VTK filters (module Fracture::Filters), a Python
# package (fracture) and a ParaView plugin (BrittleFracture), all from one build tree.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
include(GNUInstallDirs)
include(CTest)

option(FRACTURE_BUILD_PLUGIN "Build the ParaView plugin BrittleFracture" ON)
# As TTK's base builds without VTK: the numerical kernels and their unit tests alone need
# only Eigen and OpenVDB.
option(FRACTURE_KERNELS_ONLY "Build and test only the kernels (Filters/Core), without ParaView" OFF)
option(FRACTURE_ENABLE_SANITIZERS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

add_compile_options(-Wall -Wextra)
if (FRACTURE_ENABLE_SANITIZERS)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif ()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# OpenVDB 10 (Debian) installs its find module here; it prints a harmless PyImath notice.
list(APPEND CMAKE_MODULE_PATH "/usr/lib/x86_64-linux-gnu/cmake/OpenVDB")
find_package(OpenVDB REQUIRED)
if (FRACTURE_KERNELS_ONLY)
  add_subdirectory(Filters/Core)
  if (BUILD_TESTING)
    add_subdirectory(Testing/Core)
  endif ()
  return ()
endif ()

# ParaView brings its VTK, Python and the wrapping tools (see shared TOOLCHAIN notes).
find_package(ParaView 5.11 REQUIRED)

# TetGen 1.5 ships neither a CMake nor a pkg-config file.
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(TETGEN_LIBRARY tet REQUIRED)
add_library(TetGen::TetGen UNKNOWN IMPORTED)
set_target_properties(TetGen::TetGen PROPERTIES
  IMPORTED_LOCATION "${TETGEN_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${TETGEN_INCLUDE_DIR}"
  INTERFACE_COMPILE_DEFINITIONS TETLIBRARY)

set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(BUILD_SHARED_LIBS ON)

# Numerical kernels: plain C++ and Eigen, no VTK (unit-tested in Testing/Core).
add_subdirectory(Filters/Core)

# Where the Python package goes, in the build tree and when installed.
set(FRACTURE_PYTHON_DESTINATION "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")

# The VTK module. Its tests live in the top-level Testing/ folder.
set(_fracture_test_store "${CMAKE_BINARY_DIR}/ExternalData/Objects")
set(ExternalData_OBJECT_STORES "${_fracture_test_store}")
vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES Fracture::Filters
  PROVIDES_MODULES _fracture_modules
  ENABLE_TESTS "${BUILD_TESTING}")
vtk_module_build(
  MODULES ${_fracture_modules}
  INSTALL_EXPORT Fracture
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/fracture"
  TEST_DIRECTORY_NAME "../Testing"
  TEST_DATA_TARGET FractureData
  TEST_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")

# The CMake package: find_package(Fracture) gives Fracture::Filters to other projects.
include(CMakePackageConfigHelpers)
set(FRACTURE_CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/Fracture")
install(EXPORT Fracture NAMESPACE Fracture:: FILE FractureTargets.cmake
  DESTINATION "${FRACTURE_CMAKE_DESTINATION}")
configure_package_config_file(FractureConfig.cmake.in
  "${CMAKE_BINARY_DIR}/FractureConfig.cmake" INSTALL_DESTINATION "${FRACTURE_CMAKE_DESTINATION}")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/FractureConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/FractureConfig.cmake"
  "${CMAKE_BINARY_DIR}/FractureConfigVersion.cmake" DESTINATION "${FRACTURE_CMAKE_DESTINATION}")
install(FILES LICENSE DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/fracture")

# Python package `fracture`: the wrapped classes plus the pure-Python command line.
vtk_module_wrap_python(
  MODULES ${_fracture_modules}
  PYTHON_PACKAGE fracture
  MODULE_DESTINATION "${FRACTURE_PYTHON_DESTINATION}"
  TARGET Fracture::Python
  INSTALL_HEADERS OFF
  BUILD_STATIC OFF)
# Installed, the extension sits in lib/python3/dist-packages/fracture, three levels below lib.
set_target_properties(FractureFiltersPython PROPERTIES INSTALL_RPATH "$ORIGIN/../../..")
add_subdirectory(Python)

if (FRACTURE_BUILD_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS _fracture_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS ${_fracture_plugins}
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")
endif ()

if (BUILD_TESTING)
  ExternalData_add_target(FractureData)
endif ()

add_subdirectory(bench)
